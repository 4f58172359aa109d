#include "codegen/functions/factor_form.hpp"

#include <set>
#include <vector>

#include "codegen/lowering.hpp"

namespace kinegen {

namespace {

// Multiplications and additions to evaluate e, counting each angle-sum pair it needs (and the
// shorter sums that pair is built from) at the four products and two sums that build it.
int cost(const Ring& ring, const GiNaC::ex& e) {
  CodeBuilder b;
  Lowering low(ring, b);
  low.value(e);
  std::set<std::vector<int>> pairs;
  for (const auto& t : ring.trig_pairs())
    if (!t.sum_of.empty() && (e.has(t.c) || e.has(t.s)))
      for (size_t n = 2; n <= t.sum_of.size(); ++n)
        pairs.insert(std::vector<int>(t.sum_of.begin(), t.sum_of.begin() + static_cast<long>(n)));
  return b.multiplications() + b.additions() + 6 * static_cast<int>(pairs.size());
}

bool has_angle_sums(const Ring& ring, const GiNaC::ex& e) {
  for (const auto& t : ring.trig_pairs())
    if (!t.sum_of.empty() && (e.has(t.c) || e.has(t.s))) return true;
  return false;
}

}  // namespace

const GiNaC::ex& factor_form(const Analysis& a, std::size_t k) {
  const GiNaC::ex& expanded = a.factorization.factors[k].expr;
  if (k >= a.conditions.size() || !a.conditions[k].factor.expr.is_equal(expanded)) return expanded;
  const GiNaC::ex& with_sums = a.conditions[k].display;
  const int dof = a.model.dof();
  if (has_angle_sums(*a.ring, with_sums) && angle_sum_name('c', {0, 1}, dof).empty())
    return expanded;
  return cost(*a.ring, with_sums) < cost(*a.ring, expanded) ? with_sums : expanded;
}

}  // namespace kinegen
