#include "plot/curves.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "report/solution_text.hpp"
#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/determinant.hpp"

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

// An exact rational within ~1e-12 of x (continued fractions).
numeric rational_near(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("plot: non-finite joint value");
  const double tol = 1e-12 * std::max(1.0, std::fabs(x));
  long double r = x;
  numeric h0 = 0, h1 = 1, k0 = 1, k1 = 0;
  for (int it = 0; it < 40; ++it) {
    const long double fl = std::floor(r);
    const numeric an(static_cast<long>(fl));
    numeric h2 = an * h1 + h0, k2 = an * k1 + k0;
    h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    if (std::fabs((h1 / k1).to_double() - x) <= tol) break;
    const long double frac = r - fl;
    if (frac < 1e-18L) break;
    r = 1 / frac;
  }
  return h1 / k1;
}

// An exact point on the unit circle near angle t: (0, +-1) for multiples of pi/2, else from a
// rational half-angle tangent.
std::pair<numeric, numeric> exact_cos_sin(double t) {
  const double k = std::round(t / (M_PI / 2));
  if (std::fabs(t - k * M_PI / 2) < 1e-12) {
    const int m = ((static_cast<int>(std::fmod(k, 4.0)) % 4) + 4) % 4;
    static const int c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    return {c[m], s[m]};
  }
  const numeric u = rational_near(std::tan(t / 2));
  return {(1 - u * u) / (1 + u * u), 2 * u / (1 + u * u)};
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

std::vector<Curve> rank_drop_curves(Analysis& a, ViewEvaluator& ev, const ViewJacobian& Jv,
                                    int rank) {
  std::vector<Curve> out;
  Ring& ring = *a.ring;
  const View& v = ev.view();
  // Exact values for everything but the plotted joints.
  exmap m;
  for (const auto& [s, val] : ring.parameters()) m[s] = val;
  for (size_t j = 0; j < ring.joints().size(); ++j) {
    if (static_cast<int>(j) == v.x || static_cast<int>(j) == v.y) continue;
    const auto& jv = ring.joints()[j];
    if (jv.type == JointType::Prismatic) {
      m[jv.q] = rational_near(v.q[j]);
    } else {
      auto [c, s] = exact_cos_sin(v.q[j]);
      m[jv.c] = c;
      m[jv.s] = s;
    }
  }
  for (const auto& t : ring.trig_pairs()) {
    if (t.joint >= 0 || !t.sum_of.empty()) continue;
    auto [c, s] = exact_cos_sin(t.value);
    m[t.c] = c;
    m[t.s] = s;
  }
  const auto& rows = a.model.task_rows;
  const int M = static_cast<int>(rows.size()), N = a.model.dof();
  SymMatrix J(M, std::vector<ex>(N));
  for (int r = 0; r < M; ++r)
    for (int c = 0; c < N; ++c) J[r][c] = ring.reduce(a.jacobian[rows[r]][c].subs(m));
  if (rank <= 0 || rank > std::min(M, N)) return out;

  auto combos = [](int n, int k) {
    std::vector<std::vector<int>> all;
    std::vector<int> idx(k);
    std::iota(idx.begin(), idx.end(), 0);
    while (true) {
      all.push_back(idx);
      int i = k - 1;
      while (i >= 0 && idx[i] == n - k + i) --i;
      if (i < 0) break;
      ++idx[i];
      for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
    }
    return all;
  };
  ex best;
  size_t best_terms = 0;
  bool any = false;
  for (const auto& rs : combos(M, rank))
    for (const auto& cs : combos(N, rank)) {
      SymMatrix sub(rank, std::vector<ex>(rank));
      for (int i = 0; i < rank; ++i)
        for (int k = 0; k < rank; ++k) sub[i][k] = J[rs[i]][cs[k]];
      ex d = determinant(ring, sub);
      if (d.is_zero()) continue;
      const size_t n = term_count(d);
      if (!any || n < best_terms) best = d, best_terms = n, any = true;
    }
  if (!any) {  // every r x r minor vanishes: the rank is below r on the whole view
    Curve c;
    c.cls = "rank";
    c.formula = "every " + std::to_string(rank) + " x " + std::to_string(rank) + " minor";
    c.statement = "the rank of J is below " + std::to_string(rank) + " at these fixed joint values";
    c.rank_drop = true;
    c.everywhere = true;
    out.push_back(c);
    return out;
  }
  const RingFactorization fz = factor_in_ring(ring, best);
  uint64_t seed = 101;
  for (const auto& f : fz.factors) {
    if (is_a<numeric>(f.expr) || !involves_view(ring, f.expr, v)) continue;
    SingularCondition cond = describe_factor(ring, {f.expr, 1}, a.roles, seed++);
    Curve c;
    c.cls = to_string(cond.cls);
    c.formula = print_polynomial(ring, cond.display, Notation::Text);
    c.statement = solution_statement(ring, cond.solution).text;
    c.rank_drop = true;
    c.joints = ring.joints_in(f.expr);
    trace(a, ev, f.expr, cond.solution, c);
    if (c.lines.empty()) continue;
    // Keep the factor only where the rank really drops on it: sigma_r ~ 0 at points along it.
    bool drops = true;
    JMat Jn;
    double s[6];
    for (const auto& line : c.lines) {
      for (size_t k = 0; k < line.size() && drops; k += std::max<size_t>(1, line.size() / 7)) {
        Jv.at(line[k][0], line[k][1], Jn);
        const int n = singular_values(Jn, rank, s);
        if (n < rank || !(s[rank - 1] <= 1e-8 * s[0])) drops = false;
      }
    }
    if (drops) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace kinegen::plot
