// Resolved-rate motion along a straight Cartesian line (orientation along the geodesic) that
// slows down near a singularity instead of exploding joint velocities.
//
//   kinegen::runtime::ResolvedRateController<Ur5> ctl(Ur5{}, options);
//   ctl.start(q, target);                        // line from the tool pose at q to target
//   while (!ctl.done()) ctl.step(q, qdot);       // one control cycle: q += qdot * dt
//
// Each cycle commands the twist of the line's reference point plus a proportional correction
// towards it, maps it to joint rates by damped least squares (damping from sigma_min), and then
// scales time rather than the path: near a singularity the reference slows to a fraction of the
// nominal speed (sigma_min / slow_sigma), and if any joint would still exceed its speed limit the
// whole command, reference included, is scaled down so that the limit holds with the direction
// unchanged. The tool thus stays on the line while joint speeds stay bounded.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "kinegen/runtime/dls.hpp"
#include "kinegen/runtime/manipulability.hpp"
#include "kinegen/runtime/pose_error.hpp"
#include "kinegen/runtime/robot.hpp"
#include "kinegen/runtime/singularity_monitor.hpp"

namespace kinegen::runtime {

struct ResolvedRateOptions {
  double dt = 0.002;                       // s, control period
  double linear_speed = 0.1;               // m/s, nominal tool speed along the line
  double angular_speed = 0.5;              // rad/s, nominal rate of the orientation change
  double max_joint_speed = 1.0;            // rad/s (or m/s), every joint ...
  std::vector<double> joint_speed_limits;  // ... unless given here, one per joint
  double slow_sigma = 0.05;                // sigma_min below which the reference slows down ...
  double min_speed_fraction = 0.05;        // ... but not below this fraction, so it passes through
  DampingOptions damping{};
  double feedback_gain = 10.0;  // 1/s, pulls the tool back to the reference
  // Angular rows of J and of the command are scaled by this (m per rad) before the least-squares
  // solve. Below 1 m it favours the line over the orientation where the two cannot both be
  // tracked: at a wrist singularity the lost direction is a rotation, and an unweighted solve
  // would spread its error onto the tool's position.
  double orientation_weight = 1.0;
  // Redundant arms (more joints than task rows): joint rates gain the null-space term
  // (I - J+ J) * manipulability_gain * grad w, which climbs the manipulability
  // w = sqrt(det(J J^T)) away from rank loss without moving the tool (to first order: the
  // projection onto J's null space is exact, undamped, from an SVD of J).
  // 0 switches it off. The term is capped at half of each joint's speed limit. Needs the
  // robot's jacobian_hessian() (every generated Robot has it).
  double manipulability_gain = 0.0;
  // Arrived: at the end of the line and this close to the target.
  double position_tolerance = 1e-5;     // m
  double orientation_tolerance = 1e-4;  // rad
};

struct ResolvedRateStep {
  double s = 0.0;                     // path parameter after the step, 0 at the start, 1 at the end
  double speed_fraction = 0.0;        // reference speed / nominal speed this cycle
  double joint_speed_ratio = 0.0;     // max_i |qdot_i| / limit_i, after scaling: <= 1
  double sigma_min = 0.0;             // of the task Jacobian at the start of the cycle (estimate)
  SingularityReading nearest;         // nearest singular factor at the start of the cycle
  double line_deviation = 0.0;        // m, distance of the tool from the line, before the step
  double tracking_position = 0.0;     // m, tool to reference point, before the step
  double tracking_orientation = 0.0;  // rad
  bool done = false;
};

template <KinematicRobot Robot>
class ResolvedRateController {
 public:
  explicit ResolvedRateController(Robot robot = Robot{}, ResolvedRateOptions options = {})
      : options_(std::move(options)),
        monitor_(std::move(robot)),
        dof_(dof_of(monitor_.robot())),
        limits_(joint_limits_of(monitor_.robot())) {
    if (!(options_.dt > 0.0) || !(options_.linear_speed > 0.0) || !(options_.angular_speed > 0.0) ||
        !(options_.slow_sigma > 0.0) || !(options_.min_speed_fraction > 0.0) ||
        !(options_.min_speed_fraction <= 1.0) || !(options_.feedback_gain >= 0.0)) {
      throw std::invalid_argument("ResolvedRateOptions: out of range");
    }
    if (options_.joint_speed_limits.empty()) {
      options_.joint_speed_limits.assign(static_cast<std::size_t>(dof_), options_.max_joint_speed);
    }
    if (options_.joint_speed_limits.size() != static_cast<std::size_t>(dof_)) {
      throw std::invalid_argument("ResolvedRateOptions: one joint speed limit per joint");
    }
    for (double v : options_.joint_speed_limits) {
      if (!(v > 0.0)) throw std::invalid_argument("ResolvedRateOptions: joint speed limit <= 0");
    }
    if (!(options_.manipulability_gain >= 0.0)) {
      throw std::invalid_argument("ResolvedRateOptions: manipulability_gain < 0");
    }
    if (options_.manipulability_gain > 0.0 && !HasJacobianHessian<Robot>) {
      throw std::invalid_argument(
          "ResolvedRateOptions: manipulability_gain needs the robot's jacobian_hessian()");
    }
  }

