// The factors that every nonzero r x r minor of J shares: where J's rank drops on a surface.
// The smallest minor is factored; every other one is only divided, exactly, by the factors still
// shared (symbolic/ring_divisor), until none is: factoring each of the C(n, 6) minors of an arm
// with 8 to 12 joints (28 to 924) took minutes, the divisions take milliseconds.
#pragma once

#include <utility>
#include <vector>

#include "symbolic/factorization.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

struct SharedMinorFactors {
  size_t minors = 0, nonzero_minors = 0;
  std::vector<RingFactor> common;  // joint factors of every nonzero minor, least power
  // With factor_each: every minor's factorisation (zero ones included) and its columns.
  std::vector<std::pair<std::vector<int>, RingFactorization>> each;
};

// factor_each: factor every minor (for the locked-joint determinants of a 7-joint arm).
SharedMinorFactors shared_minor_factors(const Ring& ring, const SymMatrix& J, int rank,
                                        bool factor_each);

}  // namespace kinegen
