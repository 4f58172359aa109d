#include "analysis/singular_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

std::string joint_list(const Ring& ring, const std::vector<int>& js) {
  std::string s;
  for (int j : js) s += (s.empty() ? "" : ", ") + ring.joints()[j].name;
  return s;
}

Statement poly_statement(const Ring& ring, const ex& e) {
  return {print_polynomial(ring, e, Notation::Text), print_polynomial(ring, e, Notation::Plain),
          print_polynomial(ring, e, Notation::Latex)};
}

std::string fmt_angle(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g rad (%.4g deg)", x, x * 180 / M_PI);
  return buf;
}

double wrap(double x) {
  while (x > M_PI) x -= 2 * M_PI;
  while (x <= -M_PI) x += 2 * M_PI;
  return x;
}

// f = A c + B s + E with A, B, E free of joint symbols; false if f is not of that form.
bool linear_in_joint(const Ring& ring, const ex& f, const JointVariable& v, ex& A, ex& B, ex& E) {
  ex e = expand(f);
  if (e.degree(v.c) > 1 || e.degree(v.s) > 1) return false;
  ex cs = e.coeff(v.c, 1).coeff(v.s, 1);
  if (!cs.is_zero()) return false;
  A = e.coeff(v.c, 1).coeff(v.s, 0);
  B = e.coeff(v.s, 1).coeff(v.c, 0);
  E = e.coeff(v.c, 0).coeff(v.s, 0);
  return !ring.has_joint_symbols(A) && !ring.has_joint_symbols(B) && !ring.has_joint_symbols(E);
}

double at_defaults(const Ring& ring, const ex& e) {
  return ring.evaluate(e, std::vector<double>(ring.joints().size(), 0.0));
}

SolutionSet solve(const Ring& ring, const ex& f) {
  SolutionSet out;
  auto js = ring.joints_in(f);
  if (f.is_zero()) {
    out.kind = SolutionSet::Kind::Always;
    out.statement = {"always (identically zero)", "always", "\\text{always}"};
    return out;
  }
  if (ring.is_number(f)) {  // nonzero: the normal form is an exact zero test
    out.kind = SolutionSet::Kind::Never;
    out.statement = {"never", "never", "\\text{never}"};
    return out;
  }
  if (js.empty()) {
    out.kind = SolutionSet::Kind::Never;
    Statement p = poly_statement(ring, f);
    out.statement = {"never, unless " + p.text + " = 0", "never, unless " + p.plain + " = 0",
                     "\\text{never, unless } " + p.latex + " = 0"};
    return out;
  }
  if (js.size() == 1) {
    const int j = js[0];
    const JointVariable& v = ring.joints()[j];
    const std::string& q = v.name;
    const std::string ql = ring.names(v.type == JointType::Revolute ? ex(v.c) : ex(v.q)).latex;
    const std::string qtex = v.type == JointType::Revolute
                                 ? (ql.size() > 2 && ql[0] == 'c' ? "q" + ql.substr(1) : q)
                                 : ql;
    out.joint = j;
    if (v.type == JointType::Prismatic) {
      ex e = expand(f);
      if (e.degree(v.q) == 1) {
        ex A = e.coeff(v.q, 1), E = e.coeff(v.q, 0);
        out.kind = SolutionSet::Kind::JointValues;
        ex sol = -E / A;
        out.values = {at_defaults(ring, sol)};
        Statement s = poly_statement(ring, normal(sol) == 0 ? ex(0) : expand(sol));
        if (E.is_zero()) {
          out.statement = {q + " = 0 (zero extension)", q + " = 0", qtex + " = 0"};
        } else {
          out.statement = {q + " = " + to_string(sol), q + " = " + to_string(sol),
                           qtex + " = " + to_string(sol)};
        }
        return out;
      }
    } else {
      ex A, B, E;
      if (linear_in_joint(ring, f, v, A, B, E)) {
        out.kind = SolutionSet::Kind::JointValues;
        if (A.is_zero() && E.is_zero()) {
          out.values = {0.0, M_PI};
          out.statement = {q + " in {0, pi}", q + " in {0, pi}", qtex + " \\in \\{0, \\pi\\}"};
          return out;
        }
        if (B.is_zero() && E.is_zero()) {
          out.values = {M_PI / 2, -M_PI / 2};
          out.statement = {q + " = +-pi/2", q + " = +-pi/2", qtex + " = \\pm \\pi/2"};
          return out;
        }
        Statement a = poly_statement(ring, A), b = poly_statement(ring, B);
        Statement ma = poly_statement(ring, -A);
        const double av = at_defaults(ring, A), bv = at_defaults(ring, B),
                     evv = at_defaults(ring, E);
        if (E.is_zero()) {
          const double q0 = std::atan2(-av, bv);
          out.values = {wrap(q0), wrap(q0 + M_PI)};
          out.statement = {
              q + " = atan2(" + ma.text + ", " + b.text + ") mod pi  [" + fmt_angle(out.values[0]) +
                  "]",
              q + " = atan2(" + ma.plain + ", " + b.plain + ") mod pi",
              qtex + " = \\operatorname{atan2}(" + ma.latex + ", " + b.latex + ") \\bmod \\pi"};
          return out;
        }
        Statement me = poly_statement(ring, -E);
        const double R = std::hypot(av, bv);
        const std::string t = q + " = atan2(" + b.text + ", " + a.text + ") +- acos((" + me.text +
                              ")/sqrt((" + a.text + ")^2 + (" + b.text + ")^2))";
        const std::string p = q + " = atan2(" + b.plain + ", " + a.plain + ") +- acos((" +
                              me.plain + ")/sqrt((" + a.plain + ")^2 + (" + b.plain + ")^2))";
        const std::string l = qtex + " = \\operatorname{atan2}(" + b.latex + ", " + a.latex +
                              ") \\pm \\arccos\\frac{" + me.latex + "}{\\sqrt{(" + a.latex +
                              ")^2 + (" + b.latex + ")^2}}";
        if (std::fabs(evv) <= R) {
          const double phi = std::atan2(bv, av), w = std::acos(-evv / R);
          out.values = {wrap(phi + w), wrap(phi - w)};
          out.statement = {t, p, l};
        } else {
          out.kind = SolutionSet::Kind::Never;
          out.statement = {t + " (no real solution at the default parameters)", p, l};
        }
        return out;
      }
    }
  }
  out.kind = SolutionSet::Kind::Implicit;
  Statement p = poly_statement(ring, f);
  out.statement = {"implicit surface in " + joint_list(ring, js) + ": " + p.text + " = 0",
                   p.plain + " = 0", p.latex + " = 0"};
  return out;
}

