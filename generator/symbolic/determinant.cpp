#include "symbolic/determinant.hpp"

#include <unordered_map>

#include "symbolic/budget.hpp"
#include "symbolic/flint_form.hpp"
#include "symbolic/flint_minors.hpp"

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

// The same expansion over FLINT: the products and their normal form cost a fraction of GiNaC's.
struct FlintLaplace {
  const FlintNormalForm& nf;
  std::vector<std::vector<FlintQPoly>> m;  // the columns taken, in order
  std::unordered_map<unsigned, FlintQPoly> memo;

  FlintQPoly minor(size_t row, unsigned mask) {
    const auto* ctx = nf.ring().qctx();
    FlintQPoly r(nf.ring());
    if (row == m.size()) {
      fmpq_mpoly_one(r.get(), ctx);
      return r;
    }
    auto it = memo.find(mask);
    if (it != memo.end()) return it->second;
    FlintQPoly term(nf.ring());
    int sign = 1;
    for (size_t c = 0; c < m[row].size(); ++c) {
      if (!(mask & (1u << c))) continue;
      const FlintQPoly& a = m[row][c];
      if (!fmpq_mpoly_is_zero(a.get(), ctx)) {
        const FlintQPoly sub = minor(row + 1, mask & ~(1u << c));
        if (!fmpq_mpoly_is_zero(sub.get(), ctx)) {
          fmpq_mpoly_mul(term.get(), a.get(), sub.get(), ctx);
          term = nf.reduce(term);
          budget_check_terms("determinant", static_cast<size_t>(term.terms()));
          (sign > 0 ? fmpq_mpoly_add : fmpq_mpoly_sub)(r.get(), r.get(), term.get(), ctx);
        }
      }
      sign = -sign;
    }
    budget_check_terms("determinant", static_cast<size_t>(r.terms()));
    memo.emplace(mask, r);
    return r;
  }
};

}  // namespace

FlintMinors::FlintMinors(const Ring& ring, const SymMatrix& m) : nf_(ring) {
  for (const auto& row : m) {
    entries_.emplace_back();
    for (const auto& e : row) entries_.back().push_back(nf_.from_ex(e));
  }
}

FlintQPoly FlintMinors::minor(const std::vector<int>& rows, const std::vector<int>& cols) const {
  FlintLaplace l{nf_, {}, {}};
  for (int r : rows) {
    l.m.emplace_back();
    for (int c : cols) l.m.back().push_back(entries_[r][c]);
  }
  return l.minor(0, (1u << cols.size()) - 1);
}

ex determinant_of_columns(const Ring& ring, const SymMatrix& m, const std::vector<int>& cols) {
  try {
    std::vector<int> rows(m.size());
    for (size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<int>(r);
    return from_flint(FlintMinors(ring, m).minor(rows, cols));
  } catch (const std::invalid_argument&) {  // an entry outside the ring's symbols: GiNaC
  }
  Laplace l{ring, m, cols, {}};
  return l.minor(0, (1u << cols.size()) - 1);
}

ex determinant(const Ring& ring, const SymMatrix& m) {
  std::vector<int> cols(m.empty() ? 0 : m[0].size());
  for (size_t i = 0; i < cols.size(); ++i) cols[i] = static_cast<int>(i);
  return determinant_of_columns(ring, m, cols);
}

}  // namespace kinegen
