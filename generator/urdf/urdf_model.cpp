#include "urdf/urdf_model.hpp"

#include <cmath>
#include <map>
#include <set>

#include "api/generated_api.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_tree.hpp"
#include "urdf/urdf_values.hpp"

namespace kinegen::urdf {

using GiNaC::ex;
using GiNaC::numeric;
using Kind = ChainOp::Kind;

namespace {

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

bool is_alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

bool prefix_number(const std::string& n, const std::string& p) {
  if (n.size() <= p.size() || n.compare(0, p.size(), p) != 0) return false;
  for (size_t i = p.size(); i < n.size(); ++i)
    if (n[i] < '0' || n[i] > '9') return false;
  return true;
}

// A URDF name as an identifier the generated code and the formulas can use: other characters
// become '_', no leading, doubled or trailing '_', and names kinegen itself generates or reserves
// get a suffix.
std::string identifier(const std::string& name, const std::string& prefix) {
  std::string s;
  for (char c : name) {
    const char d = is_alnum(c) ? c : '_';
    if (d == '_' && (s.empty() || s.back() == '_')) continue;
    s += d;
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) s = prefix + s;
  // The generated API's names come from its table; the formulas' words and C++ keywords here.
  static const std::set<std::string> reserved = {
      "pi",     "deg",  "sin",    "cos",      "tan",    "atan2",    "sqrt",     "exp",  "log",
      "abs",    "inf",  "nan",    "rad",      "int",    "float",    "double",   "auto", "class",
      "struct", "new",  "delete", "return",   "const",  "default",  "template", "this", "and",
      "or",     "not",  "xor",    "bool",     "char",   "long",     "short",    "for",  "while",
      "if",     "else", "do",     "case",     "switch", "break",    "continue", "goto", "static",
      "union",  "enum", "void",   "unsigned", "signed", "register", "volatile"};
  if (prefix_number(s, "q") || !api::clash_reason(s).empty()) return s + "_j";
  if (reserved.count(s) || s.rfind("M_", 0) == 0) return s + "_j";
  return s;
}

std::string robot_identifier(const std::string& name) {
  std::string s;
  for (char c : name) {
    char d = is_alnum(c) ? static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) : '_';
    if (d == '_' && (s.empty() || s.back() == '_')) continue;
    s += d;
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) s = "robot_" + s;
  return s;
}

AngleValue negated(AngleValue a) {
  if (a.kind == AngleValue::Kind::PiMultiple) {
    if (a.number != 1) a.number = -a.number;
  } else if (a.kind == AngleValue::Kind::Constant) {
    a.sign = -a.sign;
  } else {
    a.number = -a.number;
  }
  a.text = "-(" + a.text + ")";
  return a;
}

LengthValue length_of(const numeric& v, SourcePos pos) {
  LengthValue l;
  l.number = v;
  l.pos = pos;
  return l;
}

// What a joint's <origin> means, read and snapped.
struct Origin {
  std::array<LengthValue, 3> xyz;
  std::array<AngleValue, 3> rpy;
};

struct Lowering {
  const UrdfXml& x;
  SnapLog log;
  ArmModel m;

  Origin origin(const UrdfJointXml& j) {
    Origin o;
    const std::string where = "joint '" + j.name + "' <origin>";
    const auto xyz = read_numbers(x.file, j.xyz, where + " xyz", 3, {0, 0, 0});
    const auto rpy = read_numbers(x.file, j.rpy, where + " rpy", 3, {0, 0, 0});
    const auto written = j.rpy.value ? tokens_of(*j.rpy.value) : std::vector<std::string>(3, "0");
    const SourcePos pos{j.rpy.line ? j.rpy.line : j.xyz.line, 0};
    for (int k = 0; k < 3; ++k) {
      o.xyz[k] = length_of(xyz[k], {j.xyz.line, 0});
      o.rpy[k] =
          snapped_angle(rpy[k], written[k], where + " rpy[" + std::to_string(k) + "]", pos, log);
    }
    return o;
  }

