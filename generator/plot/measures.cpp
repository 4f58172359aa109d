#include "plot/measures.hpp"

#include <stdexcept>

namespace kinegen::plot {

ViewJacobian::ViewJacobian(const Analysis& a, ViewEvaluator& ev) : ev_(ev) {
  const auto& rows = a.model.task_rows;
  rows_ = static_cast<int>(rows.size());
  cols_ = a.model.dof();
  if (cols_ > kMaxPlotJoints)
    throw std::invalid_argument("plot: at most " + std::to_string(kMaxPlotJoints) + " joints");
  for (int r : rows)
    for (int c = 0; c < cols_; ++c) entries_.push_back(ev.compile(a.jacobian[r][c]));
}

void ViewJacobian::at_node(int i, int j, JMat& J) const {
  J.resize(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c)
      J(r, c) = ev_.eval_node(entries_[static_cast<size_t>(r) * cols_ + c], i, j);
}

void ViewJacobian::at(double x, double y, JMat& J) const {
  J.resize(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c)
      J(r, c) = ev_.eval(entries_[static_cast<size_t>(r) * cols_ + c], x, y);
}

namespace {

// Gram eigenvalues (largest first, as singular values) into s; returns false where sigma_r has
// lost its digits and a Jacobi SVD is needed.
template <typename Gram>
bool from_gram(const Gram& G, int k, int r, double* s) {
  Eigen::SelfAdjointEigenSolver<Gram> es(G, Eigen::EigenvaluesOnly);
  const auto& ev = es.eigenvalues();  // ascending
  for (int i = 0; i < k; ++i) s[i] = std::sqrt(std::max(0.0, ev(k - 1 - i)));
  const int idx = std::min(std::max(r, 1), k) - 1;
  return s[idx] >= 1e-4 * s[0];
}

}  // namespace

int singular_values(const JMat& J, int r, double* s) {
  const int m = static_cast<int>(J.rows()), n = static_cast<int>(J.cols());
  const int k = std::min(m, n);
  if (k == 0) return 0;
  bool ok;
  if (m == 6 && n == 6) {  // the common case, with fixed sizes throughout (about twice as fast)
    const Eigen::Matrix<double, 6, 6> F = J;
    const Eigen::Matrix<double, 6, 6> G = F.transpose() * F;
    ok = from_gram(G, 6, r, s);
  } else {
    using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
    const Gram G = m <= n ? Gram(J * J.transpose()) : Gram(J.transpose() * J);
    ok = from_gram(G, k, r, s);
  }
  if (!ok) {
    Eigen::JacobiSVD<JMat> svd(J);
    const auto& sv = svd.singularValues();
    for (int i = 0; i < k; ++i) s[i] = sv(i);
  }
  return k;
}

}  // namespace kinegen::plot
