#include "codegen/functions/inverse_free.hpp"

#include <stdexcept>

#include "ik/free_joint.hpp"

namespace kinegen::emitters {

namespace {

// The six other joints' names, in order: the solver numbers them 1-6.
std::string sub_joint_names(const IkMethod& m) {
  std::string s;
  const auto& joints = m.sub->model.joints;
  for (size_t j = 0; j < joints.size(); ++j) s += (j ? ", " : "") + joints[j].name;
  return s;
}

// The solver's rule at the singular poses, in the arm's joint names.
std::string singular_rule(const IkMethod& m) {
  const auto& joints = m.sub->model.joints;
  const std::string common =
      "; where a point to be turned lies on the axis turning it (a shoulder singularity, the "
      "elbow stretched out) that joint is 0";
  if (m.family == IkMethod::Family::SphericalWrist && !m.reversed && !m.prismatic_position &&
      !m.prismatic_third)
    return "where the axes of joints " + joints[3].name + " and " + joints[5].name +
           " line up (the wrist singularity) joint " + joints[3].name + " is 0 and joint " +
           joints[5].name + " takes the whole turn" + common;
  return "the rules of the six-joint solver for this family (joints numbered 1-6 along the six)" +
         common;
}

}  // namespace

std::string free_joint_inverse(const Analysis& a, const IkMethod& m, const api::Function& f,
                               const std::string& fk_trig, const std::string& geometry,
                               const std::string& solve) {
  const std::string name = a.model.joints[m.free_joint].name;
  std::string s;
  s += "// The joints inverse() takes as given, 0-based (joint " + name + ").\n";
  s += "inline constexpr int ik_free_joints[] = {" + std::to_string(m.free_joint) + "};\n\n";
  s += "// Every joint solution q of forward(q, p) = T with joint " + name + " at free[0], " +
       (m.family == IkMethod::Family::General6R ? "by elimination" : "in closed form") + ".\n";
  s += comment_lines("Free joint " + name + ": " + m.free_choice + ". The other six (" +
                     sub_joint_names(m) + ", numbered 1-6 in what follows): " + m.method + ".");
  s += comment_lines(
      "T: a pose in forward()'s layout (16 values, column-major). free: the values of the "
      "ik_free_joints, in that order. q: room for max_ik_solutions * dof values; solution i is "
      "written at q + i * dof, the free joint's value as given, every other angle in [-pi, pi]. "
      "Returns the number of solutions: 0 where T is out of reach with the free joint there "
      "(never NaN). Each solution is checked against forward() and returned once. Singular poses "
      "with a continuum of solutions give representatives: " +
      singular_rule(m) +
      ". kinegen::runtime::sweep_free_joint (kinegen/runtime/ik_free_joint.hpp) collects the "
      "solutions over a grid of free values, nearest to a seed first. Scalar S only (double, "
      "float).");
  // The solver works on the six-joint arm: the wrapper hands it the arm's functions with the free
  // joint inserted, under the names the solver's call uses.
  const std::string from = "auto fk_trig = ";
  std::string trig = fk_trig;
  const size_t at = trig.find(from);
  if (at == std::string::npos) throw std::logic_error("free_joint_inverse: no fk_trig lambda");
  trig.replace(at, from.size(), "auto fk_trig_full = ");
  std::string call = solve;
  const size_t q = call.rfind(", q)");
  if (q == std::string::npos) throw std::logic_error("free_joint_inverse: no q in the call");
  call.replace(q, 4, ", q6)");
  s += "template <class S>\n" + std::string(f.signature) + " {\n";
  s += trig;
  // The free angle's cosine and sine once, for the geometry that is written in them.
  if (geometry.find("kg_fc") != std::string::npos || geometry.find("kg_fs") != std::string::npos)
    s += "  const double kg_fc = std::cos(static_cast<double>(free[0]));\n"
         "  const double kg_fs = std::sin(static_cast<double>(free[0]));\n"
         "  (void)kg_fc;\n  (void)kg_fs;\n";
  s += geometry;
  s += "  auto fk_full = [&p](const S* x, S* F) { forward(x, p, F); };\n"
       "  auto jac_full = [&p](const S* x, S* J) { jacobian(x, p, J); };\n"
       "  auto solve = [&](auto fk, auto jac, auto fk_trig, S* q6) {\n"
       "    return kinegen::runtime::" +
       call +
       ";\n"
       "  };\n"
       "  return kinegen::runtime::inverse_free_joint<dof, max_ik_solutions>(\n"
       "      ik_free_joints, free, fk_full, jac_full, fk_trig_full, solve, q);\n"
       "}\n\n";
  return s;
}

}  // namespace kinegen::emitters
