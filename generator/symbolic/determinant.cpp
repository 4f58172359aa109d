#include "symbolic/determinant.hpp"

#include <unordered_map>

#include "analysis/budget.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

struct Laplace {
  const Ring& ring;
  const SymMatrix& m;
  const std::vector<int>& cols;
  std::unordered_map<unsigned, ex> memo;

  // det of rows [row, k) on the columns whose bits are set in mask.
  ex minor(size_t row, unsigned mask) {
    if (row == m.size()) return 1;
    auto it = memo.find(mask);
    if (it != memo.end()) return it->second;
    exvector terms;
    int sign = 1;
    for (size_t c = 0; c < cols.size(); ++c) {
      if (!(mask & (1u << c))) continue;
      const ex& a = m[row][cols[c]];
      if (!a.is_zero()) {
        ex sub = minor(row + 1, mask & ~(1u << c));
        if (!sub.is_zero()) {
          terms.push_back(ring.reduce(sign * a * sub));
          budget_check("determinant", terms.back());  // --max-seconds / --max-terms
        }
      }
      sign = -sign;
    }
    ex r = terms.empty() ? ex(0) : ring.reduce(add(terms));
    budget_check("determinant", r);
    memo.emplace(mask, r);
    return r;
  }
};

}  // namespace

ex determinant_of_columns(const Ring& ring, const SymMatrix& m, const std::vector<int>& cols) {
  Laplace l{ring, m, cols, {}};
  return l.minor(0, (1u << cols.size()) - 1);
}

ex determinant(const Ring& ring, const SymMatrix& m) {
  std::vector<int> cols(m.empty() ? 0 : m[0].size());
  for (size_t i = 0; i < cols.size(); ++i) cols[i] = static_cast<int>(i);
  return determinant_of_columns(ring, m, cols);
}

int exact_rank_at_random_point(const Ring& ring, const SymMatrix& m, std::mt19937_64& rng) {
  exmap point;
  std::uniform_int_distribution<int> num(-40, 40), den(1, 23);
  auto rational = [&] { return numeric(num(rng), den(rng)); };
  for (const auto& [s, v] : ring.parameters()) point[s] = v;
  for (const auto& j : ring.joints())
    if (j.type == JointType::Prismatic) point[j.q] = rational();
  for (const auto& t : ring.trig_pairs()) {
    // Rational points on the circle: t = tan(angle/2). Constant angles get a nearby one.
    numeric tt = t.joint >= 0 ? rational()
                              : numeric(static_cast<long>(std::llround(std::tan(t.value / 2) * 1e6)),
                                        1000000);
    point[t.c] = (1 - tt * tt) / (1 + tt * tt);
    point[t.s] = 2 * tt / (1 + tt * tt);
  }
  const size_t rows = m.size(), cols = m.empty() ? 0 : m[0].size();
  std::vector<std::vector<numeric>> a(rows, std::vector<numeric>(cols));
  for (size_t r = 0; r < rows; ++r)
    for (size_t c = 0; c < cols; ++c) a[r][c] = ex_to<numeric>(m[r][c].subs(point));
  int rank = 0;
  for (size_t c = 0; c < cols && rank < static_cast<int>(rows); ++c) {
    size_t piv = rank;
    while (piv < rows && a[piv][c].is_zero()) ++piv;
    if (piv == rows) continue;
    std::swap(a[piv], a[rank]);
    for (size_t r = rank + 1; r < rows; ++r) {
      if (a[r][c].is_zero()) continue;
      numeric f = a[r][c] / a[rank][c];
      for (size_t k = c; k < cols; ++k) a[r][k] -= f * a[rank][k];
    }
    ++rank;
  }
  return rank;
}

}  // namespace kinegen
