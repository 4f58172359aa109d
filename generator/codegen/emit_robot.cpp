#include "codegen/emit_robot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string_view>

#include "codegen/code_builder.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/chain_algorithm.hpp"
#include "version.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Turns ring polynomials into folded code, walking terms in canonical order (never GiNaC's
// hash order) so that the same spec always gives the same code.
class Lowering {
 public:
  Lowering(const Ring& ring, CodeBuilder& b) : ring_(ring), b_(b) {
    for (size_t i = 0; i < ring.joints().size(); ++i) {
      const auto& j = ring.joints()[i];
      if (j.type == JointType::Revolute) {
        names_[j.c] = {"c" + std::to_string(i + 1), false};
        names_[j.s] = {"s" + std::to_string(i + 1), false};
      } else {
        names_[j.q] = {"q[" + std::to_string(i) + "]", false};
      }
    }
    for (const auto& [s, v] : ring.parameters()) names_[s] = {"p." + s.get_name(), true};
    for (const auto& a : ring.algebraic_constants())
      names_[a.sym] = {"kr" + std::to_string(a.square), true};
    int k = 0;
    for (const auto& t : ring.trig_pairs()) {
      if (t.joint >= 0 || !t.sum_of.empty()) continue;
      names_[t.c] = {"kc" + std::to_string(k), true};
      names_[t.s] = {"ks" + std::to_string(k), true};
      ++k;
    }
  }

  CodeValue value(const ex& e) {
    CodeValue sum = CodeBuilder::num(0);
    for (const auto& t : canonical_terms(ring_, e)) {
      CodeValue term = CodeBuilder::num(t.coeff.to_double());
      for (const auto& [s, k] : t.symbols) {
        auto it = names_.find(s);
        CodeValue v = CodeBuilder::sym(it->second.first, it->second.second);
        for (int i = 0; i < k; ++i) term = b_.mul(term, v);
      }
      sum = b_.add(sum, term);
    }
    return sum;
  }

 private:
  const Ring& ring_;
  CodeBuilder& b_;
  std::map<ex, std::pair<std::string, bool>, ex_is_less> names_;
};

// Code values as an algebra for the chain algorithm: every product and sum one folded temporary.
struct CodeAlgebra {
  using Value = CodeValue;
  CodeBuilder& b;
  Lowering& low;
  CodeValue zero() const { return CodeBuilder::num(0); }
  CodeValue one() const { return CodeBuilder::num(1); }
  CodeValue add(const CodeValue& x, const CodeValue& y) const { return b.add(x, y); }
  CodeValue sub(const CodeValue& x, const CodeValue& y) const { return b.sub(x, y); }
  CodeValue mul(const CodeValue& x, const CodeValue& y) const { return b.mul(x, y); }
  CodeValue neg(const CodeValue& x) const { return b.neg(x); }
  CodeValue finish(const CodeValue& x) const { return x; }
  CodeValue cos_of(const ElementaryTransform& e) const { return low.value(e.c); }
  CodeValue sin_of(const ElementaryTransform& e) const { return low.value(e.s); }
  CodeValue length_of(const ElementaryTransform& e) const { return low.value(e.length); }
  CodeValue scale_of(const ElementaryTransform& e) const { return low.value(e.scale); }
  CodeValue rate(int joint) const {
    return CodeBuilder::sym("qd[" + std::to_string(joint) + "]", false);
  }
};

using CPose = PoseOf<CodeValue>;

// All poses along the chain: pose m = after m ops.
std::vector<CPose> poses(CodeBuilder& b, Lowering& low, const Chain& ch) {
  CodeAlgebra alg{b, low};
  return chain_poses(alg, ch);
}

// Output statements for a pose as a column-major 4x4 at array[offset..offset+15].
std::vector<std::string> pose_outputs(CodeBuilder& b, const CPose& T, const std::string& array,
                                      int offset) {
  std::vector<std::string> out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const int k = offset + 4 * c + r;
      std::string v =
          r == 3 ? (c == 3 ? "kg_zero + 1.0" : "kg_zero") : b.as_output(c < 3 ? T.R[r][c] : T.p[r]);
      if (r == 3) b.as_output(CodeBuilder::num(0));
      out.push_back(array + "[" + std::to_string(k) + "] = " + v + ";");
    }
  return out;
}