  void push(Kind kind, const AngleValue& a) {
    if (!a.is_zero()) m.ops.push_back({kind, a, {}, -1});
  }
  void push(Kind kind, const LengthValue& l) {
    if (!l.is_zero()) m.ops.push_back({kind, {}, l, -1});
  }

  void forward(const Origin& o) {
    push(Kind::Tx, o.xyz[0]);
    push(Kind::Ty, o.xyz[1]);
    push(Kind::Tz, o.xyz[2]);
    push(Kind::Rz, o.rpy[2]);
    push(Kind::Ry, o.rpy[1]);
    push(Kind::Rx, o.rpy[0]);
  }

  // (Trans(p) Rz Ry Rx)^-1 = Rx^-1 Ry^-1 Rz^-1 Trans(-p).
  void inverse(const Origin& o) {
    push(Kind::Rx, negated(o.rpy[0]));
    push(Kind::Ry, negated(o.rpy[1]));
    push(Kind::Rz, negated(o.rpy[2]));
    for (int k = 0; k < 3; ++k) {
      LengthValue l = o.xyz[k];
      l.number = -l.number;
      push(k == 0 ? Kind::Tx : k == 1 ? Kind::Ty : Kind::Tz, l);
    }
  }
};

}  // namespace

bool is_urdf_path(const std::string& path) {
  return ends_with(path, ".urdf") || ends_with(path, ".URDF") || ends_with(path, ".xacro");
}

// The motion of one actuated joint, in urdf_motion.cpp.
void push_motion(const std::string& file, const UrdfJointXml& j, int joint, const numeric& scale,
                 const numeric& offset, SnapLog& log, std::vector<ChainOp>& ops);

ArmModel urdf_arm_model(const std::string& path, const UrdfOptions& opt) {
  return urdf_arm_model_of(read_urdf_xml(path), opt);
}

