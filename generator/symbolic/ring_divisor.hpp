// Exact divisibility in the ring with c^2 + s^2 = 1: how often one factor divides a polynomial.
// Why: the rank-drop search of arms with 8 to 12 joints keeps the factors all C(n, 6) minors
// share, and dividing each minor by the few factors still shared costs milliseconds where
// factoring it cost seconds (FLINT's factoring is bound by its content and square-free GCDs).
#pragma once

#include <memory>
#include <vector>

#include "symbolic/flint_form.hpp"

namespace kinegen {

class RingDivisor {
 public:
  // factor in nf's ring, not 0. nf must outlive this.
  RingDivisor(const Ring& ring, const FlintNormalForm& nf, const FlintQPoly& factor);
  // The largest k <= max_power with factor^k dividing g in the ring: in the half-angle
  // polynomials, exact division with the quotient's degree in each t at most twice its degree in
  // (c, s), so that it maps back to a polynomial (s divides 1 - c^2, not 1 - c: 2t divides 2t^2).
  int multiplicity(const FlintQPoly& g, int max_power) const;

 private:
  struct Pair {
    int c, s, t;  // in hr_
  };
  FlintPoly half_angle(const FlintQPoly& p, std::vector<int>& degrees) const;

  std::unique_ptr<FlintRing> hr_;  // nf's variables and one t per pair
  std::vector<Pair> pairs_;
  FlintPoly f_;  // the factor's half-angle image, primitive
  std::vector<int> f_degrees_;
};

// The same for expressions (the ring's normal form built here).
int multiplicity_in_ring(const Ring& ring, const ex& factor, const ex& polynomial, int max_power);

}  // namespace kinegen