// Output statements for the geometric Jacobian (world frame, tool point), 6 x dof column-major.
std::vector<std::string> jacobian_outputs(CodeBuilder& b, Lowering& low, const Chain& chain,
                                          const std::vector<CPose>& P, const std::string& array) {
  CodeAlgebra alg{b, low};
  const auto cols = jacobian_columns(alg, chain, P, chain.tool_pose());
  std::vector<std::string> out;
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r)
      out.push_back(array + "[" + std::to_string(6 * j + r) + "] = " + b.as_output(cols[j][r]) +
                    ";");
  return out;
}

struct Function {
  std::string signature;
  std::vector<std::string> outputs;  // statements after the temporaries
};

// The identifiers of C++ text: maximal runs of [A-Za-z0-9_] (what regex \bNAME\b delimits). One
// scan per function instead of a std::regex per name, which dominated emission time.
template <class F>
void for_each_word(const std::string& text, F&& f) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t i = 0; i < text.size();) {
    if (!word(text[i])) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && word(text[j])) ++j;
    f(std::string_view(text).substr(i, j - i));
    i = j;
  }
}

std::set<std::string, std::less<>> words_of(const std::string& text) {
  std::set<std::string, std::less<>> w;
  for_each_word(text, [&](std::string_view v) { w.emplace(v); });
  return w;
}

bool is_temp(std::string_view v) {
  return v.size() > 1 && v[0] == 't' && std::all_of(v.begin() + 1, v.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c));
         });
}

std::string render_function(const Analysis& a, const std::string& signature, CodeBuilder& b,
                            const std::vector<std::string>& outputs) {
  // Keep only the temporaries the outputs need (the last link's rotation, say, is not in J).
  std::set<std::string, std::less<>> needed;
  auto mark = [&](const std::string& text) {
    for_each_word(text, [&](std::string_view v) {
      if (is_temp(v)) needed.emplace(v);
    });
  };
  for (auto& l : outputs) mark(l);
  const auto& lines = b.lines();
  std::vector<bool> keep(lines.size(), false);
  for (size_t i = lines.size(); i-- > 0;) {
    const std::string& l = lines[i];
    const size_t eq = l.find(" = ");
    const size_t name_start = l.rfind(' ', eq - 1) + 1;
    if (!needed.count(std::string_view(l).substr(name_start, eq - name_start))) continue;
    keep[i] = true;
    mark(l.substr(eq));
  }
  std::string body;
  for (size_t i = 0; i < lines.size(); ++i)
    if (keep[i]) body += "  " + lines[i] + "\n";
  for (auto& l : outputs) body += "  " + l + "\n";
  std::string head = "  using std::cos;\n  using std::sin;\n";
  const auto used = words_of(body);
  auto uses = [&](const std::string& name) { return used.count(name) > 0; };
  const Ring& ring = *a.ring;
  for (size_t i = 0; i < ring.joints().size(); ++i) {
    if (ring.joints()[i].type != JointType::Revolute) continue;
    const std::string c = "c" + std::to_string(i + 1), s = "s" + std::to_string(i + 1);
    const std::string q = "q[" + std::to_string(i) + "]";
    if (uses(c)) head += "  const S " + c + " = cos(" + q + ");\n";
    if (uses(s)) head += "  const S " + s + " = sin(" + q + ");\n";
  }
  int k = 0;
  for (const auto& t : ring.trig_pairs()) {
    if (t.joint >= 0 || !t.sum_of.empty()) continue;
    const std::string c = "kc" + std::to_string(k), s = "ks" + std::to_string(k);
    // A parameter's angle comes from p, as its lengths do: the caller may set it (issue 19).
    // Params fields are double, so its cos and sin are doubles (the CodeBuilder types every
    // parameter-only value so), computed once here. Other constant angles are fixed numbers.
    const std::string cos_value =
        t.param.empty() ? CodeBuilder::literal(std::cos(t.value)) : "std::cos(p." + t.param + ")";
    const std::string sin_value =
        t.param.empty() ? CodeBuilder::literal(std::sin(t.value)) : "std::sin(p." + t.param + ")";
    if (uses(c)) head += "  const double " + c + " = " + cos_value + ";\n";
    if (uses(s)) head += "  const double " + s + " = " + sin_value + ";\n";
    ++k;
  }
  for (const auto& alg : ring.algebraic_constants()) {
    const std::string r = "kr" + std::to_string(alg.square);
    if (uses(r))
      head += "  const double " + r + " = " +
              CodeBuilder::literal(std::sqrt(static_cast<double>(alg.square))) + ";\n";
  }
  // A zero of type S shaped like q[0] (an Eigen array scalar has a size, so S(0) would not do);
  // + 0.0 because q[0] * 0.0 is -0.0 where q[0] < 0.
  if (b.uses_zero()) head += "  const S kg_zero = q[0] * 0.0 + 0.0;\n";
  const auto used_head = words_of(head);
  auto uses_anywhere = [&](const std::string& name) {
    return used.count(name) || used_head.count(name);
  };
  if (!uses_anywhere("p")) head += "  (void)p;\n";
  if (!uses_anywhere("q")) head += "  (void)q;\n";
  head = "template <class S>\n" + signature + " {\n" + head;
  return head + body + "}\n";
}

