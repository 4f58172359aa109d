#include "codegen/emit_robot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string_view>

#include "api/generated_api.hpp"
#include "codegen/code_builder.hpp"
#include "codegen/functions/functions.hpp"
#include "version.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string emit_main_header(Analysis& a, const std::string& banner) {
  const std::string& name = a.model.name;
  const int n = a.model.dof();
  std::string h = "namespace kinegen::robots::" + name + " {\n\n";
  h += "inline constexpr int dof = " + std::to_string(n) + ";\n";
  h += "inline constexpr int num_task_rows = " + std::to_string(a.model.task_rows.size()) + ";\n";
  h += "inline constexpr int task_rows[] = {";
  for (size_t i = 0; i < a.model.task_rows.size(); ++i)
    h += (i ? ", " : "") + std::to_string(a.model.task_rows[i]);
  h += "};  // 0..5 = vx vy vz wx wy wz\n\n";
  // A parameter the chain turns by is an angle; every other one is a length.
  std::set<std::string> angle_params;
  for (const ChainOp& op : a.model.ops)
    if (op.is_rotation() && op.angle.kind == AngleValue::Kind::Param)
      angle_params.insert(op.angle.param);
  h += "// Link parameters, defaulting to the spec's values. Set any of them at run time: every\n"
       "// function below reads them from here.\nstruct Params {\n";
  for (const auto& p : a.model.parameters)
    h += "  double " + p.name + " = " + CodeBuilder::literal(p.value.to_double()) + ";  // " +
         (angle_params.count(p.name) ? "rad" : "m") + "\n";
  h += "};\n\n";
  // Parameters by name without a table of member pointers: what calibration code (and the
  // generated-code tests, which set every field) needs to walk Params.
  h += "// Calls f(name, field) for each field of Params, in order: to set or list them by name.\n";
  for (const char* constness : {"", "const "}) {
    h +=
        "template <class F>\nvoid visit_params(" + std::string(constness) + "Params& p, F&& f) {\n";
    if (a.model.parameters.empty()) h += "  (void)p;\n  (void)f;\n";
    for (const auto& p : a.model.parameters)
      h += "  f(" + CodeBuilder::quote(p.name) + ", p." + p.name + ");\n";
    h += "}\n";
  }
  h += "\n";

  h += "// Every function is a template on the scalar type S (double, float, an autodiff or SIMD\n"
       "// type) and takes pointers to the layouts documented above it; the overload after it "
       "takes\n"
       "// std::span of exactly those sizes instead (S is deduced from spans; with std::array\n"
       "// arguments name it: forward<double>(q, p, T)).\n\n";
  std::string includes = "#include <cmath>\n#include <span>\n";
  for (const api::Function& f : api::functions()) {
    if (f.when == api::When::SquareTask && !a.square) continue;
    const std::string text = emitted_function(a, f);  // "" where the arm has no such function
    h += text;
    if (!text.empty() && !f.include.empty())
      includes += "#include " + std::string(f.include) + "\n";
    // The general 6R solver needs Eigen: only the headers that call it include it.
    if (text.find("runtime::inverse_general_6r(") != std::string::npos)
      includes += "#include <kinegen/runtime/ik_general_6r.hpp>\n";
  }
  h += "}  // namespace kinegen::robots::" + name + "\n";
  return banner + "#pragma once\n\n" + includes + "\n" + h;
}

