// Our own deterministic printer. GiNaC orders terms by hash values that depend on memory
// addresses, so its own output (and the sign of factor() results) changes from run to run; here
// terms are sorted by a canonical key built from symbol ranks and degrees.
#pragma once

#include <string>
#include <vector>

#include "symbolic/factorization.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

enum class Notation {
  Text,   // a2*c2 + a3*c23 - d4*s23
  Plain,  // a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3): what any CAS reads back
  Latex,  // a_{2} c_{2} + a_{3} c_{23} - d_{4} s_{23}
};

struct CanonicalTerm {
  GiNaC::numeric coeff;
  std::vector<std::pair<ex, int>> symbols;  // in rank order
  std::vector<std::pair<int, int>> joint_key, param_key;
};

std::vector<CanonicalTerm> canonical_terms(const Ring& ring, const ex& polynomial);
bool canonical_less(const CanonicalTerm& a, const CanonicalTerm& b);

std::string print_polynomial(const Ring& ring, const ex& polynomial, Notation n);
// A factor as it stands in a product: parenthesised when it is a sum; with ^power.
std::string print_factor(const Ring& ring, const ex& factor, int power, Notation n);
std::string print_product(const Ring& ring, int sign, const std::vector<RingFactor>& fs,
                          Notation n);

// Canonical order of factors: constants and parameters first, then by the joints they involve.
void sort_factors(const Ring& ring, std::vector<RingFactor>& fs);

}  // namespace kinegen
