#include "plot/measures.hpp"

#include <stdexcept>

namespace kinegen::plot {

ViewJacobian::ViewJacobian(const Analysis& a, ViewEvaluator& ev) : ev_(ev) {
  const auto& rows = a.spec.task_rows;
  rows_ = static_cast<int>(rows.size());
  cols_ = a.spec.dof();
  if (cols_ > kMaxPlotJoints)
    throw std::invalid_argument("plot: at most " + std::to_string(kMaxPlotJoints) + " joints");
  for (int r : rows)
    for (int c = 0; c < cols_; ++c) entries_.push_back(ev.compile(a.jacobian[r][c]));
}

void ViewJacobian::at_node(int i, int j, JMat& J) const {
  J.resize(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) J(r, c) = ev_.eval_node(entries_[static_cast<size_t>(r) * cols_ + c], i, j);
}

void ViewJacobian::at(double x, double y, JMat& J) const {
  J.resize(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) J(r, c) = ev_.eval(entries_[static_cast<size_t>(r) * cols_ + c], x, y);
}

int singular_values(const JMat& J, int r, double* s) {
  using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const int m = static_cast<int>(J.rows()), n = static_cast<int>(J.cols());
  const int k = std::min(m, n);
  if (k == 0) return 0;
  Gram G = m <= n ? Gram(J * J.transpose()) : Gram(J.transpose() * J);
  Eigen::SelfAdjointEigenSolver<Gram> es(G, Eigen::EigenvaluesOnly);
  const auto& ev = es.eigenvalues();  // ascending
  for (int i = 0; i < k; ++i) s[i] = std::sqrt(std::max(0.0, ev(k - 1 - i)));
  const int idx = std::min(std::max(r, 1), k) - 1;
  if (!(s[idx] >= 1e-4 * s[0])) {
    Eigen::JacobiSVD<JMat> svd(J);
    const auto& sv = svd.singularValues();
    for (int i = 0; i < k; ++i) s[i] = sv(i);
  }
  return k;
}

}  // namespace kinegen::plot
