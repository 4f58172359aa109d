#include "analysis/singular_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "symbolic/angle_sums.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/numeric_eval.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

std::string joint_list(const Ring& ring, const std::vector<int>& js) {
  std::string s;
  for (int j : js) s += (s.empty() ? "" : ", ") + ring.joints()[j].name;
  return s;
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
  out.joints = ring.joints_in(f);
  const auto& js = out.joints;
  if (f.is_zero()) {
    out.kind = SolutionSet::Kind::Always;
    out.form = SolutionSet::Form::Identity;
    return out;
  }
  if (ring.is_number(f)) {  // nonzero: the normal form is an exact zero test
    out.kind = SolutionSet::Kind::Never;
    out.form = SolutionSet::Form::Nonzero;
    return out;
  }
  if (js.empty()) {
    out.kind = SolutionSet::Kind::Never;
    out.form = SolutionSet::Form::Parameters;
    out.expr = f;
    return out;
  }
  if (js.size() == 1) {
    const int j = js[0];
    const JointVariable& v = ring.joints()[j];
    out.joint = j;
    if (v.type == JointType::Prismatic) {
      ex e = expand(f);
      if (e.degree(v.q) == 1) {
        ex A = e.coeff(v.q, 1), E = e.coeff(v.q, 0);
        out.kind = SolutionSet::Kind::JointValues;
        out.form = SolutionSet::Form::Prismatic;
        out.expr = -E / A;
        out.values = {at_defaults(ring, out.expr)};
        return out;
      }
    } else {
      ex A, B, E;
      if (linear_in_joint(ring, f, v, A, B, E)) {
        out.form = SolutionSet::Form::Trig;
        out.trig = solve_trig_equation(A, B, E);
        const TrigRoots r =
            out.trig.at(at_defaults(ring, A), at_defaults(ring, B), at_defaults(ring, E));
        out.values = r.q;
        // No real value at the default parameters: the closed form is still stated.
        out.kind = r.all
                       ? SolutionSet::Kind::Always
                       : (r.q.empty() ? SolutionSet::Kind::Never : SolutionSet::Kind::JointValues);
        return out;
      }
    }
  }
  out.kind = SolutionSet::Kind::Implicit;
  out.form = SolutionSet::Form::Implicit;
  out.expr = f;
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
  // Compiled once: the search evaluates f thousands of times (Ring::evaluate compiles each time).
  const NumericEvaluator evaluator(ring);
  const NumericEvaluator::Compiled compiled = evaluator.compile(f);
  auto search = [&](bool within_limits) -> std::vector<double> {
    for (int attempt = 0; attempt < 40; ++attempt) {
      auto q = random_q(within_limits);
      const int j = js[attempt % js.size()];
      const bool rev = ring.joints()[j].type == JointType::Revolute;
      double lo = rev ? -M_PI : -2.0, hi = rev ? M_PI : 2.0;
      if (within_limits && has_limits(box, j)) lo = box[j]->first, hi = box[j]->second;
      auto g = [&](double x) {
        q[j] = x;
        return NumericEvaluator::eval(compiled, evaluator.slots(q));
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

std::string to_string(SingularClass c) {
  switch (c) {
    case SingularClass::Constant:
      return "constant";
    case SingularClass::Parameter:
      return "parameter";
    case SingularClass::Wrist:
      return "wrist";
    case SingularClass::Elbow:
      return "elbow";
    case SingularClass::Shoulder:
      return "shoulder";
    case SingularClass::Other:
      return "other";
    case SingularClass::IdenticallySingular:
      return "identically_singular";
  }
  return "";
}

JointBox joint_box(const ArmModel& spec) {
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
  // Not a structured binding: clang 14 (the sanitizer build) cannot capture one in a lambda.
  const double lo = box[joint]->first, hi = box[joint]->second;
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
  if (js.empty()) return {SingularClass::Parameter, "depends only on link parameters"};
  if (!roles.wrist.empty() && std::all_of(js.begin(), js.end(), in_wrist))
    return {SingularClass::Wrist, "depends only on wrist joints " + joint_list(ring, roles.wrist)};
  if (std::find(js.begin(), js.end(), 0) != js.end())
    return {SingularClass::Other, "involves the first joint"};
  if (n >= 6 && std::find(js.begin(), js.end(), 1) != js.end())
    return {SingularClass::Shoulder, "involves the second joint (" + joint_list(ring, js) +
                                         "): where the wrist meets the first axis"};
  if (std::any_of(js.begin(), js.end(), in_wrist))
    return {SingularClass::Other, "mixes arm and wrist joints " + joint_list(ring, js)};
  return {SingularClass::Elbow,
          "depends only on arm joints " + joint_list(ring, js) + " after the first"};
}

SingularCondition describe_factor(Ring& ring, const RingFactor& f, const JointRoles& roles,
                                  uint64_t seed, const JointBox& box) {
  SingularCondition c;
  c.factor = f;
  c.display = rewrite_angle_sums(ring, f.expr);
  if (f.expr.is_zero()) {
    c.cls = SingularClass::IdenticallySingular;
    c.class_rule = "the determinant vanishes at every configuration";
  } else if (ring.is_number(f.expr)) {
    c.cls = SingularClass::Constant;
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
