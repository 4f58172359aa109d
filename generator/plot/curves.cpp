#include "plot/curves.hpp"

#include <algorithm>
#include <cmath>

#include "report/solution_text.hpp"
#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen::plot {

using namespace GiNaC;

namespace {

// The zero set of one factor in the view, as polylines of joint values.
void trace(const Analysis& a, ViewEvaluator& ev, const ex& factor, const SolutionSet& sol,
           Curve& c) {
  const View& v = ev.view();
  ViewPoly p = ev.compile(factor);
  if (p.numerically_zero()) {
    c.everywhere = true;
    return;
  }
  if (sol.kind == SolutionSet::Kind::JointValues && (sol.joint == v.x || sol.joint == v.y)) {
    // Straight lines at the solved values (every 2 pi shift inside the range), with a vertex at
    // every grid node across, so each vertex lies on a grid line.
    const bool along_x = sol.joint == v.x;
    const double lo = along_x ? v.x_lo : v.y_lo, hi = along_x ? v.x_hi : v.y_hi;
    const bool rev = a.model.joints[sol.joint].type == JointType::Revolute;
    std::vector<double> at;
    for (double q0 : sol.values) {
      for (int k = -3; k <= 3; ++k) {
        const double q = q0 + (rev ? 2 * M_PI * k : 0.0);
        if (!rev && k != 0) continue;
        if (q < lo - 1e-9 * (hi - lo) || q > hi + 1e-9 * (hi - lo)) continue;
        const double qq = std::clamp(q, lo, hi);
        if (std::none_of(at.begin(), at.end(), [&](double z) { return std::fabs(z - qq) < 1e-9; }))
          at.push_back(qq);
      }
    }
    std::sort(at.begin(), at.end());
    const int across = along_x ? v.ny : v.nx;
    for (double q : at) {
      std::vector<std::array<double, 2>> line;
      for (int k = 0; k < across; ++k)
        line.push_back(along_x ? std::array<double, 2>{q, v.y_at(k)}
                               : std::array<double, 2>{v.x_at(k), q});
      c.lines.push_back(std::move(line));
    }
    return;
  }
  if (!ev.tabulated()) ev.tabulate();
  const GridValues g = ev.grid(p);
  auto f = [&](double u, double w) { return ev.eval(p, v.x_of(u), v.y_of(w)); };
  for (const auto& pl : contour_lines(g, 0.0, f)) {
    std::vector<std::array<double, 2>> line;
    for (const auto& pt : pl) line.push_back({v.x_of(pt[0]), v.y_of(pt[1])});
    if (line.size() >= 2) c.lines.push_back(std::move(line));
  }
}

bool involves_view(const Ring& ring, const ex& e, const View& v) {
  auto js = ring.joints_in(e);
  return std::find(js.begin(), js.end(), v.x) != js.end() ||
         std::find(js.begin(), js.end(), v.y) != js.end();
}

using Kind = JointValue::Kind;

// Whether the view's fixed value of a joint is one of `kinds` (any turn of a revolute joint).
bool holds_at(const Ring& ring, const View& v, int joint, const std::vector<Kind>& kinds) {
  const bool rev = ring.joints()[joint].type == JointType::Revolute;
  for (Kind k : kinds) {
    const double d = v.q[joint] - joint_value_of(k);
    if (std::fabs(rev ? std::remainder(d, 2 * M_PI) : d) < 1e-12) return true;
  }
  return false;
}

// The polynomial of the ring that vanishes exactly at the joint's values `kinds` (as the
// factors of a minor have them: sin q for {0, pi}, 1 - cos q for 0, q for zero extension).
ex value_factor(const Ring& ring, int joint, const std::vector<Kind>& kinds) {
  const JointVariable& j = ring.joints()[joint];
  auto has = [&](Kind k) { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); };
  if (has(Kind::ZeroExtension)) return j.q;
  if (has(Kind::Zero) && has(Kind::Pi)) return j.s;
  if (has(Kind::HalfPi) && has(Kind::MinusHalfPi)) return j.c;
  switch (kinds.front()) {
    case Kind::Zero:
      return 1 - j.c;
    case Kind::Pi:
      return 1 + j.c;
    case Kind::HalfPi:
      return 1 - j.s;
    default:
      return 1 + j.s;
  }
}