struct Sample {
  std::vector<double> q;
  LimitsCheck limits = LimitsCheck::NotLimited;
};

// A configuration on the zero set: random other joints, then a sign change along one joint. Every
// joint with limits is drawn inside them; the joints of f too unless that finds no point there.
// Without limits the draws are those of the search before limits were known (same output).
Sample sample_on(const Ring& ring, const ex& f, const SolutionSet& sol, uint64_t seed,
                 const JointBox& box) {
  std::mt19937_64 rng(seed);
  auto js = ring.joints_in(f);
  const bool limited = std::any_of(js.begin(), js.end(), [&](int j) { return has_limits(box, j); });
  JointBox others_only = box;  // the limits of the joints f does not involve
  for (int j : js)
    if (has_limits(others_only, j)) others_only[j].reset();
  // within_limits false: the joints of f from the default ranges (only the others in the box).
  auto random_q = [&](bool within_limits) {
    return random_configuration(ring, rng, within_limits ? box : others_only);
  };
  if (sol.kind == SolutionSet::Kind::JointValues && !sol.values.empty()) {
    auto q = random_q(true);
    if (!limited) {
      q[sol.joint] = sol.values[0];
      return {q, LimitsCheck::NotLimited};
    }
    for (double v : sol.values)
      if (auto w = value_within_limits(box, ring.joints()[sol.joint].type, sol.joint, v)) {
        q[sol.joint] = *w;
        return {q, LimitsCheck::Inside};
      }
    q[sol.joint] = sol.values[0];
    return {q, LimitsCheck::Outside};
  }
  if (sol.kind != SolutionSet::Kind::Implicit) return {};
  auto search = [&](bool within_limits) -> std::vector<double> {
    for (int attempt = 0; attempt < 40; ++attempt) {
      auto q = random_q(within_limits);
      const int j = js[attempt % js.size()];
      const bool rev = ring.joints()[j].type == JointType::Revolute;
      double lo = rev ? -M_PI : -2.0, hi = rev ? M_PI : 2.0;
      if (within_limits && has_limits(box, j)) lo = box[j]->first, hi = box[j]->second;
      auto g = [&](double x) {
        q[j] = x;
        return ring.evaluate(f, q);
      };
      const int N = 90;
      double x0 = lo, g0 = g(lo);
      for (int k = 1; k <= N; ++k) {
        double x1 = lo + (hi - lo) * k / N, g1 = g(x1);
        if ((g0 <= 0) != (g1 <= 0)) {
          double a = x0, b = x1, ga = g0;
          for (int it = 0; it < 80; ++it) {
            double m = 0.5 * (a + b), gm = g(m);
            if ((ga <= 0) == (gm <= 0))
              a = m, ga = gm;
            else
              b = m;
          }
          q[j] = 0.5 * (a + b);
          return q;
        }
        x0 = x1, g0 = g1;
      }
    }
    return {};
  };
  if (!limited) return {search(true), LimitsCheck::NotLimited};
  if (auto q = search(true); !q.empty()) return {q, LimitsCheck::Inside};
  // A point of the set outside the limits still shows where it lies (rank, plots), unprinted.
  return {search(false), LimitsCheck::NoSampleInside};
}

}  // namespace

