// The Jacobian restricted to a view, evaluated numerically, and the measures of closeness to a
// singularity computed from it.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "analysis/analysis.hpp"
#include "plot/view.hpp"

namespace kinegen::plot {

inline constexpr int kMaxPlotJoints = 12;
using JMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxPlotJoints>;

// The task Jacobian (base frame, tool origin, the spec's task rows) over a view.
class ViewJacobian {
 public:
  ViewJacobian(const Analysis& a, ViewEvaluator& ev);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  void at_node(int i, int j, JMat& J) const;  // needs ev.tabulate()
  void at(double x, double y, JMat& J) const;

 private:
  ViewEvaluator& ev_;
  int rows_ = 0, cols_ = 0;
  std::vector<ViewPoly> entries_;  // row-major
};

// Singular values of J, largest first (min(rows, cols) of them). From the eigenvalues of the Gram
// matrix, which is several times faster than an SVD; where sigma_r (r = the generic rank) is below
// 1e-4 of sigma_1 the Gram matrix has lost the digits, and a Jacobi SVD is used instead.
int singular_values(const JMat& J, int r, double* s);

}  // namespace kinegen::plot
