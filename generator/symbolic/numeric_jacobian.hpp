// The Jacobian (or any matrix of ring polynomials) at many numeric configurations, and the one way
// configurations are drawn at random for numeric checks and printed samples.
#pragma once

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "symbolic/joint_box.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_eval.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

// A singular value counts towards the numeric rank above this fraction of max(1, sigma_1): J is
// built from link lengths of order 1, and rounding leaves zero singular values near 1e-16.
inline constexpr double kNumericRankTolerance = 1e-9;

// Singular values above the tolerance; s largest first (as Eigen's SVD returns them).
int numeric_rank(const Eigen::VectorXd& s);

// Compiled once from the symbolic matrix (each entry flattened into terms over the ring's value
// slots); each evaluation then only computes the slots of q and sums the terms. Refers to `ring`,
// which must outlive it.
class NumericJacobian {
 public:
  NumericJacobian(const Ring& ring, const SymMatrix& J);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  Eigen::MatrixXd at(const std::vector<double>& q) const;
  Eigen::VectorXd singular_values(const std::vector<double>& q) const;  // largest first
  int rank_at(const std::vector<double>& q) const { return numeric_rank(singular_values(q)); }
  const NumericEvaluator& evaluator() const { return evaluator_; }

 private:
  NumericEvaluator evaluator_;
  int rows_, cols_;
  std::vector<NumericEvaluator::Compiled> entries_;  // row-major
};

// Where prismatic joints without limits are drawn (metres): away from 0, where a prismatic joint
// often is singular (zero extension), and of the order of the links.
inline constexpr double kPrismaticDrawLo = 0.05, kPrismaticDrawHi = 0.5;

// A configuration drawn in joint order, one draw per joint: a joint with limits in `box` uniform
// within them, else a revolute joint uniform in [-pi, pi) and a prismatic one uniform in
// [kPrismaticDrawLo, kPrismaticDrawHi).
std::vector<double> random_configuration(const Ring& ring, std::mt19937_64& rng,
                                         const JointBox& box = {});

}  // namespace kinegen
