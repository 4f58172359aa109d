#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "codegen/code_builder.hpp"
#include "codegen/functions/functions.hpp"
#include "codegen/functions/general_6r_equations.hpp"
#include "codegen/functions/inverse_free.hpp"
#include "codegen/lowering.hpp"
#include "codegen/render_function.hpp"
#include "ik/free_joint.hpp"
#include "ik/ik_method.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen::emitters {

using GiNaC::ex;

namespace {

// A polynomial in parameters and constant angles (no joint symbol: the geometry is at q = 0) as
// folded double code.
class ParamLowering {
 public:
  // The free joint's value (a seven-joint arm's inverse() takes it), where the six-joint model
  // has the parameter kFreeJointParameter.
  static constexpr const char* kFreeValue = "static_cast<double>(free[0])";
  static constexpr const char* kFreeCos = "kg_fc";  // its cosine and sine: free_joint_inverse()
  static constexpr const char* kFreeSin = "kg_fs";

  ParamLowering(const Ring& ring, CodeBuilder& b) : ring_(ring), b_(b) {}

  CodeValue value(const ex& e) {
    CodeValue sum = CodeBuilder::num(0);
    for (const auto& t : canonical_terms(ring_, e)) {
      CodeValue term = CodeBuilder::num(t.coeff.to_double());
      for (const auto& [s, k] : t.symbols)
        for (int i = 0; i < k; ++i) term = b_.mul(term, symbol_value(s));
      sum = b_.add(sum, term);
    }
    return sum;
  }

  std::string text(const ex& e) { return CodeBuilder::expression(value(e)); }

  // A parameter angle's cosine and sine, named once for everything lowered (a call to std::cos
  // the compiler may not merge otherwise): the lines to put before the builder's temporaries.
  const std::string& trig_constants() const { return trig_lines_; }

 private:
  CodeValue symbol_value(const ex& s) {
    for (const auto& [sym, val] : ring_.parameters())
      if (sym == s)
        return CodeBuilder::sym(
            sym.get_name() == kFreeJointParameter ? kFreeValue : "p." + sym.get_name(), true);
    for (const auto& a : ring_.algebraic_constants())
      if (a.sym == s) return CodeBuilder::num(std::sqrt(static_cast<double>(a.square)));
    for (const auto& t : ring_.trig_pairs()) {
      if (t.joint >= 0 || !t.sum_of.empty()) continue;
      const bool c = t.c == s;
      if (!c && t.s != s) continue;
      if (!t.param.empty()) {
        if (t.param == kFreeJointParameter)
          return CodeBuilder::sym(std::string(c ? kFreeCos : kFreeSin), true);
        const std::string name = std::string(c ? "kg_cos_" : "kg_sin_") + t.param;
        if (trig_named_.insert(name).second)
          trig_lines_ += "  [[maybe_unused]] const double " + name + " = " +
                         (c ? "std::cos" : "std::sin") + "(p." + t.param + ");\n";
        return CodeBuilder::sym(name, true);
      }
      return CodeBuilder::num(c ? std::cos(t.value) : std::sin(t.value));
    }
    throw std::logic_error("emit_inverse: a joint symbol in the zero-configuration geometry");
  }

  const Ring& ring_;
  CodeBuilder& b_;
  std::set<std::string> trig_named_;
  std::string trig_lines_;
};

}  // namespace

