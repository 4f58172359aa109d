#include "symbolic/numeric_eval.hpp"

#include <cmath>
#include <stdexcept>

#include "symbolic/canonical.hpp"

namespace kinegen {

using namespace GiNaC;

NumericEvaluator::NumericEvaluator(const Ring& ring) : ring_(ring) {
  for (const auto& [s, v] : ring.parameters()) symbols_.push_back(s);
  for (const auto& a : ring.algebraic_constants()) symbols_.push_back(a.sym);
  for (const auto& j : ring.joints()) {
    if (j.type == JointType::Prismatic) symbols_.push_back(j.q);
  }
  for (const auto& t : ring.trig_pairs()) {
    symbols_.push_back(t.c);
    symbols_.push_back(t.s);
  }
}

std::vector<double> NumericEvaluator::slots(const std::vector<double>& q) const {
  exmap m = ring_.numeric_point(q);
  std::vector<double> v;
  v.reserve(symbols_.size());
  for (const auto& s : symbols_) v.push_back(ex_to<numeric>(m.at(s)).to_double());
  return v;
}

NumericEvaluator::Compiled NumericEvaluator::compile(const ex& polynomial) const {
  Compiled c;
  for (const auto& t : canonical_terms(ring_, polynomial)) {
    Compiled::Term term{t.coeff.to_double(), {}};
    for (const auto& [s, k] : t.symbols) {
      int slot = -1;
      for (size_t i = 0; i < symbols_.size(); ++i)
        if (symbols_[i].is_equal(s)) slot = static_cast<int>(i);
      if (slot < 0) throw std::logic_error("symbol outside the ring: " + kinegen::to_string(s));
      term.powers.emplace_back(slot, k);
    }
    c.terms.push_back(std::move(term));
  }
  return c;
}

double NumericEvaluator::eval(const Compiled& c, const std::vector<double>& v) {
  double sum = 0;
  for (const auto& t : c.terms) {
    double x = t.coeff;
    for (auto [slot, k] : t.powers)
      for (int i = 0; i < k; ++i) x *= v[slot];
    sum += x;
  }
  return sum;
}

}  // namespace kinegen
