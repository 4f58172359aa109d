#include "analysis/rank_branches.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "symbolic/exact_rank.hpp"

namespace kinegen {

using namespace GiNaC;

Branch branch_rank(Ring& ring, const SymMatrix& J, const NumericJacobian& numeric_J,
                   const ex& factor, int joint, double value, std::mt19937_64& rng) {
  Branch b{value, 0, false, {}};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> q = random_configuration(ring, rng);
    q[joint] = value;
    const int r = numeric_J.rank_at(q);
    if (k == 0 || r > b.rank) b.rank = r, b.sample = q;
  }
  const JointVariable& v = ring.joints()[joint];
  const double m = value / (M_PI / 12);
  if (v.type != JointType::Revolute || std::fabs(m - std::round(m)) > 1e-9) return b;
  auto [c, s] = ring.multiple_of_15deg(static_cast<int>(std::lround(m)));
  exmap fixed{{v.c, c}, {v.s, s}};
  if (!ring.reduce(factor.subs(fixed)).is_zero() || ring.has_joint_symbols(factor.subs(fixed)))
    return b;
  int r = 0;
  for (int k = 0; k < 2; ++k) {
    exmap point = random_rational_point(ring, rng);
    for (auto& [sym, val] : fixed) point[sym] = val;
    r = std::max(r, exact_rank(ring, J, point).rank);
  }
  b.rank = r;
  b.exact = true;
  return b;
}

Statement branch_statement(const Ring& ring, int joint, const std::vector<double>& values) {
  const std::string& q = ring.joints()[joint].name;
  std::string text, plain, latex;
  for (double v : values) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6g rad (%.6g deg)", v, v * 180 / M_PI);
    text += (text.empty() ? "" : ", ") + std::string(buf);
    std::snprintf(buf, sizeof buf, "%.17g", v);
    plain = values.size() == 1 ? q + " - (" + buf + ")"
                               : plain + (plain.empty() ? "" : "*") + "(" + q + " - (" + buf + "))";
  }
  text = values.size() == 1 ? q + " = " + text : q + " in {" + text + "}";
  latex = text;
  return {text, plain, latex};
}

}  // namespace kinegen