  void start(const double* q, const Eigen::Matrix4d& target) {
    if (!target.allFinite()) throw std::invalid_argument("ResolvedRateController: bad target");
    start_ = pose(q);
    target_ = target;
    const Twist whole = pose_error(target_, start_);
    line_ = whole.head<3>();
    rotation_ = whole.tail<3>();
    // The nominal duration: whichever of translation and rotation takes longer.
    const double duration =
        std::max(line_.norm() / options_.linear_speed, rotation_.norm() / options_.angular_speed);
    rate_ = duration > 0.0 ? 1.0 / duration : std::numeric_limits<double>::infinity();
    s_ = 0.0;
    done_ = false;
    dls_ = DampedLeastSquares{};
  }

  // One control cycle: writes dof joint rates to qdot and advances q by qdot * dt.
  ResolvedRateStep step(double* q, double* qdot) {
    ResolvedRateStep out;
    const Eigen::Matrix4d now = pose(q);
    const Eigen::Matrix4d ref = reference(s_);
    const Twist tracking = pose_error(ref, now);
    const Eigen::Vector3d p = now.block<3, 1>(0, 3) - start_.block<3, 1>(0, 3);
    out.line_deviation =
        line_.norm() > 0.0 ? (p - p.dot(line_) / line_.squaredNorm() * line_).norm() : p.norm();
    out.tracking_position = tracking.head<3>().norm();
    out.tracking_orientation = tracking.tail<3>().norm();
    out.nearest = monitor_.nearest(q);

    const Twist to_target = pose_error(target_, now);
    if (s_ >= 1.0 && to_target.head<3>().norm() <= options_.position_tolerance &&
        to_target.tail<3>().norm() <= options_.orientation_tolerance) {
      done_ = true;
    }
    std::array<double, 6 * kMaxDof> jraw{};
    monitor_.robot().jacobian(q, jraw.data());
    const TaskJacobian jw = weighted(select_rows(jraw.data(), dof_, monitor_.task_rows()));
    dls_.compute(jw);
    out.sigma_min = dls_.sigma_min_estimate();
    if (done_) {
      std::fill(qdot, qdot + dof_, 0.0);
      out.s = s_;
      out.done = true;
      return out;
    }

    // Reference speed: slowed in proportion to sigma_min near a singularity, and never past
    // the end of the line within this cycle.
    const double slow =
        std::clamp(out.sigma_min / options_.slow_sigma, options_.min_speed_fraction, 1.0);
    double sdot = std::min(slow * rate_, (1.0 - s_) / options_.dt);
    const Twist command_ff = sdot * direction();
    const Twist command_fb = options_.feedback_gain * tracking;
    const double lambda2 = damping_squared(out.sigma_min, options_.damping);
    JointVector rates = dls_.solve(weighted(select(command_ff + command_fb)), lambda2);
    if constexpr (HasJacobianHessian<Robot>) {
      if (options_.manipulability_gain > 0.0 && jw.rows() < dof_) {
        std::array<double, kMaxDof> grad{};
        std::array<double, 6 * kMaxDof * kMaxDof> hessian{};
        monitor_.robot().jacobian_hessian(q, hessian.data());
        manipulability_gradient(select_rows(jraw.data(), dof_, monitor_.task_rows()),
                                hessian.data(), monitor_.task_rows(), grad.data());
        JointVector z(dof_);
        for (int i = 0; i < dof_; ++i) z(i) = options_.manipulability_gain * grad[idx(i)];
        z = null_space_part(jw, z);
        // At most half of each joint's speed limit, so that the motion along the line (scaled
        // with everything else below) is never starved by the null-space motion.
        double over = 0.0;
        for (int i = 0; i < dof_; ++i) {
          over = std::max(over, std::abs(z(i)) / (0.5 * options_.joint_speed_limits[idx(i)]));
        }
        if (over > 1.0) z /= over;
        rates += z;
      }
    }
    double ratio = 0.0;
    for (int i = 0; i < dof_; ++i) {
      ratio = std::max(ratio, std::abs(rates(i)) / options_.joint_speed_limits[idx(i)]);
    }
    if (!std::isfinite(ratio)) {  // cannot happen with finite kinematics; never emit NaN
      rates.setZero();
      ratio = 0.0;
      sdot = 0.0;
    } else if (ratio > 1.0) {
      rates /= ratio;
      sdot /= ratio;
      ratio = 1.0;
    }
    for (int i = 0; i < dof_; ++i) {
      const auto [lo, hi] = limits_[idx(i)];
      const double next = std::clamp(q[i] + rates(i) * options_.dt, lo, hi);
      qdot[i] = (next - q[i]) / options_.dt;  // what the joint actually does at a limit
      q[i] = next;
    }
    s_ = std::min(1.0, s_ + sdot * options_.dt);
    out.s = s_;
    out.speed_fraction = std::isfinite(rate_) && rate_ > 0.0 ? sdot / rate_ : 0.0;
    out.joint_speed_ratio = ratio;
    return out;
  }

