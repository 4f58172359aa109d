// Factoring in the ring with s^2 + c^2 = 1, which is not a unique factorisation domain: factor()
// on the normal form misses factors (on a UR5 it leaves s3 and the shoulder factor in one blob).
// So: half-angle substitution t = tan(q/2), factor over Q[params, t], map each factor back to
// (c, s), and verify that the product equals the input in normal form.
#pragma once

#include "symbolic/ring.hpp"

namespace kinegen {

struct RingFactor {
  ex expr;  // primitive (integer coefficients, gcd 1), leading coefficient positive
  int power = 1;
};

struct RingFactorization {
  int sign = 1;
  std::vector<RingFactor> factors;  // a numeric constant other than 1 is a factor too
  bool verified = false;            // product equals the input in normal form
  bool fell_back = false;           // the half-angle factoring failed; one factor is the input
};

RingFactorization factor_in_ring(const Ring& ring, const ex& polynomial);

// Primitive part with positive leading term (canonical order) and the numeric content taken out.
ex primitive_part(const Ring& ring, const ex& e, GiNaC::numeric& content);

}  // namespace kinegen
