// Eigen views of the raw-pointer API of generated robots, which writes column-major arrays:
// forward -> 16 values, frames -> 16 * dof, jacobian -> 6 * dof (rows vx vy vz wx wy wz).
//
//   namespace r = kinegen::robots::puma560;
//   double t[16];
//   r::forward(q, r::Params{}, t);
//   Eigen::Vector3d p = as_matrix4(t).block<3, 1>(0, 3);               // view, no copy
//   Eigen::Matrix4d T = eval_forward(&r::forward<double>, q, r::Params{});   // owning
//   Eigen::MatrixXd J = eval_jacobian(&r::jacobian<double>, r::dof, q, r::Params{});
//
// The eval_* helpers call fn(q, extra..., out), so they take both a generated function with its
// Params and a plain callable fn(q, out).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <vector>

namespace kinegen::runtime {

using JacobianMap = Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic>>;
using ConstJacobianMap = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>;

// Views over caller-owned storage; Map assumes no alignment, so any double array works.
inline Eigen::Map<const Eigen::Matrix4d> as_matrix4(const double* t) {
  return Eigen::Map<const Eigen::Matrix4d>(t);
}
inline Eigen::Map<Eigen::Matrix4d> as_matrix4(double* t) { return Eigen::Map<Eigen::Matrix4d>(t); }

inline ConstJacobianMap as_jacobian(const double* j, int dof) {
  return ConstJacobianMap(j, 6, dof);
}
inline JacobianMap as_jacobian(double* j, int dof) { return JacobianMap(j, 6, dof); }

// Frame i (T_0^{i+1}) inside a frames() array.
inline Eigen::Map<const Eigen::Matrix4d> frame_at(const double* frames, int i) {
  return as_matrix4(frames + 16 * i);
}

template <class Fn, class... Extra>
Eigen::Matrix4d eval_forward(Fn&& fn, const double* q, const Extra&... extra) {
  Eigen::Matrix4d t;
  std::invoke(fn, q, extra..., t.data());
  return t;
}

template <class Fn, class... Extra>
std::vector<Eigen::Matrix4d> eval_frames(Fn&& fn, int dof, const double* q, const Extra&... extra) {
  std::vector<double> raw(16 * static_cast<std::size_t>(dof));
  std::invoke(fn, q, extra..., raw.data());
  std::vector<Eigen::Matrix4d> result;
  result.reserve(static_cast<std::size_t>(dof));
  for (int i = 0; i < dof; ++i) result.emplace_back(frame_at(raw.data(), i));
  return result;
}

template <class Fn, class... Extra>
Eigen::MatrixXd eval_jacobian(Fn&& fn, int dof, const double* q, const Extra&... extra) {
  Eigen::MatrixXd j(6, dof);  // MatrixXd is column-major, the generated layout
  std::invoke(fn, q, extra..., j.data());
  return j;
}

}  // namespace kinegen::runtime