std::string emit_main_header(Analysis& a, const std::string& banner) {
  const Ring& ring = *a.ring;
  const std::string& name = a.model.name;
  const int n = a.model.dof();
  std::string h = banner;
  h += "#pragma once\n\n#include <cmath>\n\nnamespace kinegen::robots::" + name + " {\n\n";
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

  {  // forward: T_0^n, column-major
    CodeBuilder b;
    Lowering low(ring, b);
    auto P = poses(b, low, a.chain);
    const std::vector<std::string> out = pose_outputs(b, P.back(), "T", 0);
    h += "// Tool pose in the world frame: T (16 values, column-major 4x4: rotation in T[0..2],\n"
         "// T[4..6], T[8..10], position in T[12..14], metres) at joint values q (dof values,\n"
         "// radians for revolute joints, metres for prismatic ones).\n";
    h += render_function(a, "void forward(const S* q, const Params& p, S* T)", b, out) + "\n";
  }
  {  // frames: every T_0^i
    CodeBuilder b;
    Lowering low(ring, b);
    auto P = poses(b, low, a.chain);
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i)
      for (auto& l : pose_outputs(b, P[a.chain.link_end[i]], "T", 16 * i))
        out.push_back(std::move(l));
    h +=
        "// The pose of every link frame i = 1..dof in the world frame: T (16 * dof values, frame "
        "i\n"
        "// at T[16 * (i - 1)], each column-major 4x4 as forward() writes it) at joint values q.\n";
    h += render_function(a, "void frames(const S* q, const Params& p, S* T)", b, out) + "\n";
  }
  {  // jacobian: base frame, tool origin
    CodeBuilder b;
    Lowering low(ring, b);
    auto P = poses(b, low, a.chain);
    const std::vector<std::string> out = jacobian_outputs(b, low, a.chain, P, "J");
    h += "// Geometric Jacobian at joint values q: J (6 x dof, column-major: column j at J[6 * "
         "j]),\n"
         "// rows vx vy vz wx wy wz, world frame, about the tool point (J * qd is twist()).\n";
    h += render_function(a, "void jacobian(const S* q, const Params& p, S* J)", b, out) + "\n";
  }
  {  // forward and jacobian in one pass: one sin/cos per joint and the chain's temporaries shared
    CodeBuilder b;
    Lowering low(ring, b);
    auto P = poses(b, low, a.chain);
    std::vector<std::string> out = pose_outputs(b, P.back(), "T", 0);
    for (auto& l : jacobian_outputs(b, low, a.chain, P, "J")) out.push_back(std::move(l));
    h += "// forward() and jacobian() together, sharing sin/cos and temporaries: cheaper than "
         "both.\n";
    h += render_function(a, "void forward_and_jacobian(const S* q, const Params& p, S* T, S* J)", b,
                         out) +
         "\n";
  }
  {  // twist by link-by-link velocity propagation (the paper's method), base frame, tool origin
    CodeBuilder b;
    Lowering low(ring, b);
    CodeAlgebra alg{b, low};
    const auto prop = propagate_chain_velocities(alg, a.chain);
    std::vector<std::string> out;
    for (int r = 0; r < 3; ++r) {
      out.push_back("v[" + std::to_string(r) + "] = " + b.as_output(prop.tool_twist[r]) + ";");
      out.push_back("v[" + std::to_string(3 + r) + "] = " + b.as_output(prop.tool_twist[3 + r]) +
                    ";");
    }
    std::sort(out.begin(), out.end());
    h += "// Tool twist v (6 values: vx vy vz in m/s, wx wy wz in rad/s; world frame, tool point) "
         "at\n"
         "// joint values q and rates qd (dof values), by propagating angular and linear velocity\n"
         "// link by link; equals J(q) * qd.\n";
    h += render_function(a, "void twist(const S* q, const S* qd, const Params& p, S* v)", b, out) +
         "\n";
  }
  if (a.square) {
    const auto& fs = a.factorization.factors;
    const int nf = a.identically_singular ? 0 : static_cast<int>(fs.size());
    h += "// The factors of det J in the order `kinegen analyze` prints them.\n";
    h += "inline constexpr int num_singular_factors = " + std::to_string(nf) + ";\n\n";
    // Names and classes of the factors, as `kinegen analyze` prints them (functions: the
    // seed arms have none, and a zero-length array is not C++).
    auto string_switch = [&](const std::string& fn, const std::vector<std::string>& v) {
      std::string f = "inline constexpr const char* " + fn + "(int i) {\n";
      if (v.empty()) return f + "  (void)i;\n  return \"\";\n}\n";
      f += "  constexpr const char* names[] = {";
      for (size_t k = 0; k < v.size(); ++k) f += (k ? ", " : "") + CodeBuilder::quote(v[k]);
      return f + "};\n  return i >= 0 && i < " + std::to_string(v.size()) +
             " ? names[i] : \"\";\n}\n";
    };
    std::vector<std::string> texts, classes;
    if (!a.identically_singular)
      for (const auto& c : a.conditions) {
        texts.push_back(print_polynomial(ring, c.display, Notation::Text));
        classes.push_back(to_string(c.cls));
      }
    h += string_switch("singular_factor_name", texts) +
         string_switch("singular_factor_class", classes) + "\n";

    CodeBuilder b;
    Lowering low(ring, b);
    std::vector<CodeValue> vals;
    if (!a.identically_singular)
      for (const auto& f : fs) vals.push_back(low.value(f.expr));
    std::vector<std::string> out;
    for (int k = 0; k < nf; ++k)
      out.push_back("f[" + std::to_string(k) + "] = " + b.as_output(vals[k]) + ";");
    if (nf == 0) out.push_back("(void)f;");
    std::string fn =
        render_function(a, "void singular_factors(const S* q, const Params& p, S* f)", b, out);
    h += "// Values f (num_singular_factors of them) of the factors of det J at joint values q,\n"
         "// in the order of singular_factor_name (none where det J vanishes identically).\n" +
         fn + "\n";

    CodeBuilder b2;
    Lowering low2(ring, b2);
    CodeValue det = CodeBuilder::num(a.identically_singular ? 0 : a.factorization.sign);
    if (!a.identically_singular)
      for (const auto& f : fs) {
        CodeValue v = low2.value(f.expr);
        for (int k = 0; k < f.power; ++k) det = b2.mul(det, v);
      }
    std::vector<std::string> out2{"return " + b2.as_output(det) + ";"};
    h += "// det of the task Jacobian (the rows task_rows of J, in that order) at joint values q,\n"
         "// evaluated from its factored form.\n";
    h += render_function(a, "S det_jacobian(const S* q, const Params& p)", b2, out2) + "\n";
  }
  h += "}  // namespace kinegen::robots::" + name + "\n";
  return h;
}

