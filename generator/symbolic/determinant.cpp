#include "symbolic/determinant.hpp"

#include <unordered_map>

#include "symbolic/budget.hpp"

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

}  // namespace kinegen
