#include "symbolic/exact_rank.hpp"

#include <cmath>

namespace kinegen {

using namespace GiNaC;

exmap random_rational_point(const Ring& ring, std::mt19937_64& rng, const exmap& fixed) {
  exmap point;
  std::uniform_int_distribution<int> num(-40, 40), den(1, 23);
  auto rational = [&] { return numeric(num(rng), den(rng)); };
  for (const auto& [s, v] : ring.parameters()) point[s] = v;
  for (const auto& j : ring.joints())
    if (j.type == JointType::Prismatic) point[j.q] = rational();
  for (const auto& t : ring.trig_pairs()) {
    if (!t.sum_of.empty()) continue;
    // Constant angles get a rational point on the circle near their true value.
    numeric tt =
        t.joint >= 0
            ? rational()
            : numeric(static_cast<long>(std::llround(std::tan(t.value / 2) * 1e6)), 1000000);
    point[t.c] = (1 - tt * tt) / (1 + tt * tt);
    point[t.s] = 2 * tt / (1 + tt * tt);
  }
  for (const auto& [k, v] : fixed) point[k] = v;
  return point;
}

namespace {

// Row echelon form; returns pivot columns.
std::vector<int> pivots(std::vector<std::vector<numeric>> a) {
  const size_t rows = a.size(), cols = rows ? a[0].size() : 0;
  std::vector<int> piv_cols;
  size_t rank = 0;
  for (size_t c = 0; c < cols && rank < rows; ++c) {
    size_t piv = rank;
    while (piv < rows && a[piv][c].is_zero()) ++piv;
    if (piv == rows) continue;
    std::swap(a[piv], a[rank]);
    for (size_t r = rank + 1; r < rows; ++r) {
      if (a[r][c].is_zero()) continue;
      numeric f = a[r][c] / a[rank][c];
      for (size_t k = c; k < cols; ++k) a[r][k] -= f * a[rank][k];
    }
    piv_cols.push_back(static_cast<int>(c));
    ++rank;
  }
  return piv_cols;
}

}  // namespace

ExactRank exact_rank(const SymMatrix& m, const exmap& point) {
  const size_t rows = m.size(), cols = rows ? m[0].size() : 0;
  std::vector<std::vector<numeric>> a(rows, std::vector<numeric>(cols));
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) a[r][c] = ex_to<numeric>(m[r][c].subs(point));
  ExactRank out;
  out.cols = pivots(a);
  out.rank = static_cast<int>(out.cols.size());
  // Rows: pivots of the transpose restricted to the independent columns.
  std::vector<std::vector<numeric>> t(out.cols.size(), std::vector<numeric>(rows));
  for (size_t i = 0; i < out.cols.size(); ++i)
    for (size_t r = 0; r < rows; ++r) t[i][r] = a[r][out.cols[i]];
  out.rows = pivots(t);
  return out;
}

exmap substitution(const Ring& ring, const std::vector<JointValue>& values) {
  exmap m;
  for (const auto& v : values) {
    const auto& j = ring.joints()[v.joint];
    switch (v.kind) {
      case JointValue::Kind::Zero:
        m[j.c] = 1, m[j.s] = 0;
        break;
      case JointValue::Kind::Pi:
        m[j.c] = -1, m[j.s] = 0;
        break;
      case JointValue::Kind::HalfPi:
        m[j.c] = 0, m[j.s] = 1;
        break;
      case JointValue::Kind::MinusHalfPi:
        m[j.c] = 0, m[j.s] = -1;
        break;
      case JointValue::Kind::ZeroExtension:
        m[j.q] = 0;
        break;
    }
  }
  return m;
}

}  // namespace kinegen
