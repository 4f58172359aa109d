// Yoshikawa's manipulability w(q) = sqrt(det(J J^T)) of the task Jacobian (rows task_rows()) and
// its exact gradient, from J and dJ/dq (generated jacobian() and jacobian_hessian()):
//   dw/dq_k = w * tr((J J^T)^-1 dJ/dq_k J^T).
// For a square task Jacobian w = |det J|. Climbing the gradient in the null space of J moves a
// redundant arm away from the configurations where it loses rank without moving the tool.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "kinegen/runtime/dls.hpp"
#include "kinegen/runtime/robot.hpp"

namespace kinegen::runtime {

// w of the task Jacobian J (rows `rows` of the 6 x dof Jacobian), and dw/dq (J.cols() values) in
// grad, from dJ/dq (6 x dof x dof, as jacobian_hessian() writes it). Where J loses rank (w = 0)
// w is not differentiable (it behaves like |x| there): grad is then 0, and the caller sees w = 0.
inline double manipulability_gradient(const TaskJacobian& J, const double* dJdq,
                                      const std::vector<int>& rows, double* grad) {
  const auto n = J.cols();
  for (Eigen::Index k = 0; k < n; ++k) grad[k] = 0.0;
  const Eigen::LDLT<GramMatrix> ldlt(GramMatrix(J * J.transpose()));
  if (ldlt.info() != Eigen::Success) return 0.0;
  const double det = ldlt.vectorD().prod();  // det(J J^T): the pivots' product
  if (!(det > 0.0)) return 0.0;
  const double w = std::sqrt(det);
  // tr(G^-1 dJ J^T) = sum of (G^-1 J) .* dJ, G = J J^T symmetric.
  const TaskJacobian m = ldlt.solve(J);
  for (Eigen::Index k = 0; k < n; ++k) {
    const TaskJacobian dJ = select_rows(dJdq + 6 * n * k, static_cast<int>(n), rows);
    grad[k] = w * (m.array() * dJ.array()).sum();
  }
  return w;
}

// The same at q for a robot with jacobian_hessian().
template <class Robot>
requires HasJacobianHessian<Robot>
double manipulability_gradient(const Robot& robot, const double* q, double* grad) {
  const int n = dof_of(robot);
  std::array<double, 6 * kMaxDof> j{};
  std::array<double, 6 * kMaxDof * kMaxDof> h{};  // on the stack: called every control cycle
  robot.jacobian(q, j.data());
  robot.jacobian_hessian(q, h.data());
  const std::vector<int> rows = task_rows_of(robot);
  return manipulability_gradient(select_rows(j.data(), n, rows), h.data(), rows, grad);
}

}  // namespace kinegen::runtime