std::string comment_lines(const std::string& text) {
  std::string out, line;
  size_t i = 0;
  while (i < text.size()) {
    size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    if (!line.empty() && line.size() + 1 + word.size() > 97) {
      out += "// " + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    i = j + 1;
  }
  if (!line.empty()) out += "// " + line + "\n";
  return out;
}

namespace {

// forward()'s body as a lambda that takes the joints' cosines and sines (qc, qs) instead of
// computing them from the joint values x: the solver has them for every candidate it checks, so the
// check costs forward()'s products without its sin and cos. x still gives prismatic lengths.
std::string forward_from_trig(const Analysis& a) {
  CodeBuilder fb;
  Lowering low(*a.ring, fb);
  const auto P = poses(fb, low, a.chain);
  const std::string fn = render_function(a, "F", fb, pose_outputs(fb, P.back(), "F", 0));
  std::string body = fn.substr(fn.find("{\n") + 2);
  body = body.substr(0, body.rfind("}"));
  for (int j = 0; j < static_cast<int>(a.chain.joint_op.size()); ++j) {
    const std::string q = "(q[" + std::to_string(j) + "])";
    for (const auto& [f, arr] : {std::pair{"cos", "qc"}, std::pair{"sin", "qs"}}) {
      const std::string from = f + q, to = std::string(arr) + "[" + std::to_string(j) + "]";
      for (size_t at = body.find(from); at != std::string::npos; at = body.find(from, at))
        body.replace(at, from.size(), to);
    }
  }
  // q is inverse()'s output: the lambda's joint values are x.
  for (size_t at = body.find("q["); at != std::string::npos; at = body.find("q[", at + 1))
    if (at == 0 || !(std::isalnum(static_cast<unsigned char>(body[at - 1])) || body[at - 1] == '_'))
      body[at] = 'x';
  std::string out = "  auto fk_trig = [&p](const S* x, const S* qc, const S* qs, S* F) {\n";
  out += "    (void)x;\n    (void)qc;\n    (void)qs;\n";
  size_t start = 0;
  while (start < body.size()) {
    const size_t end = body.find('\n', start);
    const std::string line = body.substr(start, end - start);
    if (line.find("using std::") == std::string::npos) out += "  " + line + "\n";
    start = end == std::string::npos ? body.size() : end + 1;
  }
  return out + "  };\n";
}

}  // namespace

// inverse() where derive_ik() finds a closed form; nothing otherwise, so those headers keep their
// bytes. The solvers are in the runtime (kinegen/runtime/ik_closed_form.hpp, the API table's
// include for this function): the generated header stays free of branches and loops.
std::string inverse(const Analysis& a, const api::Function& f) {
  const IkMethod m = derive_ik(*a.ring, a.chain, a.model);
  if (m.family == IkMethod::Family::None) return "";
  if ((m.free_joint >= 0) != (f.when == api::When::FreeJointIk)) return "";
  CodeBuilder b;
  ParamLowering low(m.sub ? *m.sub->ring : *a.ring, b);
  auto vec3 = [&](const std::array<ex, 3>& v) {
    // One statement per component: the operands of + are unsequenced, and text() writes
    // temporaries as it goes, so GCC and clang would number them differently.
    const std::string x = low.text(v[0]);
    const std::string y = low.text(v[1]);
    const std::string z = low.text(v[2]);
    return "{" + x + ", " + y + ", " + z + "}";
  };
  const int dof = static_cast<int>(m.geometry.axis.size());
  const std::string n = std::to_string(dof);
  std::string h = "  const double h[" + n + "][3] = {", o = "  const double o[" + n + "][3] = {";
  for (int j = 0; j < dof; ++j) {
    h += (j ? ", " : "") + vec3(m.geometry.axis[j]);
    o += (j ? ", " : "") + vec3(m.geometry.point[j]);
  }
  h += "};\n";
  o += "};\n";
  std::string M = "  const double M[16] = {";
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      M += std::string(c || r ? ", " : "") +
           (r == 3 ? (c == 3 ? "1.0" : "0.0")
                   : low.text(c < 3 ? m.geometry.home.R[r][c] : m.geometry.home.p[r]));
  M += "};\n";
  // The general 6R solver's equations, lowered after h, o and M: their links' values join the
  // same temporaries.
  EmittedEquations equations;
  if (m.family == IkMethod::Family::General6R)
    equations = general_6r_equations(m.sub ? *m.sub->ring : *a.ring, m.geometry,
                                     [&](const ex& e) { return low.value(e); });
  M += equations.lambdas;
  std::string temps = low.trig_constants();
  for (const auto& l : b.lines()) temps += "  " + l + "\n";

  const std::string solve =
      m.controlled_axis >= 0
          ? "inverse_five_rows(h, o, M, T, fk, jac, fk_trig, " + std::to_string(m.virtual_joint) +
                ", " + std::to_string(m.controlled_axis) + ", " + std::to_string(m.position_rank) +
                ", " + (m.first_row_zero ? "true" : "false") + ", max_ik_solutions, q)"
      : m.family == IkMethod::Family::General6R
          ? "inverse_general_6r(h, o, M, T, fk, jac, fk_trig, " + equations.call +
                ", max_ik_solutions, q)"
      : m.virtual_joint
          ? "inverse_five(h, o, M, T, fk, jac, fk_trig, " + std::to_string(m.virtual_joint) + ", " +
                std::to_string(m.position_rank) + ", " + (m.first_row_zero ? "true" : "false") +
                ", max_ik_solutions, q)"
      : m.prismatic_position
          ? "inverse_spherical_wrist_prismatic_position(h, o, M, T, fk, jac, fk_trig, " +
                std::to_string(m.prismatic_position) + ", max_ik_solutions, q)"
      : m.prismatic_third ? std::string(
                                "inverse_spherical_wrist_prismatic(h, o, M, T, fk, jac, fk_trig, "
                                "max_ik_solutions, q)")
      : m.family == IkMethod::Family::SphericalWrist
          ? std::string(m.reversed ? "inverse_spherical_wrist_at_start"
                                   : "inverse_spherical_wrist") +
                "(h, o, M, T, fk, jac, fk_trig, " + std::to_string(m.position_rank) + ", " +
                (m.first_row_zero ? "true" : "false") + ", max_ik_solutions, q)"
      : m.family == IkMethod::Family::Planar
          ? "inverse_planar(h, o, M, T, fk_trig, dof, " + std::to_string(m.prismatic_joint) + ", " +
                std::to_string(m.angle_column) + ", max_ik_solutions, q)"
          : std::string(
                m.parallel_first == 0
                    ? (m.reversed ? "inverse_parallel_axes_4_6" : "inverse_parallel_axes_1_3")
                    : (m.reversed ? "inverse_parallel_axes_3_5" : "inverse_parallel_axes")) +
                "(h, o, M, T, fk, jac, fk_trig, max_ik_solutions, q)";
  std::string s;
  s += "\n// An upper bound of the number of solutions inverse() returns.\n";
  s += "inline constexpr int max_ik_solutions = " + std::to_string(m.max_solutions) + ";\n\n";
  if (m.free_joint >= 0)
    return s + free_joint_inverse(a, m, f, forward_from_trig(a), temps + h + o + M, solve);
  if (m.family == IkMethod::Family::Planar) {
    const int k = m.plane_axis, i = (k + 1) % 3, j = (k + 2) % 3, c = m.angle_column;
    const std::string axis(1, static_cast<char>('x' + k));
    auto entry = [](int e) { return "T[" + std::to_string(e) + "]"; };
    std::string pos = entry(12 + std::min(i, j)) + ", " + entry(12 + std::max(i, j));
    if (m.prismatic_joint >= 0) pos = entry(12) + ", " + entry(13) + ", " + entry(14);
    s += "// Every joint solution q of forward(q, p) = T on the task rows, in closed form.\n" +
         comment_lines("Method: " + m.method + ".") +
         comment_lines(
             (m.prismatic_inclined ? "The revolute joints turn about " + axis +
                                         ", the prismatic joint slides at an angle to it"
                                   : "The arm moves in planes normal to " + axis) +
             ": inverse() reads the position " + pos + " and the angle about " + axis +
             " of the tool's column " + std::to_string(c) + " (" + entry(4 * c + std::min(i, j)) +
             ", " + entry(4 * c + std::max(i, j)) +
             "); the other entries of T are fixed by the arm and not read. q: room for "
             "max_ik_solutions * dof values; solution i is written at q + i * dof, each angle in "
             "[-pi, pi]. Returns the number of solutions: 0 where T is out of reach (never NaN). "
             "Each solution is checked against forward() on the entries read and returned once "
             "(with the elbow stretched out the two branches give one solution). Where the "
             "point the first two joints must reach lies on the first axis, the first joint is "
             "0. Scalar S only (double, float).");
    s += "template <class S>\n" + std::string(f.signature) + " {\n";
    s += forward_from_trig(a) + temps + h + o + M;
    s += "  return kinegen::runtime::" + solve + ";\n}\n\n";
    return s;
  }
  // The function that hands the solver the arm's forward() and jacobian() for its polish step.
  auto polished_body = [&] {
    std::string b = "template <class S>\n" + std::string(f.signature) + " {\n";
    b += forward_from_trig(a) + temps + h + o + M;
    return b +
           "  auto fk = [&p](const S* x, S* F) { forward(x, p, F); };\n"
           "  auto jac = [&p](const S* x, S* J) { jacobian(x, p, J); };\n"
           "  return kinegen::runtime::" +
           solve + ";\n}\n\n";
  };
  if (m.controlled_axis >= 0) {
    const int k = m.controlled_axis;
    const std::string axis(1, static_cast<char>('x' + k)), K = std::to_string(k);
    s += "// Every joint solution q of forward(q, p) = T on the task rows, in closed form.\n" +
         comment_lines("Method: " + m.method + ".") +
         comment_lines(
             "The arm has five joints and does not control the turn about the base " + axis +
             " axis (the task row w" + axis +
             " is left out): inverse() reads the position T[12], "
             "T[13], T[14] and the base " +
             axis + " axis seen from the tool, the row T[" + K + "], T[" + std::to_string(4 + k) +
             "], T[" + std::to_string(8 + k) +
             "] of the rotation; the other entries of T are not read, so any turn of T about "
             "the base " +
             axis +
             " axis through its position gives the same solutions. q: room "
             "for max_ik_solutions * dof values; solution i is written at q + i * dof, each "
             "angle in [-pi, pi]. Returns the number of solutions: 0 where those entries are out "
             "of reach (never NaN). Each solution is checked against forward() on the entries "
             "read and returned once. Singular poses with a continuum of solutions give "
             "representatives: " +
             (m.virtual_joint == 1
                  ? "where axis 5 or axis 4 lies along the base " + axis +
                        " axis through the tool point (it then turns the tool about that line) "
                        "that joint is 0"
                  : std::string("where axis 5 lies along the base ") + axis +
                        " axis (the entries read then do not fix joint 5) joint 5 is 0") +
             "; where a point to be turned lies on the axis turning it (a shoulder singularity) "
             "that joint is 0. Scalar S only (double, float).");
    return s + polished_body();
  }
  if (m.virtual_joint) {
    s += "// Every joint solution q of forward(q, p) = T, in closed form.\n" +
         comment_lines("Method: " + m.method + ".") +
         comment_lines(
             "The arm has five joints: it reaches a five-dimensional set of poses, and inverse() "
             "solves forward(q) = T on the whole pose (all 12 entries), so T must be such a pose "
             "(as forward() gives it, to round-off); any other T gives 0 solutions. q: room for "
             "max_ik_solutions * dof values; solution i is written at q + i * dof, each angle in "
             "[-pi, pi]. Returns the number of solutions (never NaN); each is checked against "
             "forward() and returned once. Where a point to be turned lies on the axis turning "
             "it (a shoulder singularity) that joint is 0. Scalar S only (double, float).");
    return s + polished_body();
  }
  if (m.family == IkMethod::Family::General6R) {
    s += "// Every real joint solution q of forward(q, p) = T (at most 16), by elimination.\n" +
         comment_lines("Method: " + m.method + ".") +
         comment_lines(
             "T: a pose in forward()'s layout (16 values, column-major). q: room for "
             "max_ik_solutions * dof values; solution i is written at q + i * dof, each angle in "
             "[-pi, pi]. Returns the number of solutions: 0 where T is out of reach (never NaN). "
             "Each solution is checked against forward() and returned once. Near a singular "
             "pose (two roots merging) a solution may be missed rather than returned wrong. "
             "Solved in double (kinegen/runtime/ik_general_6r.hpp, Eigen); Scalar S: double, "
             "float.");
    return s + polished_body();
  }
  // The rule at the wrist singularity, as the solvers apply it (sp1's rule 0 on the joint they
  // solve last of the two aligned ones; the other takes the whole turn).
  const bool wrist = m.family == IkMethod::Family::SphericalWrist;
  const std::string aligned =
      wrist
          ? (m.reversed ? "where the axes of joints 1 and 3 line up (the wrist singularity) joint "
                          "3 is 0 and joint 1 takes the whole turn"
                        : "where the axes of joints 4 and 6 line up (the wrist singularity) joint "
                          "4 is 0 and joint 6 takes the whole turn")
      : m.parallel_first == 0
          ? (m.reversed ? "where the axis of joint 1 lines up with the parallel axes 4-6 (the "
                          "wrist singularity: four parallel axes) joint 1 puts the links between "
                          "axes 6, 5 and 4 at a right angle, or as near to one as it reaches; "
                          "where the axis of joint 2 lines up with them joint 2 follows the same "
                          "rule"
                        : "where the axis of joint 6 lines up with the parallel axes 1-3 (the "
                          "wrist singularity: four parallel axes) joint 6 puts the links between "
                          "axes 1, 2 and 3 at a right angle, or as near to one as it reaches; "
                          "where the axis of joint 5 lines up with them joint 5 follows the same "
                          "rule")
          : (m.reversed ? "where the axis of joint 1 lines up with the parallel axes 3-5 (the "
                          "wrist singularity) joint 1 is 0 and joint 3 takes the whole turn"
                        : "where the axis of joint 6 lines up with the parallel axes 2-4 (the "
                          "wrist singularity) joint 6 is 0 and joint 4 takes the whole turn");
  s +=
      "// Every joint solution q of forward(q, p) = T, in closed form.\n" +
      comment_lines("Method: " + m.method + ".") +
      "// T: a pose in forward()'s layout (16 values, column-major). q: room for max_ik_solutions\n"
      "// * dof values; solution i is written at q + i * dof, each angle in [-pi, pi]. Returns "
      "the\n"
      "// number of solutions: 0 where T is out of reach (never NaN). Each solution is checked\n"
      "// against forward() and returned once (two branches that meet give one "
      "solution).\n" +
      comment_lines(
          "Singular poses with a continuum of solutions give representatives: " + aligned +
          "; where a point to be turned lies on the axis turning it (a shoulder singularity) "
          "that joint is 0. Scalar S only (double, float).");
  return s + polished_body();
}

}  // namespace kinegen::emitters
