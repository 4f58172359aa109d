#include "api/generated_api.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace kinegen::api {

namespace {

constexpr std::array kFunctions{
    Function{
        "forward", "void forward(const S* q, const Params& p, S* T)",
        "// Tool pose in the world frame: T (16 values, column-major 4x4: rotation in T[0..2],\n"
        "// T[4..6], T[8..10], position in T[12..14], metres) at joint values q (dof values,\n"
        "// radians for revolute joints, metres for prismatic ones).\n",
        When::Always, true, "dof, 16"},
    Function{"frames", "void frames(const S* q, const Params& p, S* T)",
             "// The pose of every link frame i = 1..dof in the world frame: T (16 * dof values, "
             "frame i\n"
             "// at T[16 * (i - 1)], each column-major 4x4 as forward() writes it) at joint "
             "values q.\n",
             When::Always, true, "dof, 16 * dof"},
    Function{"jacobian", "void jacobian(const S* q, const Params& p, S* J)",
             "// Geometric Jacobian at joint values q: J (6 x dof, column-major: column j at J[6 * "
             "j]),\n"
             "// rows vx vy vz wx wy wz, world frame, about the tool point (J * qd is twist()).\n",
             When::Always, true, "dof, 6 * dof"},
    Function{"forward_and_jacobian",
             "void forward_and_jacobian(const S* q, const Params& p, S* T, S* J)",
             "// forward() and jacobian() together, sharing sin/cos and temporaries: cheaper than "
             "both.\n",
             When::Always, true, "dof, 16, 6 * dof"},
    Function{"twist", "void twist(const S* q, const S* qd, const Params& p, S* v)",
             "// Tool twist v (6 values: vx vy vz in m/s, wx wy wz in rad/s; world frame, tool "
             "point) at\n"
             "// joint values q and rates qd (dof values), by propagating angular and linear "
             "velocity\n"
             "// link by link; equals J(q) * qd.\n",
             When::Always, true, "dof, dof, 6"},
    Function{"jacobian_dot", "void jacobian_dot(const S* q, const S* qd, const Params& p, S* Jdot)",
             "// Time derivative of jacobian() at joint values q moving at rates qd (dof values,\n"
             "// rad/s or m/s): Jdot (6 x dof, column-major like J, per second; world frame, tool\n"
             "// point, as J).\n",
             When::Always, true, "dof, dof, 6 * dof"},
    Function{
        "jacobian_dot_qd",
        "void jacobian_dot_qd(const S* q, const S* qd, const Params& p, S* Jdot_qd)",
        "// Jdot * qd (6 values: the tool's acceleration at zero joint accelerations, m/s^2 and\n"
        "// rad/s^2; world frame, tool point), without forming Jdot: the derivative of the\n"
        "// propagated twist.\n",
        When::Always, true, "dof, dof, 6"},
    Function{"jacobian_hessian", "void jacobian_hessian(const S* q, const Params& p, S* dJdq)",
             "// dJ/dq_k for every joint k at joint values q: dJdq (6 x dof x dof; the 6 x dof\n"
             "// column-major matrix dJ/dq_k at dJdq[6 * dof * k]; per radian or metre).\n",
             When::Always, true, "dof, 6 * dof * dof"},
    Function{"singular_factor_name", "inline constexpr const char* singular_factor_name(int i)", "",
             When::SquareTask, false, ""},
    Function{"singular_factor_class", "inline constexpr const char* singular_factor_class(int i)",
             "", When::SquareTask, false, ""},
    Function{"singular_factor_power", "inline constexpr int singular_factor_power(int i)",
             "// The power of each factor in det J: det_jacobian() is a sign (+1 or -1) times the\n"
             "// product of singular_factors()[i] ^ singular_factor_power(i).\n",
             When::SquareTask, false, ""},
    Function{"singular_factors", "void singular_factors(const S* q, const Params& p, S* f)",
             "// Values f (num_singular_factors of them) of the factors of det J at joint values "
             "q,\n"
             "// in the order of singular_factor_name (none where det J vanishes identically).\n",
             When::SquareTask, true, "dof, num_singular_factors"},
    Function{"det_jacobian", "S det_jacobian(const S* q, const Params& p)",
             "// det of the task Jacobian (the rows task_rows of J, in that order) at joint values "
             "q,\n"
             "// evaluated from its factored form.\n",
             When::SquareTask, true, "dof"},
    Function{
        "singular_factor_gradients",
        "void singular_factor_gradients(const S* q, const Params& p, S* grad_f)",
        "// Gradient of each factor of singular_factors() with respect to the joint values q:\n"
        "// grad_f (num_singular_factors x dof; factor i's partial derivatives at grad_f[dof "
        "* i],\n"
        "// per radian or metre), from the exact symbolic derivatives. |f_i| / |grad f_i| "
        "is\n"
        "// the first-order joint-space distance to singularity i.\n",
        When::SquareTask, true, "dof, num_singular_factors * dof"},
    Function{"det_jacobian_gradient",
             "void det_jacobian_gradient(const S* q, const Params& p, S* grad_det)",
             "// Gradient of det_jacobian() with respect to q: grad_det (dof values), by the "
             "product rule\n"
             "// on the factors (right where a factor vanishes).\n",
             When::SquareTask, true, "dof, dof"},
    // The documentation names the arm's method, so the emitter writes it.
    Function{"inverse", "int inverse(const S* T, const Params& p, S* q)", "", When::ClosedFormIk,
             true, "", "<kinegen/runtime/ik_closed_form.hpp>"},
    // Seven joints: inverse() with the free joint's value (IKFast's convention).
    Function{"inverse", "int inverse(const S* T, const S* free, const Params& p, S* q)", "",
             When::FreeJointIk, true, "", "<kinegen/runtime/ik_free_joint.hpp>"},
};

constexpr std::array kOtherNames{
    ReservedName{"dof", "the generated constant with the number of joints"},
    ReservedName{"num_task_rows", "the generated constant with the number of task rows"},
    ReservedName{"task_rows", "the generated array of task rows"},
    ReservedName{"num_singular_factors",
                 "the generated constant with the number of det J's factors"},
    ReservedName{"max_ik_solutions", "the generated bound of inverse()'s solution count"},
    ReservedName{"ik_free_joints", "the generated list of inverse()'s free joints"},
    ReservedName{"Params", "the generated struct of link parameters"},
    ReservedName{"visit_params", "the generated walk over Params"},
    ReservedName{"S", "the scalar type of every generated function"},
    ReservedName{"kg_zero", "a local variable of the generated functions"},
    ReservedName{"kg_free", "the free joint's variable in the inverse kinematics"},
    ReservedName{"Robot", "the runtime adapter in <name>_spec.hpp"},
    ReservedName{"spec", "the namespace of <name>_spec.hpp"},
    ReservedName{"rows", "the DH rows in <name>_spec.hpp"},
    ReservedName{"table", "the DH table in <name>_spec.hpp"},
    ReservedName{"has_limits", "the joint-limit flags in <name>_spec.hpp"},
    ReservedName{"limits", "the joint limits in <name>_spec.hpp"},
    ReservedName{"base", "the base frame in <name>_spec.hpp"},
    ReservedName{"tool", "the tool frame in <name>_spec.hpp"},
    ReservedName{"Convention", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"JointType", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"DhRow", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"DhTable", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"chain", "the chain reference in a URDF arm's <name>_spec.hpp"},
    ReservedName{"steps", "the chain steps in a URDF arm's <name>_spec.hpp"},
    ReservedName{"joint_types", "the joint types in a URDF arm's <name>_spec.hpp"},
    ReservedName{"link_end", "the link frames' step counts in a URDF arm's <name>_spec.hpp"},
    ReservedName{"ChainStepKind", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"ChainStep", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"ChainTable", "a runtime type <name>_spec.hpp uses"},
    ReservedName{"std", "a namespace the headers use"},
    ReservedName{"kinegen", "a namespace the headers use"},
    ReservedName{"robots", "a namespace the headers use"},
    ReservedName{"runtime", "a namespace the headers use"},
};

// Locals and printed symbols named by a prefix and a number (c1, s23, t0, kc0, kr2, ...).
struct NumberedFamily {
  std::string_view prefix;
  std::string_view reason;
};
constexpr std::array kNumbered{
    NumberedFamily{"c", "kinegen names the cosines and sines of joint angles c1, s1, c23, ..."},
    NumberedFamily{"s", "kinegen names the cosines and sines of joint angles c1, s1, c23, ..."},
    NumberedFamily{"t", "kinegen names the temporaries of the generated code t0, t1, ..."},
    NumberedFamily{"kc",
                   "kinegen names the cosines and sines of constant angles kc0, ks0, ca0, "
                   "sa0, ..."},
    NumberedFamily{"ks",
                   "kinegen names the cosines and sines of constant angles kc0, ks0, ca0, "
                   "sa0, ..."},
    NumberedFamily{"ca",
                   "kinegen names the cosines and sines of constant angles kc0, ks0, ca0, "
                   "sa0, ..."},
    NumberedFamily{"sa",
                   "kinegen names the cosines and sines of constant angles kc0, ks0, ca0, "
                   "sa0, ..."},
    NumberedFamily{"kr", "kinegen names the square roots in the generated code kr2, kr3, ..."},
};

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::span<const Function> functions() { return kFunctions; }
std::span<const ReservedName> other_names() { return kOtherNames; }

std::vector<std::string> argument_names(std::string_view signature) {
  std::vector<std::string> names;
  const size_t open = signature.find('('), close = signature.rfind(')');
  if (open == std::string_view::npos || close == std::string_view::npos) return names;
  std::string_view args = signature.substr(open + 1, close - open - 1);
  while (!args.empty()) {
    const size_t comma = args.find(',');
    std::string_view arg = args.substr(0, comma);
    size_t end = arg.size();
    while (end > 0 && !word_char(arg[end - 1])) --end;
    size_t begin = end;
    while (begin > 0 && word_char(arg[begin - 1])) --begin;
    if (begin < end) names.emplace_back(arg.substr(begin, end - begin));
    if (comma == std::string_view::npos) break;
    args.remove_prefix(comma + 1);
  }
  return names;
}

std::string clash_reason(std::string_view id) {
  for (const Function& f : kFunctions) {
    if (f.name == id) return "it is a generated function";
    for (const std::string& a : argument_names(f.signature))
      if (a == id)
        return "it is an argument name of the generated function " + std::string(f.name) + "()";
  }
  for (const ReservedName& n : kOtherNames)
    if (n.name == id) return "it is " + std::string(n.what);
  for (const NumberedFamily& f : kNumbered)
    if (id.size() > f.prefix.size() && id.substr(0, f.prefix.size()) == f.prefix &&
        std::all_of(id.begin() + f.prefix.size(), id.end(),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return std::string(f.reason);
  return "";
}

}  // namespace kinegen::api
