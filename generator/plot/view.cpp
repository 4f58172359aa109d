#include "plot/view.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "symbolic/canonical.hpp"

namespace kinegen::plot {

using namespace GiNaC;

bool ViewPoly::numerically_zero() const {
  for (const auto& t : terms)
    if (std::fabs(t.coeff) > 1e-12 * scale) return false;
  return true;
}

ViewEvaluator::ViewEvaluator(const Ring& ring, const View& view) : ring_(ring), view_(view) {
  for (const auto& [s, v] : ring.numeric_point(view.q)) fixed_[s] = ex_to<numeric>(v).to_double();
  // The plotted joints' own symbols are not fixed.
  for (int j : {view.x, view.y}) {
    const auto& jv = ring.joints()[j];
    if (jv.type == JointType::Revolute) {
      fixed_.erase(jv.c);
      fixed_.erase(jv.s);
    } else {
      fixed_.erase(jv.q);
    }
  }
  // Angle-sum symbols (printing only) that involve a plotted joint cannot be split; they are
  // rejected in compile().
  for (const auto& t : ring.trig_pairs())
    for (int j : t.sum_of)
      if (j == view.x || j == view.y) {
        fixed_.erase(t.c);
        fixed_.erase(t.s);
      }
}

int ViewEvaluator::mono_index(std::vector<Mono>& basis, Mono m) {
  for (size_t k = 0; k < basis.size(); ++k)
    if (basis[k] == m) return static_cast<int>(k);
  basis.push_back(m);
  return static_cast<int>(basis.size()) - 1;
}

ViewPoly ViewEvaluator::compile(const ex& polynomial) {
  const auto& jx = ring_.joints()[view_.x];
  const auto& jy = ring_.joints()[view_.y];
  std::map<std::pair<int, int>, double> merged;  // (ix, iy) -> coefficient, in a fixed order
  std::vector<std::pair<int, int>> order;
  ViewPoly p;
  for (const auto& t : canonical_terms(ring_, polynomial)) {
    double c = t.coeff.to_double();
    Mono mx{0, 0}, my{0, 0};
    for (const auto& entry : t.symbols) {
      // Not a structured binding: clang 14 (the sanitizer build) cannot capture one in a lambda.
      const auto& sym = entry.first;
      const auto k = entry.second;
      auto own = [&](const JointVariable& v, Mono& m) {
        if (v.type == JointType::Revolute) {
          if (sym.is_equal(v.c)) return m[0] += k, true;
          if (sym.is_equal(v.s)) return m[1] += k, true;
          return false;
        }
        return sym.is_equal(v.q) ? (m[0] += k, true) : false;
      };
      if (own(jx, mx) || own(jy, my)) continue;
      auto it = fixed_.find(sym);
      if (it == fixed_.end())
        throw std::logic_error("plot: symbol " + to_string(sym) +
                               " cannot be restricted to the view");
      c *= std::pow(it->second, k);
    }
    // scale: the term's size at a typical point of the plane (|cos|, |sin| <= 1; prismatic at the
    // range end)
    double mag = std::fabs(c);
    if (jx.type == JointType::Prismatic)
      mag *= std::pow(std::max(std::fabs(view_.x_lo), std::fabs(view_.x_hi)), mx[0]);
    if (jy.type == JointType::Prismatic)
      mag *= std::pow(std::max(std::fabs(view_.y_lo), std::fabs(view_.y_hi)), my[0]);
    p.scale += mag;
    const std::pair<int, int> key{mono_index(xmono_, mx), mono_index(ymono_, my)};
    auto [it, fresh] = merged.emplace(key, 0.0);
    if (fresh) order.push_back(key);
    it->second += c;
  }
  for (const auto& key : order) p.terms.push_back({merged[key], key.first, key.second});
  return p;
}

void ViewEvaluator::monomials(int joint, const std::vector<Mono>& basis, double value,
                              double* out) const {
  const bool rev = ring_.joints()[joint].type == JointType::Revolute;
  const double a = rev ? std::cos(value) : value, b = rev ? std::sin(value) : 1.0;
  for (size_t k = 0; k < basis.size(); ++k) {
    double m = 1;
    for (int e = 0; e < basis[k][0]; ++e) m *= a;
    for (int e = 0; e < basis[k][1]; ++e) m *= b;
    out[k] = m;
  }
}

double ViewEvaluator::eval(const ViewPoly& p, double xv, double yv) const {
  std::vector<double> X(xmono_.size()), Y(ymono_.size());
  monomials(view_.x, xmono_, xv, X.data());
  monomials(view_.y, ymono_, yv, Y.data());
  double s = 0;
  for (const auto& t : p.terms) s += t.coeff * X[t.ix] * Y[t.iy];
  return s;
}

void ViewEvaluator::tabulate() {
  xtab_.assign(static_cast<size_t>(view_.nx) * xmono_.size(), 0.0);
  ytab_.assign(static_cast<size_t>(view_.ny) * ymono_.size(), 0.0);
  for (int i = 0; i < view_.nx; ++i)
    monomials(view_.x, xmono_, view_.x_at(i), &xtab_[i * xmono_.size()]);
  for (int j = 0; j < view_.ny; ++j)
    monomials(view_.y, ymono_, view_.y_at(j), &ytab_[j * ymono_.size()]);
}

GridValues ViewEvaluator::grid(const ViewPoly& p) const {
  if (!tabulated()) throw std::logic_error("plot: ViewEvaluator::grid before tabulate()");
  GridValues g{view_.nx, view_.ny, std::vector<double>(static_cast<size_t>(view_.nx) * view_.ny)};
  for (int j = 0; j < view_.ny; ++j)
    for (int i = 0; i < view_.nx; ++i)
      g.v[static_cast<size_t>(j) * view_.nx + i] = eval_node(p, i, j);
  return g;
}

}  // namespace kinegen::plot
