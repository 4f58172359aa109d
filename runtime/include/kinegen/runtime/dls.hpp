// Damped least squares (singularity-robust inverse) of a task Jacobian, with the damping chosen
// from its smallest singular value: zero while the arm is well conditioned, so steps there are
// plain Gauss-Newton, rising smoothly to max_damping as sigma_min -> 0, so no step can blow up
// (Nakamura & Hanafusa 1986; the quadratic ramp is Maciejewski & Klein's).
//
// It works on the Gram matrix of the Jacobian's short side (J J^T for a wide or square J, J^T J
// for a tall one, at most 6 x 6) with a Cholesky factorisation, and finds sigma_min by inverse
// iteration on the same matrix. On the machines this runs on a 6 x 6 Jacobi SVD costs ~10 us
// and this ~1.5 us, which is most of an IK iteration or a control cycle.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinegen/runtime/robot.hpp"

namespace kinegen::runtime {

struct DampingOptions {
  // sigma_min below which damping switches on. The task Jacobian mixes m/rad and 1/rad rows, so
  // this is in those units; 0.05 is ~10% of a typical industrial arm's sigma_min.
  double sigma_threshold = 0.05;
  double max_damping = 0.05;  // lambda at sigma_min = 0; bounds |dq| by |e| / (2 lambda)
};

inline double damping_squared(double sigma_min, const DampingOptions& options) {
  if (!(sigma_min < options.sigma_threshold)) return 0.0;
  const double r = sigma_min / options.sigma_threshold;
  return (1.0 - r * r) * options.max_damping * options.max_damping;
}

using GramMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
using GramVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

// sigma_min of J from the eigenvalues of its Gram matrix: accurate to ~1e-8 * sigma_max (the
// squaring), which is far finer than any singularity threshold, at a third of an SVD's cost.
inline double sigma_min_of_gram(const GramMatrix& gram) {
  const Eigen::SelfAdjointEigenSolver<GramMatrix> eig(gram, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eig.eigenvalues().minCoeff(), 0.0));
}

inline GramMatrix gram_of(const TaskJacobian& j) {
  if (j.rows() <= j.cols()) return j * j.transpose();
  return j.transpose() * j;
}

inline double sigma_min(const TaskJacobian& j) { return sigma_min_of_gram(gram_of(j)); }

class DampedLeastSquares {
 public:
  void compute(const TaskJacobian& j) {
    if (j.rows() == 0 || j.cols() == 0) throw std::invalid_argument("dls: empty Jacobian");
    j_ = j;
    gram_ = gram_of(j);
    // A floor far below any damping keeps the factorisation defined at an exact singularity.
    floor_ = 1e-14 * std::max(gram_.trace(), 1e-300);
    if (warm_.size() != gram_.rows()) {
      warm_.resize(gram_.rows());
      // Not a symmetric pattern, so it is not orthogonal to a typical singular direction.
      for (Eigen::Index i = 0; i < warm_.size(); ++i)
        warm_(i) = 1.0 + 0.37 * static_cast<double>(i);
      warm_.normalize();
    }
  }

  // sigma_min by inverse iteration, warm-started from the previous call's vector: a few steps
  // suffice while J changes little between calls (IK iterations, control cycles). Its Rayleigh
  // quotient is an upper bound that converges to sigma_min from above.
  double sigma_min_estimate(int steps = 3) {
    GramMatrix shifted = gram_;
    shifted.diagonal().array() += floor_;
    const Eigen::LLT<GramMatrix> llt(shifted);
    if (llt.info() != Eigen::Success) return 0.0;  // only if J is not finite: treat as singular
    for (int k = 0; k < steps; ++k) {
      warm_ = llt.solve(warm_);
      const double n = warm_.norm();
      if (!(n > 0.0) || !std::isfinite(n)) return 0.0;
      warm_ /= n;
    }
    return std::sqrt(std::max(warm_.dot(gram_ * warm_), 0.0));
  }

  // J^T (J J^T + lambda^2 I)^-1 e (or the tall form): the minimiser of |J dq - e|^2 +
  // lambda^2 |dq|^2. Directions with no singular value get no motion, never 0/0.
  JointVector solve(const TaskVector& e, double lambda2) const {
    GramMatrix damped = gram_;
    damped.diagonal().array() += lambda2 + floor_;
    const Eigen::LLT<GramMatrix> llt(damped);
    if (llt.info() != Eigen::Success) return JointVector::Zero(j_.cols());
    if (j_.rows() <= j_.cols()) return j_.transpose() * llt.solve(e);
    return llt.solve(j_.transpose() * e);
  }

  const GramMatrix& gram() const { return gram_; }

 private:
  TaskJacobian j_;
  GramMatrix gram_;
  GramVector warm_;
  double floor_ = 0.0;
};

}  // namespace kinegen::runtime
