#include "symbolic/numeric_jacobian.hpp"

#include <algorithm>
#include <cmath>

namespace kinegen {

int numeric_rank(const Eigen::VectorXd& s) {
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    rank += s[i] > kNumericRankTolerance * std::max(1.0, s[0]);
  return rank;
}

NumericJacobian::NumericJacobian(const Ring& ring, const SymMatrix& J)
    : evaluator_(ring),
      rows_(static_cast<int>(J.size())),
      cols_(J.empty() ? 0 : static_cast<int>(J[0].size())) {
  for (const auto& row : J)
    for (const auto& e : row) entries_.push_back(evaluator_.compile(e));
}

Eigen::MatrixXd NumericJacobian::at(const std::vector<double>& q) const {
  const std::vector<double> slots = evaluator_.slots(q);
  Eigen::MatrixXd M(rows_, cols_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c)
      M(r, c) = NumericEvaluator::eval(entries_[static_cast<size_t>(r) * cols_ + c], slots);
  return M;
}

Eigen::VectorXd NumericJacobian::singular_values(const std::vector<double>& q) const {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(at(q)).singularValues();
}

std::vector<double> random_configuration(const Ring& ring, std::mt19937_64& rng,
                                         const JointBox& box) {
  // New distributions per draw take the same numbers from rng as shared ones (libstdc++'s
  // uniform_real_distribution keeps no state), so callers may interleave their own draws.
  std::uniform_real_distribution<double> angle(-M_PI, M_PI),
      extension(kPrismaticDrawLo, kPrismaticDrawHi);
  std::vector<double> q(ring.joints().size());
  for (size_t j = 0; j < q.size(); ++j) {
    if (j < box.size() && box[j])
      q[j] = std::uniform_real_distribution<double>(box[j]->first, box[j]->second)(rng);
    else
      q[j] = ring.joints()[j].type == JointType::Revolute ? angle(rng) : extension(rng);
  }
  return q;
}

}  // namespace kinegen
