// Numeric inverse kinematics for any generated robot (see robot.hpp for what a robot provides):
// damped least squares with the damping chosen from sigma_min, joint limits kept by projection
// with an active set, backtracking on the pose error, and random restarts.
//
//   const kinegen::runtime::IkSolver<Ur5> ik;                 // IkOptions{} defaults
//   const auto result = ik.solve(target, q_start);            // target: 4x4, base frame
//   if (result.reached()) use(result.q);                      // status converged or singular
//
// Only forward() and jacobian() drive the solve; singular_factors() (where the robot has them)
// only name the nearest singularity in the result.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "kinegen/runtime/dls.hpp"
#include "kinegen/runtime/pose_error.hpp"
#include "kinegen/runtime/robot.hpp"
#include "kinegen/runtime/sampling.hpp"
#include "kinegen/runtime/singularity_monitor.hpp"

namespace kinegen::runtime {

enum class IkMode {
  position,  // the position rows of the robot's task (vx vy vz among task_rows())
  pose,      // every task row
};

enum class IkStatus {
  converged,      // within tolerance at a regular configuration
  singular,       // within tolerance, but at a configuration with sigma_min < singular_sigma
  not_converged,  // no attempt reached tolerance: q is the best configuration found
};

constexpr std::string_view to_string(IkStatus s) {
  switch (s) {
    case IkStatus::converged:
      return "converged";
    case IkStatus::singular:
      return "singular";
    case IkStatus::not_converged:
      return "not_converged";
  }
  return "?";
}

struct IkOptions {
  IkMode mode = IkMode::pose;
  // Converged when both errors are below these (norms over the task rows the mode solves for).
  double position_tolerance = 1e-10;     // m
  double orientation_tolerance = 1e-10;  // rad
  int max_iterations = 100;              // per attempt
  int max_restarts = 20;                 // random restarts after the attempt from q_start
  double max_step = 0.5;                 // largest change of one joint per iteration, rad or m
  DampingOptions damping{};
  // The sigma_min damping is multiplied by a factor that shrinks by this much after every full
  // step that lowered the error and returns to 1 after one that did not (Levenberg-Marquardt's
  // schedule): far off, steps stay bounded; close to a solution that is itself near a
  // singularity, the last iterations become Gauss-Newton and converge quadratically instead of
  // stalling at the linear rate lambda^2 / (sigma^2 + lambda^2) ~ 1 a fixed lambda would give.
  double damping_relaxation = 0.1;
  double singular_sigma = 1e-3;  // reached with sigma_min below this: status singular
  // An attempt whose error has not halved within this many iterations is abandoned for a
  // restart: it is sliding along a local minimum or a joint limit.
  int stall_iterations = 12;
  std::uint64_t seed = 0x6b696e6567656eULL;  // restarts; each solve() starts from it afresh
};

struct IkResult {
  IkStatus status = IkStatus::not_converged;
  std::vector<double> q;  // the solution, or the best configuration found
  double position_error = std::numeric_limits<double>::infinity();     // m, at q
  double orientation_error = std::numeric_limits<double>::infinity();  // rad, at q
  int iterations = 0;                                                  // over all attempts
  int restarts = 0;                                                    // attempts after the first
  SingularityReading singularity;  // at q; sigma_min of the Jacobian rows the mode solved for

  bool reached() const { return status != IkStatus::not_converged; }
};

template <KinematicRobot Robot>
class IkSolver {
 public:
  explicit IkSolver(Robot robot = Robot{}, IkOptions options = {})
      : options_(options),
        monitor_(std::move(robot)),
        dof_(dof_of(monitor_.robot())),
        limits_(joint_limits_of(monitor_.robot())),
        restart_ranges_(sampling_ranges(reference_table_of(monitor_.robot()), limits_)) {
    if (options_.max_iterations < 1 || options_.max_restarts < 0 || !(options_.max_step > 0.0) ||
        !(options_.position_tolerance >= 0.0) || !(options_.orientation_tolerance >= 0.0) ||
        options_.stall_iterations < 1 || !(options_.damping_relaxation > 0.0) ||
        !(options_.damping_relaxation <= 1.0)) {
      throw std::invalid_argument("IkOptions: out of range");
    }
    for (int r : monitor_.task_rows()) {
      if (options_.mode == IkMode::pose || r < 3) rows_.push_back(r);
    }
    if (rows_.empty()) throw std::invalid_argument("IkSolver: the mode leaves no task row");
  }