JointBox joint_box(const RobotSpec& spec) {
  JointBox box;
  for (const auto& j : spec.joints) box.push_back(j.limits);
  if (std::none_of(box.begin(), box.end(), [](const auto& l) { return l.has_value(); })) return {};
  return box;
}

std::string limits_note(LimitsCheck c) {
  switch (c) {
    case LimitsCheck::Outside:
      return "outside the joint limits";
    case LimitsCheck::NoSampleInside:
      return "no sample found inside the joint limits";
    case LimitsCheck::NotLimited:
    case LimitsCheck::Inside:
      break;
  }
  return "";
}

bool has_limits(const JointBox& box, int joint) {
  return joint >= 0 && joint < static_cast<int>(box.size()) && box[joint].has_value();
}

std::optional<double> value_within_limits(const JointBox& box, JointType type, int joint,
                                          double v) {
  if (!has_limits(box, joint)) return v;
  constexpr double tol = 1e-12;
  const auto [lo, hi] = *box[joint];
  auto inside = [&](double x) { return x >= lo - tol && x <= hi + tol; };
  if (inside(v)) return std::clamp(v, lo, hi);
  if (type == JointType::Prismatic) return std::nullopt;
  // The least turn of v at or above lo, and its neighbours against rounding in the division.
  const double k = std::ceil((lo - v) / (2 * M_PI));
  for (double dk : {0.0, -1.0, 1.0})
    if (const double w = v + 2 * M_PI * (k + dk); inside(w)) return std::clamp(w, lo, hi);
  return std::nullopt;
}

JointRoles joint_roles(const Ring& ring, const std::function<bool(int, int)>& axes_parallel) {
  JointRoles r;
  const int n = static_cast<int>(ring.joints().size());
  if (n < 6) {
    r.no_wrist_reason = "fewer than six joints";
    return r;
  }
  for (int j = n - 3; j < n; ++j)
    if (ring.joints()[j].type != JointType::Revolute) {
      r.no_wrist_reason = "joint " + ring.joints()[j].name + " is prismatic";
      return r;
    }
  for (int i = n - 3; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (axes_parallel(i, j)) {
        r.no_wrist_reason = "the axes of joints " + ring.joints()[i].name + " and " +
                            ring.joints()[j].name + " are parallel";
        return r;
      }
  for (int j = n - 3; j < n; ++j) r.wrist.push_back(j);
  return r;
}

std::string JointRoles::describe(const Ring& ring) const {
  std::string s =
      "wrist = depends only on the last three joints, where they are revolute with no two axes "
      "parallel (" +
      (wrist.empty() ? "none: " + no_wrist_reason : joint_list(ring, wrist)) +
      "); shoulder = involves the second joint but not the first nor only wrist joints "
      "(six or more joints); elbow = only arm joints after the first (fewer than six "
      "joints: any arm joint after the first); parameter = link parameters only (a design "
      "degeneracy); other = everything else";
  return s;
}

JointSetClass classify_joint_set(const Ring& ring, const std::vector<int>& js,
                                 const JointRoles& roles) {
  const int n = static_cast<int>(ring.joints().size());
  auto in_wrist = [&](int j) {
    return std::find(roles.wrist.begin(), roles.wrist.end(), j) != roles.wrist.end();
  };
  if (js.empty()) return {"parameter", "depends only on link parameters"};
  if (!roles.wrist.empty() && std::all_of(js.begin(), js.end(), in_wrist))
    return {"wrist", "depends only on wrist joints " + joint_list(ring, roles.wrist)};
  if (std::find(js.begin(), js.end(), 0) != js.end()) return {"other", "involves the first joint"};
  if (n >= 6 && std::find(js.begin(), js.end(), 1) != js.end())
    return {"shoulder", "involves the second joint (" + joint_list(ring, js) +
                            "): where the wrist meets the first axis"};
  if (std::any_of(js.begin(), js.end(), in_wrist))
    return {"other", "mixes arm and wrist joints " + joint_list(ring, js)};
  return {"elbow", "depends only on arm joints " + joint_list(ring, js) + " after the first"};
}

SingularCondition describe_factor(Ring& ring, const RingFactor& f, const JointRoles& roles,
                                  uint64_t seed, const JointBox& box) {
  SingularCondition c;
  c.factor = f;
  c.display = rewrite_angle_sums(ring, f.expr);
  if (f.expr.is_zero()) {
    c.cls = "identically_singular";
    c.class_rule = "the determinant vanishes at every configuration";
  } else if (ring.is_number(f.expr)) {
    c.cls = "constant";
    c.class_rule = "a number";
  } else {
    const JointSetClass k = classify_joint_set(ring, ring.joints_in(f.expr), roles);
    c.cls = k.cls;
    c.class_rule = k.rule;
  }
  c.solution = solve(ring, c.display);
  Sample s = sample_on(ring, c.display, c.solution, seed, box);
  c.sample = std::move(s.q);
  c.limits = s.limits;
  return c;
}

}  // namespace kinegen
