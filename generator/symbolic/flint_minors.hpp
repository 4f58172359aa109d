// FLINT's form of the Laplace expansion of symbolic/determinant, for many minors of one matrix.
// Apart from determinant.hpp because FLINT's headers (through GMP's) must stay out of the
// headers every analysis user includes: with clang and GCC's include directory on the path (the
// quad-precision test) GMP's stddef.h clashes with clang's.
#pragma once

#include "symbolic/flint_form.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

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
