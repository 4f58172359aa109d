// Exact determinants and ranks of symbolic matrices over the ring.
#pragma once

#include <random>

#include "symbolic/kinematics.hpp"

namespace kinegen {

// Laplace expansion along rows with memoised minors (column subsets); in normal form.
// Bareiss and Gaussian elimination were 35x and 400x slower on these matrices.
ex determinant(const Ring& ring, const SymMatrix& m);
// Determinant of the square submatrix on `cols` (all rows of m).
ex determinant_of_columns(const Ring& ring, const SymMatrix& m, const std::vector<int>& cols);

// Exact rank over Q at a random rational point of the ring (every (c, s) pair on the unit circle,
// prismatic variables rational, parameters at their exact defaults). Deterministic given the seed.
int exact_rank_at_random_point(const Ring& ring, const SymMatrix& m, std::mt19937_64& rng);

}  // namespace kinegen