  // target: T_0^n column-major (16 values, the layout forward() writes); q_start: dof values.
  IkResult solve(const double* target, const double* q_start) const {
    return solve(Eigen::Matrix4d(Eigen::Map<const Eigen::Matrix4d>(target)), q_start);
  }

  IkResult solve(const Eigen::Matrix4d& target, const double* q_start) const {
    if (!target.allFinite()) throw std::invalid_argument("IkSolver::solve: non-finite target");
    JointVector q(dof_);
    for (int i = 0; i < dof_; ++i) q(i) = q_start[i];
    if (!q.allFinite()) throw std::invalid_argument("IkSolver::solve: non-finite start");

    std::mt19937_64 rng(options_.seed);
    Attempt best{q, inf(), false};  // kept only if no attempt gives a finite error
    IkResult result;
    for (int attempt = 0; attempt <= options_.max_restarts; ++attempt) {
      if (attempt > 0) {
        const std::vector<double> r =
            random_configuration(reference_table_of(monitor_.robot()), rng, restart_ranges_);
        for (int i = 0; i < dof_; ++i) q(i) = r[static_cast<std::size_t>(i)];
        ++result.restarts;
      }
      const Attempt a = run(target, q, result.iterations, /*patient=*/false);
      if (a.error < best.error) best = a;
      if (best.within) break;
    }
    // Nothing reached the target: it is probably out of reach, and the caller is owed the nearest
    // pose, so the best attempt continues without the stall rule that cut it short.
    if (!best.within) {
      const Attempt a = run(target, best.q, result.iterations, /*patient=*/true);
      if (a.error < best.error) best = a;
    }
    finish(target, best, result);
    return result;
  }

  const IkOptions& options() const { return options_; }
  const SingularityMonitor<Robot>& monitor() const { return monitor_; }
  const std::vector<int>& rows() const { return rows_; }  // Jacobian rows the mode solves for

 private:
  struct Attempt {
    JointVector q;
    double error = std::numeric_limits<double>::infinity();
    bool within = false;
  };

  struct Residual {
    TaskVector e;
    double position = 0.0, orientation = 0.0, norm = 0.0;
  };

  Eigen::Matrix4d pose(const JointVector& q) const {
    Eigen::Matrix4d t;
    monitor_.robot().forward(q.data(), t.data());
    return t;
  }

  Residual residual(const Eigen::Matrix4d& target, const JointVector& q) const {
    const Twist full = pose_error(target, pose(q));
    Residual r;
    r.e.resize(static_cast<Eigen::Index>(rows_.size()));
    // Scaled sums of squares: an absurd target (1e300 m) must give a finite error, not inf.
    const double scale = std::max(full.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    double p2 = 0.0, o2 = 0.0;
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const double v = full(rows_[k]);
      r.e(static_cast<Eigen::Index>(k)) = v;
      (rows_[k] < 3 ? p2 : o2) += (v / scale) * (v / scale);
    }
    r.position = scale * std::sqrt(p2);
    r.orientation = scale * std::sqrt(o2);
    r.norm = scale * std::sqrt(p2 + o2);
    // A NaN from the kinematics must never look small: it compares false with everything.
    if (!std::isfinite(r.norm)) r.norm = r.position = r.orientation = inf();
    return r;
  }

  bool within(const Residual& r) const {
    return r.position < options_.position_tolerance &&
           r.orientation < options_.orientation_tolerance;
  }

  TaskJacobian task_jacobian(const JointVector& q) const {
    std::array<double, 6 * kMaxDof> j{};
    monitor_.robot().jacobian(q.data(), j.data());
    return select_rows(j.data(), dof_, rows_);
  }

  void project(JointVector& q) const {
    for (int i = 0; i < dof_; ++i) {
      const auto [lo, hi] = limits_[static_cast<std::size_t>(i)];
      q(i) = std::clamp(q(i), lo, hi);
    }
  }