  bool done() const { return done_; }
  double s() const { return s_; }
  const ResolvedRateOptions& options() const { return options_; }
  const SingularityMonitor<Robot>& monitor() const { return monitor_; }

  // The point of the line (and orientation of the geodesic) at path parameter s.
  Eigen::Matrix4d reference(double s) const {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.block<3, 1>(0, 3) = start_.block<3, 1>(0, 3) + s * line_;
    const double angle = rotation_.norm();
    const Eigen::Matrix3d turn =
        angle > 0.0 ? Eigen::AngleAxisd(s * angle, rotation_ / angle).toRotationMatrix()
                    : Eigen::Matrix3d::Identity();
    t.block<3, 3>(0, 0) = turn * start_.block<3, 3>(0, 0);
    return t;
  }

 private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }

  Eigen::Matrix4d pose(const double* q) const {
    Eigen::Matrix4d t;
    monitor_.robot().forward(q, t.data());
    return t;
  }

  // The orthogonal projection of z onto the null space of j (from the right singular vectors
  // whose singular values are round-off): no component that moves the tool, even where J is
  // singular, which a damped pseudo-inverse would leak into the task.
  static JointVector null_space_part(const TaskJacobian& j, const JointVector& z) {
    const Eigen::JacobiSVD<TaskJacobian> svd(j, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    const double tol = 1e-9 * (sv.size() > 0 ? sv(0) : 0.0);
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv(rank) > tol) ++rank;
    JointVector out = JointVector::Zero(j.cols());
    for (Eigen::Index k = rank; k < j.cols(); ++k) {
      out += svd.matrixV().col(k).dot(z) * svd.matrixV().col(k);
    }
    return out;
  }

  // d(reference)/ds: constant, since the rotation vector is in the base frame.
  Twist direction() const {
    Twist d;
    d << line_, rotation_;
    return d;
  }

  TaskVector select(const Twist& v) const {
    const std::vector<int>& rows = monitor_.task_rows();
    TaskVector out(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) out(static_cast<Eigen::Index>(k)) = v(rows[k]);
    return out;
  }

  template <class M>
  M weighted(M m) const {
    const std::vector<int>& rows = monitor_.task_rows();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k] >= 3) m.row(static_cast<Eigen::Index>(k)) *= options_.orientation_weight;
    }
    return m;
  }

  ResolvedRateOptions options_;
  SingularityMonitor<Robot> monitor_;
  int dof_;
  JointLimits limits_;
  DampedLeastSquares dls_;
  Eigen::Matrix4d start_ = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d target_ = Eigen::Matrix4d::Identity();
  Eigen::Vector3d line_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_ = Eigen::Vector3d::Zero();
  double rate_ = 0.0;  // nominal ds/dt
  double s_ = 1.0;
  bool done_ = true;
};

}  // namespace kinegen::runtime
