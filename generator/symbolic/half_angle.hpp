// The half-angle substitution t = tan(q/2) of one (c, s) pair in FLINT, both ways: the ring with
// c^2 + s^2 = 1 is no unique factorisation domain, the polynomials in t are.
#pragma once

#include "symbolic/flint_poly.hpp"

namespace kinegen {

// p's numerator after c -> (1 - t^2) / (1 + t^2), s -> 2t / (1 + t^2): times (1 + t^2)^D, D
// p's degree in (c, s) (returned). c, s and t are variables of p's ring.
FlintPoly to_half_angle(const FlintPoly& p, int c, int s, int t, int& D);

// g(t) / (1 + t^2)^d in terms of c and s, times 2^d (deg g <= 2d).
FlintPoly from_half_angle(const FlintPoly& g, int t, int c, int s, int d);

}  // namespace kinegen
