// An exact proof that a large polynomial is irreducible over Q, found by specialising every
// variable but one at integer points. Why: on some large determinants FLINT's factoring spends
// seconds in its content and square-free steps (GCDs of the coefficient polynomials, in 16 and
// more variables), while the answer is one irreducible polynomial; the proof below costs
// milliseconds. Where no proof is found, FLINT decides, so the factorisation is the same either
// way (unique up to order and units, which the caller normalises).
#pragma once

#include <optional>

#include "symbolic/flint_poly.hpp"

namespace kinegen {

// p = constant * q with q primitive and irreducible over Q (positive leading term), or nullopt
// when no proof was found: p may then be reducible, or irreducible with every specialisation
// tried factoring (Hilbert's theorem makes that rare).
std::optional<FlintFactorization> factor_if_irreducible(const FlintPoly& p);

// gcd(a, b) is a constant, proved by specialisation; false also when no proof was found.
bool proved_coprime(const FlintPoly& a, const FlintPoly& b);

}  // namespace kinegen