std::string emit_spec_header(const Analysis& a, const std::string& banner) {
  const std::string& name = a.model.name;
  std::string h = banner;
  h += "#pragma once\n\n#include <kinegen/runtime/dh_table.hpp>\n\n";
  h += "// The numeric DH table at the default parameters, for the runtime's independent "
       "reference.\n";
  h += "namespace kinegen::robots::" + name + "::spec {\n\n";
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
  h += "using kinegen::runtime::Convention;\nusing kinegen::runtime::JointType;\n\n";
  if (!a.model.dh) throw std::logic_error("emit_spec_header: the arm was not described by DH");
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
  h += "};\n\n}  // namespace kinegen::robots::" + name + "::spec\n";
  return h;
}

}  // namespace

std::map<std::string, std::string> emit_robot_files(Analysis& a) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a(a.model.source_text)));
  const std::string file = std::filesystem::path(a.model.file).filename().string();
  const std::string banner = std::string("// generated by kinegen ") + kKinegenVersion + " from " +
                             file + " (fnv1a-64 " + hash +
                             ") -- generated, do not edit.\n"
                             "// Regenerate with: kinegen generate " +
                             file + " -o <dir>\n\n";
  std::map<std::string, std::string> files;
  files["kinegen/robots/" + a.model.name + ".hpp"] = emit_main_header(a, banner);
  files["kinegen/robots/" + a.model.name + "_spec.hpp"] = emit_spec_header(a, banner);
  return files;
}

}  // namespace kinegen
