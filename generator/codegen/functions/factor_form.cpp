#include "codegen/functions/factor_form.hpp"

#include <set>
#include <vector>

#include "codegen/lowering.hpp"

namespace kinegen {

namespace {

std::set<std::vector<int>> sums_in(const Ring& ring, const GiNaC::ex& e) {
  return angle_sums_needed(ring, [&](const TrigPair& t) { return e.has(t.c) || e.has(t.s); });
}

// Multiplications and additions to evaluate e, counting each angle-sum pair it needs (and the
// shorter sums that pair is built from) at the four products and two sums that build it.
int cost(const Ring& ring, const GiNaC::ex& e) {
  CodeBuilder b;
  Lowering low(ring, b);
  low.value(e);
  return b.multiplications() + b.additions() + 6 * static_cast<int>(sums_in(ring, e).size());
}

}  // namespace

FactorValues factor_values(const Analysis& a, CodeBuilder& b, Lowering& low) {
  FactorValues out;
  if (a.identically_singular) return out;
  for (std::size_t k = 0; k < a.factorization.factors.size(); ++k) {
    out.value.push_back(low.value(factor_form(a, k)));
    CodeValue p = CodeBuilder::num(1);
    for (int i = 0; i < a.factorization.factors[k].power; ++i) p = b.mul(p, out.value.back());
    out.powered.push_back(p);
  }
  return out;
}

const GiNaC::ex& factor_form(const Analysis& a, std::size_t k) {
  const GiNaC::ex& expanded = a.factorization.factors[k].expr;
  if (k >= a.conditions.size() || !a.conditions[k].factor.expr.is_equal(expanded)) return expanded;
  const GiNaC::ex& with_sums = a.conditions[k].display;
  const int dof = a.model.dof();
  if (!sums_in(*a.ring, with_sums).empty() && angle_sum_name('c', {0, 1}, dof).empty())
    return expanded;
  return cost(*a.ring, with_sums) < cost(*a.ring, expanded) ? with_sums : expanded;
}

}  // namespace kinegen