Curve whole_view(int rank) {  // the rank is below r on the whole view
  Curve c;
  c.cls = "rank";
  c.formula = "every " + std::to_string(rank) + " x " + std::to_string(rank) + " minor";
  c.statement = "the rank of J is below " + std::to_string(rank) + " at these fixed joint values";
  c.rank_drop = true;
  c.everywhere = true;
  return c;
}

}  // namespace

std::vector<Curve> factor_curves(Analysis& a, ViewEvaluator& ev) {
  std::vector<Curve> out;
  const Ring& ring = *a.ring;
  for (const auto& cond : a.conditions) {
    if (cond.cls == SingularClass::Constant || cond.cls == SingularClass::Parameter) continue;
    Curve c;
    c.cls = to_string(cond.cls);
    c.formula = print_polynomial(ring, cond.display, Notation::Text);
    c.statement = solution_statement(ring, cond.solution).text;
    c.joints = ring.joints_in(cond.factor.expr);
    trace(a, ev, cond.factor.expr, cond.solution, c);
    // A factor that does not involve the plotted joints is drawn only where it vanishes on the
    // whole view; otherwise it is not singular anywhere in this picture.
    if (!c.everywhere && !involves_view(ring, cond.factor.expr, ev.view())) continue;
    if (c.everywhere || !c.lines.empty()) out.push_back(std::move(c));
  }
  return out;
}

std::vector<Curve> rank_drop_curves(Analysis& a, ViewEvaluator& ev, int rank) {
  if (!a.rank_drop || rank <= 0) return {};
  Ring& ring = *a.ring;
  const View& v = ev.view();
  auto in_view = [&](int j) { return j == v.x || j == v.y; };
  // The factors whose zero sets in this view are rank drops, each once: the common factors of
  // the r x r minors (every minor, so the rank, drops where one vanishes), and for each
  // conjunction of joint values the search found whose fixed joints hold theirs here, the factor
  // of the one plotted joint left (both plotted joints: isolated points, not marked).
  std::vector<RingFactor> factors;
  auto add = [&](const ex& f) {
    if (std::none_of(factors.begin(), factors.end(), [&](auto& g) { return g.expr.is_equal(f); }))
      factors.push_back({f, 1});
  };
  for (const auto& sc : a.rank_drop->common_factors) {
    if (ev.compile(sc.factor.expr).numerically_zero()) return {whole_view(rank)};
    if (involves_view(ring, sc.factor.expr, v)) add(sc.factor.expr);
  }
  for (const auto& d : a.rank_drop->drops) {
    std::vector<size_t> free;
    bool holds = !d.values.empty();
    for (size_t i = 0; i < d.values.size(); ++i) {
      if (in_view(d.values[i].joint))
        free.push_back(i);
      else
        holds &= holds_at(ring, v, d.values[i].joint, d.value_sets[i]);
    }
    if (!holds || free.size() > 1) continue;
    if (free.empty()) return {whole_view(rank)};
    add(value_factor(ring, d.values[free[0]].joint, d.value_sets[free[0]]));
  }
  // In the canonical order of factors, as a factorization lists them.
  sort_factors(ring, factors);
  std::vector<Curve> out;
  uint64_t seed = 101;
  for (const auto& f : factors) {
    const SingularCondition cond = describe_factor(ring, f, a.roles, seed++);
    Curve c;
    c.cls = to_string(cond.cls);
    c.formula = print_polynomial(ring, cond.display, Notation::Text);
    c.statement = solution_statement(ring, cond.solution).text;
    c.rank_drop = true;
    c.joints = ring.joints_in(f.expr);
    trace(a, ev, f.expr, cond.solution, c);
    if (!c.lines.empty()) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace kinegen::plot
