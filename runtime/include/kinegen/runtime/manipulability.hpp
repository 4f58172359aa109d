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

#include "kinegen/runtime/dls.hpp"
#include "kinegen/runtime/robot.hpp"

namespace kinegen::runtime {

// w at q, and dw/dq (dof values) in grad. Where J loses rank (w = 0) w is not differentiable
// (it behaves like |x| there): grad is then 0, and the caller sees w = 0.
template <class Robot>
requires HasJacobianHessian<Robot>
double manipulability_gradient(const Robot& robot, const double* q, double* grad) {
  const int n = dof_of(robot);
  const std::vector<int> rows = task_rows_of(robot);
  std::array<double, 6 * kMaxDof> j{};
  std::array<double, 6 * kMaxDof * kMaxDof> h{};  // on the stack: called every control cycle
  robot.jacobian(q, j.data());
  robot.jacobian_hessian(q, h.data());
  const TaskJacobian J = select_rows(j.data(), n, rows);
  const GramMatrix gram = J * J.transpose();
  const Eigen::LDLT<GramMatrix> ldlt(gram);
  const double det = gram.determinant();
  const double w = det > 0.0 ? std::sqrt(det) : 0.0;
  for (int k = 0; k < n; ++k) grad[k] = 0.0;
  if (!(w > 0.0) || ldlt.info() != Eigen::Success) return w;
  // tr(G^-1 dJ J^T) = tr(J^T G^-1 dJ) = sum of (G^-1 J)(:, c) . dJ(:, c)
  const TaskJacobian m = ldlt.solve(J);
  for (int k = 0; k < n; ++k) {
    const TaskJacobian dJ = select_rows(h.data() + static_cast<std::ptrdiff_t>(6 * n) * k, n, rows);
    grad[k] = w * (m.array() * dJ.array()).sum();
  }
  return w;
}

}  // namespace kinegen::runtime