// The struct the runtime's solvers take (KinematicRobot and, with det J's factors,
// HasSingularFactors: runtime/robot.hpp), so that no user writes it by hand.
std::string runtime_adapter(const Analysis& a) {
  const std::string r = "kinegen::robots::" + a.model.name + "::";
  std::string h =
      "// This robot as the runtime's solvers take it (kinegen::runtime::KinematicRobot; see\n"
      "// kinegen/runtime/robot.hpp), at parameters p (the spec's values unless set):\n"
      "//   kinegen::runtime::IkSolver<Robot> solver;  or  IkSolver solver(Robot{calibrated});\n"
      "struct Robot {\n";
  h += "  static constexpr std::string_view name = " + CodeBuilder::quote(a.model.name) + ";\n";
  h += "  static constexpr int dof = " + r + "dof;\n";
  h += "  " + r + "Params p{};\n\n";
  h += "  // Joint types, for the solvers' sampling and angle wrapping (never their kinematics).\n";
  if (a.model.dh)
    h += "  static kinegen::runtime::DhTable table() { return " + r + "spec::table; }\n";
  else
    h += "  static kinegen::runtime::ChainTable chain() { return " + r + "spec::chain; }\n";
  h += "  void forward(const double* q, double* T) const { " + r + "forward(q, p, T); }\n";
  h += "  void jacobian(const double* q, double* J) const { " + r + "jacobian(q, p, J); }\n";
  h += "  void jacobian_hessian(const double* q, double* dJdq) const { " + r +
       "jacobian_hessian(q, p, dJdq); }\n";
  h += "  // (lo, hi) per joint, +-infinity where the spec gives none.\n";
  h += "  static std::vector<std::pair<double, double>> limits() {\n";
  const bool all_limited = std::all_of(a.model.joints.begin(), a.model.joints.end(),
                                       [](const ModelJoint& j) { return j.limits.has_value(); });
  if (!all_limited) h += "    constexpr double inf = std::numeric_limits<double>::infinity();\n";
  h += "    return {";
  for (size_t i = 0; i < a.model.joints.size(); ++i) {
    const auto& l = a.model.joints[i].limits;
    h += (i ? ", " : "") + std::string("{") +
         (l ? CodeBuilder::literal(l->first) + ", " + CodeBuilder::literal(l->second)
            : "-inf, inf") +
         "}";
  }
  h += "};\n  }\n";
  h += "  static std::vector<int> task_rows() { return {";
  for (size_t i = 0; i < a.model.task_rows.size(); ++i)
    h += (i ? ", " : "") + std::to_string(a.model.task_rows[i]);
  h += "}; }\n";
  if (a.square) {
    h += "  static constexpr int num_singular_factors = " + r + "num_singular_factors;\n";
    h += "  void singular_factors(const double* q, double* f) const { " + r +
         "singular_factors(q, p, f); }\n";
    h += "  static std::string_view singular_factor_name(int i) { return " + r +
         "singular_factor_name(i); }\n";
    h += "  void singular_factor_gradients(const double* q, double* grad_f) const { " + r +
         "singular_factor_gradients(q, p, grad_f); }\n";
  }
  return h + "};\n";
}

double angle_value(const ArmModel& m, const AngleValue& v) {
  switch (v.kind) {
    case AngleValue::Kind::Param:
      return v.sign * m.find_parameter(v.param)->value.to_double();
    case AngleValue::Kind::Constant:
      return v.sign * v.radians;
    case AngleValue::Kind::PiMultiple:
      // Rounded once from the exact value (k * M_PI would round twice).
      return ex_to<numeric>(evalf(v.number * Pi)).to_double();
    case AngleValue::Kind::Radians:
      break;
  }
  return v.number.to_double();
}

double length_value(const ArmModel& m, const LengthValue& v) {
  return v.param.empty() ? v.number.to_double()
                         : v.sign * m.find_parameter(v.param)->value.to_double();
}

// An arm without a DH table (URDF) gives the reference its chain of elementary motions instead,
// step for step as the model holds them, each constant the double nearest its exact value.
std::string chain_reference(const Analysis& a) {
  static const char* const kinds[] = {"Rx", "Ry", "Rz", "Tx", "Ty", "Tz"};
  const ArmModel& m = a.model;
  std::string h = "using kinegen::runtime::ChainStepKind;\nusing kinegen::runtime::JointType;\n\n";
  h += "inline constexpr JointType joint_types[] = {";
  for (size_t i = 0; i < m.joints.size(); ++i)
    h += std::string(i ? ", " : "") +
         (m.joints[i].type == JointType::Revolute ? "JointType::Revolute" : "JointType::Prismatic");
  h += "};\n";
  h += "inline constexpr kinegen::runtime::ChainStep steps[] = {\n";
  h += "    // kind, value (rad or m), joint (-1: constant), scale: value + scale * q[joint]\n";
  for (const ChainOp& op : m.ops) {
    const double v = op.is_rotation() ? angle_value(m, op.angle) : length_value(m, op.length);
    h += std::string("    {ChainStepKind::") + kinds[static_cast<int>(op.kind)] + ", " +
         CodeBuilder::literal(v) + ", " + std::to_string(op.joint) + ", " +
         CodeBuilder::literal(op.scale.to_double()) + "},\n";
  }
  h += "};\n";
  h += "inline constexpr int link_end[] = {";
  for (size_t i = 0; i < m.link_end.size(); ++i)
    h += (i ? ", " : "") + std::to_string(m.link_end[i]);
  h += "};  // frame i: the first link_end[i] steps\n";
  h += "inline constexpr kinegen::runtime::ChainTable chain = "
       "kinegen::runtime::make_chain(joint_types, steps, link_end);\n";
  return h;
}

