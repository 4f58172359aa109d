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

}  // namespace kinegen
