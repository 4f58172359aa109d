// Central-difference Jacobians of any pose function q -> T (4x4). Kept generic so the same code
// checks the DH reference and generated forward kinematics: a Jacobian that is not the derivative
// of its own forward kinematics is wrong no matter what the reference says.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace kinegen::runtime {

namespace detail {

// Calls body(j, T(q + h e_j), T(q - h e_j)) for every joint j.
template <class PoseFn, class Body>
void for_each_central_pair(PoseFn&& pose, int dof, const double* q, double h, Body&& body) {
  if (dof < 0) throw std::invalid_argument("finite difference: negative dof");
  if (!(h > 0.0)) throw std::invalid_argument("finite difference: step h must be positive");
  std::vector<double> qp(q, q + dof);
  std::vector<double> qm(q, q + dof);
  for (std::size_t j = 0; j < qp.size(); ++j) {
    qp[j] = q[j] + h;
    qm[j] = q[j] - h;
    const Eigen::Matrix4d tp = pose(qp.data());
    const Eigen::Matrix4d tm = pose(qm.data());
    body(static_cast<Eigen::Index>(j), tp, tm);
    qp[j] = q[j];
    qm[j] = q[j];
  }
}

}  // namespace detail

// 3 x dof: d(tool position)/dq. `pose` is callable as Eigen::Matrix4d(const double* q).
template <class PoseFn>
Eigen::MatrixXd finite_difference_linear_jacobian(PoseFn&& pose, int dof, const double* q,
                                                  double h) {
  Eigen::MatrixXd jv(3, dof);
  detail::for_each_central_pair(
      pose, dof, q, h, [&](Eigen::Index j, const Eigen::Matrix4d& tp, const Eigen::Matrix4d& tm) {
        jv.col(j) = (tp.block<3, 1>(0, 3) - tm.block<3, 1>(0, 3)) / (2 * h);
      });
  return jv;
}

// 3 x dof: angular velocity per unit joint rate. dR/dq R^T is exactly skew ([w]x); its central
// difference is skew only up to O(h^2), so the skew part is taken before reading w off.
template <class PoseFn>
Eigen::MatrixXd finite_difference_angular_jacobian(PoseFn&& pose, int dof, const double* q,
                                                   double h) {
  const Eigen::Matrix3d r = pose(q).template block<3, 3>(0, 0);
  Eigen::MatrixXd jw(3, dof);
  detail::for_each_central_pair(
      pose, dof, q, h, [&](Eigen::Index j, const Eigen::Matrix4d& tp, const Eigen::Matrix4d& tm) {
        const Eigen::Matrix3d dr = (tp.block<3, 3>(0, 0) - tm.block<3, 3>(0, 0)) / (2 * h);
        const Eigen::Matrix3d w = dr * r.transpose();
        const Eigen::Matrix3d s = 0.5 * (w - w.transpose());
        jw.col(j) = Eigen::Vector3d(s(2, 1), s(0, 2), s(1, 0));
      });
  return jw;
}

// 6 x dof, rows vx vy vz wx wy wz: the layout of a geometric Jacobian at the tool origin.
template <class PoseFn>
Eigen::MatrixXd finite_difference_jacobian(PoseFn&& pose, int dof, const double* q, double h) {
  Eigen::MatrixXd j(6, dof);
  j.topRows(3) = finite_difference_linear_jacobian(pose, dof, q, h);
  j.bottomRows(3) = finite_difference_angular_jacobian(pose, dof, q, h);
  return j;
}

}  // namespace kinegen::runtime
