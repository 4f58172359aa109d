// One branch q_j = v of a rank-drop condition solved for one joint (q2 = pi/4 and q2 = -3pi/4 for
// sin(q2 - pi/4) = 0): its rank, checked on its own, so that branches of different rank become
// rows of their own.
#pragma once

#include <random>
#include <vector>

#include "analysis/singular_conditions.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_jacobian.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

// Exact where v is a multiple of 15deg at which the factor vanishes exactly (cos and sin of v are
// then numbers of the ring), else the largest numeric rank at three points of the branch (the
// rank there at a generic point).
struct Branch {
  double value;
  int rank;
  bool exact;
  std::vector<double> sample;
};

Branch branch_rank(Ring& ring, const SymMatrix& J, const NumericJacobian& numeric_J,
                   const ex& factor, int joint, double value, std::mt19937_64& rng);

// "q2 = 0.785398 rad (45 deg)" or "q2 in {...}", for a row that stands for some branches only.
Statement branch_statement(const Ring& ring, int joint, const std::vector<double>& values);

}  // namespace kinegen