std::string dh_reference(const Analysis& a) {
  auto len = [&](const LengthValue& v) {
    double x = v.param.empty() ? v.number.to_double()
                               : v.sign * a.model.find_parameter(v.param)->value.to_double();
    return CodeBuilder::literal(x);
  };
  auto ang = [&](const AngleValue& v) {
    double x = v.kind == AngleValue::Kind::Param
                   ? v.sign * a.model.find_parameter(v.param)->value.to_double()
                   : v.number.to_double() * (v.kind == AngleValue::Kind::PiMultiple ? M_PI : 1.0);
    return CodeBuilder::literal(x);
  };
  std::string h = "using kinegen::runtime::Convention;\nusing kinegen::runtime::JointType;\n\n";
  const DhOrigin& dh = *a.model.dh;
  h += "inline constexpr kinegen::runtime::DhRow rows[] = {\n";
  h += "    // type, a, alpha, d, theta\n";
  for (const auto& j : dh.rows)
    h += std::string("    {") +
         (j.type == JointType::Revolute ? "JointType::Revolute" : "JointType::Prismatic") + ", " +
         len(j.a) + ", " + ang(j.alpha) + ", " + len(j.d) + ", " + ang(j.theta) + "},\n";
  h += "};\n";
  // base: and tool: as the spec wrote them, for the reference to apply on its own.
  std::string frames;
  for (const auto& [which, f] : {std::pair{"base", &dh.base}, std::pair{"tool", &dh.tool}}) {
    if (!*f) continue;
    h += std::string("inline constexpr double ") + which + "[6] = {";
    for (int k = 0; k < 3; ++k) h += len((*f)->xyz[k]) + ", ";
    for (int k = 0; k < 3; ++k) h += ang((*f)->rpy[k]) + (k < 2 ? ", " : "");
    h += "};  // x y z (m), roll pitch yaw (rad)\n";
  }
  if (dh.base || dh.tool)
    frames =
        std::string(", ") + (dh.base ? "base" : "nullptr") + ", " + (dh.tool ? "tool" : "nullptr");
  h += std::string("inline constexpr kinegen::runtime::DhTable table{") +
       (dh.convention == Convention::Standard ? "Convention::Standard" : "Convention::Modified") +
       ", " + std::to_string(a.model.dof()) + ", rows" + frames + "};\n";
  return h;
}

std::string emit_spec_header(const Analysis& a, const std::string& banner) {
  const std::string& name = a.model.name;
  std::string h = banner;
  h += std::string("#pragma once\n\n#include <kinegen/runtime/") +
       (a.model.dh ? "dh_table.hpp" : "chain_table.hpp") +
       ">\n#include <limits>\n#include "
       "<string_view>\n#include <utility>\n#include <vector>\n\n#include \"" +
       name + ".hpp\"\n\n";
  if (a.model.dh)
    h += "// The numeric DH table at the default parameters, for the runtime's independent "
         "reference.\n";
  else
    h += "// The arm's chain of elementary motions, numerically, for the runtime's independent "
         "reference.\n";
  h += "namespace kinegen::robots::" + name + "::spec {\n\n";
  if (a.model.dh)
    h += dh_reference(a);
  else
    h += chain_reference(a);
  h += "inline constexpr int task_rows[] = {";
  for (size_t i = 0; i < a.model.task_rows.size(); ++i)
    h += (i ? ", " : "") + std::to_string(a.model.task_rows[i]);
  h += "};\n";
  h += "inline constexpr bool has_limits[] = {";
  for (size_t i = 0; i < a.model.joints.size(); ++i)
    h += (i ? ", " : "") + std::string(a.model.joints[i].limits ? "true" : "false");
  h += "};\n";
  h += "inline constexpr double limits[][2] = {";
  for (size_t i = 0; i < a.model.joints.size(); ++i) {
    const auto& l = a.model.joints[i].limits;
    h +=
        (i ? ", " : "") + std::string("{") +
        (l ? CodeBuilder::literal(l->first) + ", " + CodeBuilder::literal(l->second) : "0.0, 0.0") +
        "}";
  }
  h += "};\n\n" + runtime_adapter(a) + "\n}  // namespace kinegen::robots::" + name + "::spec\n";
  return h;
}

}  // namespace

std::map<std::string, std::string> emit_robot_files(Analysis& a) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a(a.model.source_text)));
  const std::string file = std::filesystem::path(a.model.file).filename().string();
  // A URDF file holds many chains: the command names the one generated, and how it was read.
  std::string options;
  if (const auto& c = a.model.imported) {
    options = " --base " + c->base + " --tip " + c->tip + " --name " + a.model.name;
    if (c->snap_tolerance != 1e-9) options += " --snap " + CodeBuilder::literal(c->snap_tolerance);
  }
  const std::string banner = std::string("// generated by kinegen ") + kKinegenVersion + " from " +
                             file + " (fnv1a-64 " + hash +
                             ") -- generated, do not edit.\n"
                             "// Regenerate with: kinegen generate " +
                             file + options + " -o <dir>\n\n";
  std::map<std::string, std::string> files;
  files["kinegen/robots/" + a.model.name + ".hpp"] = emit_main_header(a, banner);
  files["kinegen/robots/" + a.model.name + "_spec.hpp"] = emit_spec_header(a, banner);
  return files;
}

}  // namespace kinegen
