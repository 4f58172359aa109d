// Exact determinants and ranks of symbolic matrices over the ring.
#pragma once

#include <random>

#include "symbolic/flint_form.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

// Laplace expansion along rows with memoised minors (column subsets); in normal form.
// Bareiss and Gaussian elimination were 35x and 400x slower on these matrices.
ex determinant(const Ring& ring, const SymMatrix& m);
// Determinant of the square submatrix on `cols` (all rows of m).
ex determinant_of_columns(const Ring& ring, const SymMatrix& m, const std::vector<int>& cols);

// The minors of one matrix over FLINT's normal form, its entries converted once: the rank-drop
// search of a 12-joint arm takes 924 of them (as GiNaC expressions they took a gigabyte).
class FlintMinors {
 public:
  // Throws std::invalid_argument when an entry is not a polynomial in the ring's symbols.
  FlintMinors(const Ring& ring, const SymMatrix& m);
  FlintQPoly minor(const std::vector<int>& rows, const std::vector<int>& cols) const;
  const FlintNormalForm& normal_form() const { return nf_; }

 private:
  FlintNormalForm nf_;
  std::vector<std::vector<FlintQPoly>> entries_;
};

}  // namespace kinegen
