#include "report/solution_text.hpp"

#include <cmath>
#include <cstdio>

#include "symbolic/canonical.hpp"

namespace kinegen {

namespace {

Statement poly_statement(const Ring& ring, const ex& e) {
  return {print_polynomial(ring, e, Notation::Text), print_polynomial(ring, e, Notation::Plain),
          print_polynomial(ring, e, Notation::Latex)};
}

std::string fmt_angle(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g rad (%.4g deg)", x, x * 180 / M_PI);
  return buf;
}

std::string joint_list(const Ring& ring, const std::vector<int>& js) {
  std::string s;
  for (int j : js) s += (s.empty() ? "" : ", ") + ring.joints()[j].name;
  return s;
}

Statement trig_statement(const Ring& ring, const SolutionSet& s) {
  const JointVariable& v = ring.joints()[s.joint];
  const std::string& q = v.name;
  const std::string ql = ring.names(ex(v.c)).latex;
  const std::string qtex = ql.size() > 2 && ql[0] == 'c' ? "q" + ql.substr(1) : q;
  const TrigSolution& t = s.trig;
  using F = TrigSolution::Form;
  switch (t.form) {
    case F::All:
      return {"always (identically zero)", "always", "\\text{always}"};
    case F::None:
      return {"never", "never", "\\text{never}"};
    case F::PiValues:
      if (t.pi_multiples.front().is_zero())
        return {q + " in {0, pi}", q + " in {0, pi}", qtex + " \\in \\{0, \\pi\\}"};
      return {q + " = +-pi/2", q + " = +-pi/2", qtex + " = \\pm \\pi/2"};
    case F::ModPi: {
      const Statement ma = poly_statement(ring, -t.A), b = poly_statement(ring, t.B);
      return {
          q + " = atan2(" + ma.text + ", " + b.text + ") mod pi  [" + fmt_angle(s.values[0]) + "]",
          q + " = atan2(" + ma.plain + ", " + b.plain + ") mod pi",
          qtex + " = \\operatorname{atan2}(" + ma.latex + ", " + b.latex + ") \\bmod \\pi"};
    }
    case F::PlusMinus:
      break;
  }
  const Statement a = poly_statement(ring, t.A), b = poly_statement(ring, t.B),
                  me = poly_statement(ring, -t.E);
  const std::string text = q + " = atan2(" + b.text + ", " + a.text + ") +- acos((" + me.text +
                           ")/sqrt((" + a.text + ")^2 + (" + b.text + ")^2))";
  const std::string plain = q + " = atan2(" + b.plain + ", " + a.plain + ") +- acos((" + me.plain +
                            ")/sqrt((" + a.plain + ")^2 + (" + b.plain + ")^2))";
  const std::string latex = qtex + " = \\operatorname{atan2}(" + b.latex + ", " + a.latex +
                            ") \\pm \\arccos\\frac{" + me.latex + "}{\\sqrt{(" + a.latex +
                            ")^2 + (" + b.latex + ")^2}}";
  if (s.kind == SolutionSet::Kind::Never)
    return {text + " (no real solution at the default parameters)", plain, latex};
  return {text, plain, latex};
}

}  // namespace

Statement solution_statement(const Ring& ring, const SolutionSet& s, const std::string& name) {
  using F = SolutionSet::Form;
  switch (s.form) {
    case F::Identity:
      return {"always (identically zero)", "always", "\\text{always}"};
    case F::Nonzero:
      return {"never", "never", "\\text{never}"};
    case F::Parameters: {
      const Statement p = poly_statement(ring, s.expr);
      return {"never, unless " + (name.empty() ? p.text : name) + " = 0",
              "never, unless " + p.plain + " = 0", "\\text{never, unless } " + p.latex + " = 0"};
    }
    case F::Prismatic: {
      const std::string& q = ring.joints()[s.joint].name;
      const std::string qtex = ring.names(ex(ring.joints()[s.joint].q)).latex;
      if (s.expr.is_zero()) return {q + " = 0 (zero extension)", q + " = 0", qtex + " = 0"};
      const std::string v = to_string(s.expr);
      return {q + " = " + v, q + " = " + v, qtex + " = " + v};
    }
    case F::Trig:
      return trig_statement(ring, s);
    case F::Implicit:
      break;
  }
  const Statement p = poly_statement(ring, s.expr);
  return {"implicit surface in " + joint_list(ring, s.joints) + ": " +
              (name.empty() ? p.text : name) + " = 0",
          p.plain + " = 0", p.latex + " = 0"};
}

std::vector<Statement> drop_conditions(const Ring& ring, const RankDrop& d) {
  if (d.solution) return {solution_statement(ring, *d.solution)};
  return d.conditions;
}

}  // namespace kinegen