  // The DLS step with joints that sit on a limit and would be pushed through it frozen: a plain
  // clamp after the step would waste those joints' share of the correction every iteration.
  JointVector step(TaskJacobian j, const Residual& r, const JointVector& q, double relax,
                   DampedLeastSquares& dls) const {
    JointVector dq;
    std::array<bool, kMaxDof> frozen{};
    const double error_scale = std::max(1.0, r.e.cwiseAbs().maxCoeff());
    for (int pass = 0; pass <= dof_; ++pass) {
      dls.compute(j);
      // Solved for the error scaled to at most 1 and scaled back only as far as max_step allows:
      // the step is linear in the error, and a huge error must not overflow into inf * 0.
      dq = dls.solve(r.e / error_scale,
                     damping_squared(dls.sigma_min_estimate(), options_.damping) * relax);
      bool changed = false;
      for (int i = 0; i < dof_; ++i) {
        const auto [lo, hi] = limits_[static_cast<std::size_t>(i)];
        const auto k = static_cast<std::size_t>(i);
        if (!frozen[k] && ((q(i) <= lo && dq(i) < 0.0) || (q(i) >= hi && dq(i) > 0.0))) {
          frozen[k] = true;
          j.col(i).setZero();
          changed = true;
        }
      }
      if (!changed) break;
    }
    for (int i = 0; i < dof_; ++i) {
      if (frozen[static_cast<std::size_t>(i)]) dq(i) = 0.0;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) return JointVector::Zero(dof_);
    if (largest * error_scale > options_.max_step) return dq * (options_.max_step / largest);
    return dq * error_scale;
  }

  Attempt run(const Eigen::Matrix4d& target, JointVector q, int& iterations, bool patient) const {
    project(q);
    Residual r = residual(target, q);
    double window_start = r.norm;
    int since_window = 0;
    DampedLeastSquares dls;  // one per attempt: its sigma_min iteration warm-starts
    double relax = 1.0;
    for (int it = 0; it < options_.max_iterations && !within(r); ++it) {
      ++iterations;
      const JointVector dq = step(task_jacobian(q), r, q, relax, dls);
      // Backtrack until the error drops.
      double alpha = 1.0;
      for (; alpha > 0.05; alpha *= 0.5) {
        JointVector trial = q + alpha * dq;
        project(trial);
        const Residual rt = residual(target, trial);
        if (rt.norm < r.norm) {
          q = trial;
          r = rt;
          break;
        }
      }
      if (alpha == 1.0) {
        relax = std::max(relax * options_.damping_relaxation, 1e-12);
      } else if (alpha > 0.05 || relax < 1.0) {
        relax = 1.0;  // too bold: back to full damping (and retry, if nothing was accepted)
      } else {
        break;  // not even a short fully damped step helps: a local minimum or a limit
      }
      if (!patient && ++since_window == options_.stall_iterations) {
        if (!(r.norm < 0.5 * window_start)) break;
        window_start = r.norm;
        since_window = 0;
      }
    }
    return Attempt{q, r.norm, within(r)};
  }

  void finish(const Eigen::Matrix4d& target, Attempt best, IkResult& result) const {
    project(best.q);
    // Free revolute joints are reported in [-pi, pi]: the same pose, and comparable across solves.
    const auto table = reference_table_of(monitor_.robot());
    for (int i = 0; i < dof_; ++i) {
      const auto [lo, hi] = limits_[static_cast<std::size_t>(i)];
      if (joint_type(table, i) == JointType::Revolute && std::isinf(lo) && std::isinf(hi)) {
        best.q(i) = std::remainder(best.q(i), 2.0 * std::numbers::pi);
      }
    }
    const Residual r = residual(target, best.q);
    result.q.assign(best.q.data(), best.q.data() + dof_);
    result.position_error = r.position;
    result.orientation_error = r.orientation;
    result.singularity = monitor_.nearest(best.q.data());
    result.singularity.sigma_min = sigma_min(task_jacobian(best.q));
    if (!within(r)) {
      result.status = IkStatus::not_converged;
    } else if (result.singularity.sigma_min < options_.singular_sigma) {
      result.status = IkStatus::singular;
    } else {
      result.status = IkStatus::converged;
    }
  }

  static constexpr double inf() { return std::numeric_limits<double>::infinity(); }

  IkOptions options_;
  SingularityMonitor<Robot> monitor_;
  int dof_;
  JointLimits limits_;
  JointLimits restart_ranges_;
  std::vector<int> rows_;
};

}  // namespace kinegen::runtime
