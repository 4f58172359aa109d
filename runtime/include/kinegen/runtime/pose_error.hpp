// Pose errors in the geometric Jacobian's convention (base frame, tool origin, rows vx vy vz wx
// wy wz), so that J * dq approximates the error a step dq removes.
#pragma once

#include <Eigen/Dense>
#include <cmath>

#include "kinegen/runtime/robot.hpp"

namespace kinegen::runtime {

// log(R) as axis * angle, angle in [0, pi]. Through the unit quaternion rather than from the trace:
// acos of the trace loses half the digits near the identity, which is exactly where an IK residual
// of 1e-10 rad has to be measured.
inline Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond quat(r);
  quat.normalize();
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();  // shortest rotation
  const double n = quat.vec().norm();
  if (n == 0.0) return Eigen::Vector3d::Zero();
  return quat.vec() * (2.0 * std::atan2(n, quat.w()) / n);
}

// [p_target - p; log(R_target R^T)]: the twist that, held for unit time, carries `current` onto
// `target` (to first order), with the angular part in the base frame like J's rows 3..5.
inline Twist pose_error(const Eigen::Matrix4d& target, const Eigen::Matrix4d& current) {
  Twist e;
  e.head<3>() = target.block<3, 1>(0, 3) - current.block<3, 1>(0, 3);
  e.tail<3>() = rotation_vector(target.block<3, 3>(0, 0) * current.block<3, 3>(0, 0).transpose());
  return e;
}

}  // namespace kinegen::runtime
