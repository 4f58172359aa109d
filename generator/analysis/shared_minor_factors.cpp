#include "analysis/shared_minor_factors.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include "symbolic/budget.hpp"
#include "symbolic/determinant.hpp"
#include "symbolic/flint_minors.hpp"
#include "symbolic/ring_divisor.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

std::vector<std::vector<int>> subsets(int n, int k) {
  std::vector<std::vector<int>> out;
  std::vector<int> cur;
  std::function<void(int)> rec = [&](int start) {
    if (static_cast<int>(cur.size()) == k) {
      out.push_back(cur);
      return;
    }
    for (int i = start; i < n; ++i) {
      cur.push_back(i);
      rec(i + 1);
      cur.pop_back();
    }
  };
  rec(0);
  return out;
}

// A nonzero minor: in FLINT where J's entries are in the ring's symbols, else in GiNaC.
struct Minor {
  std::optional<FlintQPoly> flint;
  ex expr;
  long terms = 0;
  ex as_ex() const { return flint ? from_flint(*flint) : expr; }
};

}  // namespace

SharedMinorFactors shared_minor_factors(const Ring& ring, const SymMatrix& J, int rank,
                                        bool factor_each) {
  SharedMinorFactors out;
  const int m = static_cast<int>(J.size()), n = J.empty() ? 0 : static_cast<int>(J[0].size());
  std::optional<FlintMinors> flint;
  try {
    flint.emplace(ring, J);
  } catch (const std::invalid_argument&) {  // an entry outside the ring's symbols: GiNaC
  }
  bool first = true;
  // Keeps of `common` the joint factors that f has too, with the least power.
  auto share = [&](const RingFactorization& f) {
    std::vector<RingFactor> joint_factors;
    for (const auto& g : f.factors)
      if (ring.has_joint_symbols(g.expr)) joint_factors.push_back(g);
    if (first) {
      out.common = joint_factors;
      first = false;
      return;
    }
    std::vector<RingFactor> keep;
    for (const auto& c : out.common)
      for (const auto& g : joint_factors)
        if (c.expr.is_equal(g.expr)) keep.push_back({c.expr, std::min(c.power, g.power)});
    out.common = keep;
  };
  std::vector<Minor> pending;  // nonzero minors, still to divide by the shared factors
  for (const auto& cols : subsets(n, rank))
    for (const auto& rows : subsets(m, rank)) {
      ++out.minors;
      Minor minor;
      if (flint) {
        minor.flint = flint->minor(rows, cols);
        minor.terms = minor.flint->terms();
      } else {
        SymMatrix sub;
        for (int r : rows) sub.push_back(J[r]);
        minor.expr = determinant_of_columns(ring, sub, cols);
        minor.terms = static_cast<long>(term_count(minor.expr));
      }
      if (minor.terms == 0) {
        if (factor_each) out.each.push_back({cols, factor_in_ring(ring, 0)});
        continue;
      }
      ++out.nonzero_minors;
      if (factor_each) {
        out.each.push_back({cols, factor_in_ring(ring, minor.as_ex())});
        share(out.each.back().second);
      } else {
        pending.push_back(std::move(minor));
      }
    }
  // The smallest first: factoring is what costs.
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Minor& a, const Minor& b) { return a.terms < b.terms; });
  std::map<ex, RingDivisor, ex_is_less> divisors;  // of the shared factors, for FLINT minors
  for (const auto& minor : pending) {
    budget_check("rank drop");
    if (first) {
      share(factor_in_ring(ring, minor.as_ex()));
      continue;
    }
    if (out.common.empty()) break;  // nothing left to share
    std::vector<RingFactor> keep;
    for (const auto& c : out.common) {
      int k = 0;
      if (minor.flint) {
        const FlintNormalForm& nf = flint->normal_form();
        auto it = divisors.find(c.expr);
        if (it == divisors.end())
          it = divisors.try_emplace(c.expr, ring, nf, nf.reduce(nf.from_ex(c.expr))).first;
        k = it->second.multiplicity(*minor.flint, c.power);
      } else {
        k = multiplicity_in_ring(ring, c.expr, minor.expr, c.power);
      }
      if (k > 0) keep.push_back({c.expr, k});
    }
    out.common = std::move(keep);
  }
  return out;
}

}  // namespace kinegen