ArmModel urdf_arm_model_of(const UrdfXml& x, const UrdfOptions& opt) {
  const std::string& path = x.file;
  const UrdfChain ch = extract_chain(x, opt.base, opt.tip);
  Lowering low{x, {}, {}};
  low.log.tolerance = opt.snap;
  ArmModel& m = low.m;
  m.file = path;
  m.source_text = x.text;
  m.name = opt.name.empty() ? robot_identifier(x.name) : opt.name;
  ImportedChain info;
  info.base = ch.base;
  info.tip = ch.tip;
  info.ignored_joints = ch.ignored_joints;
  info.ignored_links = ch.ignored_links;
  info.robot_name_written = x.name;
  info.snap_tolerance = opt.snap;
  std::map<std::string, int> coordinate;  // actuated, not mimic: joint name -> index
  std::set<std::string> used;
  for (int j : ch.down) {
    const auto& jt = x.joints[j];
    if (jt.type == "floating" || jt.type == "planar")
      throw UrdfError(x.file, jt.line,
                      "joint '" + jt.name + "' is " + jt.type +
                          ": a serial arm's chain may hold revolute, continuous, prismatic and "
                          "fixed joints only");
    if (jt.type != "fixed" && jt.type != "revolute" && jt.type != "continuous" &&
        jt.type != "prismatic")
      throw UrdfError(x.file, jt.line,
                      "joint '" + jt.name + "' has type '" + jt.type +
                          "'; URDF joint types are revolute, continuous, prismatic, fixed, "
                          "floating and planar");
    if (jt.type == "fixed" || jt.mimic_joint.value) continue;
    std::string id = identifier(jt.name, "j");
    while (used.count(id)) id += "_2";
    used.insert(id);
    if (id != jt.name) info.names.push_back({jt.name, id});
    coordinate[jt.name] = m.dof();
    ModelJoint mj{jt.type == "prismatic" ? JointType::Prismatic : JointType::Revolute,
                  id,
                  std::nullopt,
                  {jt.line, 0}};
    if (jt.type != "continuous" && jt.lower.value && jt.upper.value) {
      const auto lo =
          read_numbers(x.file, jt.lower, "joint '" + jt.name + "' <limit> lower", 1, {});
      const auto hi =
          read_numbers(x.file, jt.upper, "joint '" + jt.name + "' <limit> upper", 1, {});
      if (lo[0] < hi[0]) mj.limits = std::pair{lo[0].to_double(), hi[0].to_double()};
    }
    m.joints.push_back(mj);
  }
  for (int j : ch.up) {
    low.inverse(low.origin(x.joints[j]));
    info.climbed.push_back(x.joints[j].name);
  }
  for (int j : ch.down) {
    const auto& jt = x.joints[j];
    low.forward(low.origin(jt));
    if (jt.type == "fixed") {
      info.folded_fixed.push_back(jt.name);
      continue;
    }
    int joint = -1;
    numeric scale = 1, offset = 0;
    if (jt.mimic_joint.value) {
      const std::string& master = *jt.mimic_joint.value;
      auto it = coordinate.find(master);
      if (it == coordinate.end()) {
        bool exists = false, mimics = false;
        for (const auto& other : x.joints)
          if (other.name == master) exists = true, mimics = other.mimic_joint.value.has_value();
        throw UrdfError(x.file, jt.mimic_joint.line,
                        "joint '" + jt.name + "' mimics joint '" + master + "', " +
                            (!exists  ? "which does not exist"
                             : mimics ? "which mimics another joint itself"
                                      : "which is not on the chain from '" + ch.base + "' to '" +
                                            ch.tip + "'"));
      }
      joint = it->second;
      if ((m.joints[joint].type == JointType::Prismatic) != (jt.type == "prismatic"))
        throw UrdfError(x.file, jt.mimic_joint.line,
                        "joint '" + jt.name + "' mimics joint '" + master +
                            "' of the other kind (revolute and prismatic)");
      scale = read_numbers(x.file, jt.multiplier, "joint '" + jt.name + "' <mimic> multiplier", 1,
                           {1})[0];
      offset = read_numbers(x.file, jt.offset, "joint '" + jt.name + "' <mimic> offset", 1, {0})[0];
      if (jt.type != "prismatic" && scale != 1 && scale != -1)
        throw UrdfError(x.file, jt.multiplier.line,
                        "joint '" + jt.name + "' mimics '" + master + "' with multiplier " +
                            *jt.multiplier.value +
                            "; kinegen takes revolute mimic joints with multiplier 1 or -1 (the "
                            "cosine of any other multiple is not a polynomial in the master's)");
      info.mimic.push_back(jt.name + " = " + exact_text(scale) + " * " + master + " + " +
                           exact_text(offset));
    } else {
      joint = coordinate[jt.name];
    }
    push_motion(x.file, jt, joint, scale, offset, low.log, m.ops);
    if (!jt.mimic_joint.value) m.link_end.push_back(static_cast<int>(m.ops.size()));
  }
  if (m.joints.empty())
    throw UrdfError(x.file, x.line,
                    "the chain from '" + ch.base + "' to '" + ch.tip +
                        "' has no revolute, continuous or prismatic joint");
  // Frames are the child links of the coordinate joints: a mimic joint after the last one moves
  // the tool only.
  m.task_rows = {0, 1, 2, 3, 4, 5};
  info.snapped = low.log.snapped;
  info.near_misses = low.log.near_misses;
  for (const auto& n : info.near_misses)
    m.warnings.push_back(x.file + ":" + std::to_string(n.pos.line) + ": warning: " + n.element +
                         " = " + n.written + " is " + n.exact + " + " +
                         std::to_string(n.difference) + ", read as written; --snap " +
                         n.snap_option + " would read it as " + n.exact);
  m.imported = std::move(info);
  return m;
}

}  // namespace kinegen::urdf
