#include "spec/dh_front_end.hpp"

#include <algorithm>

#include "spec/names.hpp"
#include "spec/spec_parser.hpp"

namespace kinegen::spec_detail {
namespace {

const char* const kRowList = "vx, vy, vz, wx, wy, wz";

enum class Field { A, Alpha, D, Theta, Limit };

struct JointContext {
  int index = 0;  // 0-based
  JointType type = JointType::Revolute;
  std::string name;
};

// A reference to a joint variable where a constant is expected: say what the field means.
void check_not_variable(const SpecReader& r, const std::string& raw, const std::string& field,
                        Field which, const JointContext& jc) {
  for (const auto& w : words_in(raw)) {
    auto it = r.joint_names.find(w);
    if (it == r.joint_names.end() || r.spec.find_parameter(w)) continue;
    const bool own = it->second == jc.index;
    if (own && which == Field::Theta && jc.type == JointType::Revolute)
      throw ValueError(
          field + " of a revolute joint is the constant offset added to its variable (theta = " +
          w + " + offset); found '" + raw + "', which uses the joint variable " + w +
          ": write only the offset (e.g. 0 or pi/2)");
    if (own && which == Field::D && jc.type == JointType::Prismatic)
      throw ValueError(
          field + " of a prismatic joint is the constant offset added to its variable (d = " + w +
          " + offset); found '" + raw + "', which uses the joint variable " + w +
          ": write only the offset (e.g. 0 or a parameter)");
    if (which == Field::D && jc.type == JointType::Revolute)
      throw ValueError(field + " of a revolute joint is a constant (only theta varies); found '" +
                       raw + "', which uses the joint variable " + w +
                       ": write a number or a parameter, or make the joint 'type: prismatic'");
    if (which == Field::Theta && jc.type == JointType::Prismatic)
      throw ValueError(field + " of a prismatic joint is a constant (only d varies); found '" +
                       raw + "', which uses the joint variable " + w +
                       ": write an angle such as 0 or 90deg, or make the joint 'type: revolute'");
    throw ValueError(field + " must be a constant; found '" + raw +
                     "', which uses the variable of joint " + std::to_string(it->second + 1) +
                     " (" + w + "): DH values cannot depend on joint variables");
  }
}

SpecReader::VariableCheck variable_check(const SpecReader& r, const std::string& field, Field which,
                                         const JointContext& jc) {
  return [&r, field, which, jc](const std::string& raw) {
    check_not_variable(r, raw, field, which, jc);
  };
}

double limit_value(SpecReader& r, const YAML::Node& n, const std::string& field,
                   const JointContext& jc) {
  if (jc.type == JointType::Revolute)
    return radians(r.angle(n, field, variable_check(r, field, Field::Limit, jc), false),
                   r.spec.parameters);
  return metres(r.length(n, field, variable_check(r, field, Field::Limit, jc)), r.spec.parameters);
}

std::optional<std::pair<double, double>> read_limits(SpecReader& r, const YAML::Node& l,
                                                     const std::string& where,
                                                     const JointContext& jc) {
  if (!l) return std::nullopt;
  const std::string unit =
      jc.type == JointType::Revolute ? "angles, e.g. [-170deg, 170deg]" : "metres, e.g. [0, 0.2]";
  if (!l.IsSequence())
    r.fail(l, where + ": 'limits' must be a list of two values [lo, hi] in " + unit + "; found " +
                  kind(l));
  if (l.size() != 2)
    r.fail(l, where + ": 'limits' must be a list of two values [lo, hi] in " + unit + "; found " +
                  std::to_string(l.size()) + " value" + (l.size() == 1 ? "" : "s"));
  const double lo = limit_value(r, l[0], where + ": limits[0]", jc);
  const double hi = limit_value(r, l[1], where + ": limits[1]", jc);
  if (!(lo < hi))
    r.fail(l, where + ": 'limits' must be [lo, hi] with lo < hi; found lo = " +
                  trim(l[0].Scalar()) + ", hi = " + trim(l[1].Scalar()));
  return std::make_pair(lo, hi);
}

JointSpec read_joint(SpecReader& r, const YAML::Node& j, int i,
                     std::map<std::string, int>& seen_names) {
  const std::string where = "joint " + std::to_string(i + 1);
  if (!j.IsMap())
    r.fail(j, where + " must be a mapping {type, a, alpha, d, theta}; found " + kind(j));
  check_keys(r.file, j, {"type", "name", "a", "alpha", "d", "theta", "limits"}, where);
  JointSpec jt;
  jt.pos = pos_of(j);
  if (!j["type"]) r.fail(j, where + ": missing 'type' (revolute or prismatic)");
  const std::string t = trim(r.scalar(j["type"], where + ": 'type'", "revolute or prismatic"));
  if (t == "revolute")
    jt.type = JointType::Revolute;
  else if (t == "prismatic")
    jt.type = JointType::Prismatic;
  else
    r.fail(j["type"], where + ": 'type' must be revolute or prismatic; found '" + t + "'" +
                          did_you_mean(t, {"revolute", "prismatic"}));
  // Copies only: assigning one YAML::Node to another rebinds the node inside the document.
  const YAML::Node name_node =
      j["name"] ? YAML::Node(j["name"]) : YAML::Node(static_cast<const YAML::Node&>(j));
  jt.name = j["name"]
                ? trim(r.scalar(j["name"], where + ": 'name'", "an identifier such as 'shoulder'"))
                : "q" + std::to_string(i + 1);
  if (const std::string bad = name_problem(jt.name, where + ": joint name", i); !bad.empty())
    r.fail(name_node, bad);
  if (auto [it, fresh] = seen_names.emplace(jt.name, i); !fresh)
    r.fail(name_node, where + ": duplicate joint name '" + jt.name + "' (joint " +
                          std::to_string(it->second + 1) + " is also called '" + jt.name + "')");
  if (r.spec.find_parameter(jt.name))
    r.fail(name_node, where + ": joint name '" + jt.name +
                          "' is also a parameter; joint and parameter names must differ");
  const JointContext jc{i, jt.type, jt.name};
  auto field = [&](const char* key) { return where + ": '" + key + "'"; };
  jt.a = r.length(j["a"], field("a"), variable_check(r, field("a"), Field::A, jc));
  jt.d = r.length(j["d"], field("d"), variable_check(r, field("d"), Field::D, jc));
  jt.alpha =
      r.angle(j["alpha"], field("alpha"), variable_check(r, field("alpha"), Field::Alpha, jc));
  jt.theta =
      r.angle(j["theta"], field("theta"), variable_check(r, field("theta"), Field::Theta, jc));
  jt.limits = read_limits(r, j["limits"], where, jc);
  return jt;
}

}  // namespace

void read_parameters(SpecReader& r, const YAML::Node& ps) {
  if (ps.IsNull()) return;  // "parameters:" with nothing under it
  if (!ps.IsMap())
    r.fail(ps, "parameters must be a mapping of names to values (e.g. 'a2: 0.4318'); found " +
                   kind(ps));
  for (const auto& kv : ps) {
    ParameterSpec p;
    p.name = kv.first.Scalar();
    p.pos = pos_of(kv.first);
    if (const std::string bad = name_problem(p.name, "parameter name", -2); !bad.empty())
      r.fail(kv.first, bad);
    const std::string field = "parameter " + p.name;
    const std::string valid = "a number (metres, or radians where it is used as an angle)";
    const std::string s = trim(r.scalar(kv.second, field, valid));
    std::optional<GiNaC::numeric> x;
    try {
      x = checked_number(s, field);
    } catch (const ValueError& e) {
      r.fail(kv.second, e.what());
    }
    if (!x) {
      std::string t = s;
      if (!t.empty() && (t[0] == '-' || t[0] == '+')) t = trim(t.substr(1));
      if (is_identifier(t))
        r.fail(kv.second, field + " must be " + valid + "; found '" + s +
                              "' (a parameter cannot refer to another parameter)");
      if (t.find("deg") != std::string::npos || t.find("pi") != std::string::npos)
        r.fail(kv.second,
               field + " must be " + valid + "; found the angle literal '" + s +
                   "' (parameters are plain numbers: write the angle in the joint itself)");
      r.fail(kv.second, field + " must be " + valid + "; found '" + s + "'");
    }
    p.value = *x;
    r.spec.parameters.push_back(p);
  }
}

void read_joints(SpecReader& r, const YAML::Node& js) {
  if (!js.IsSequence())
    r.fail(js,
           "joints must be a list of DH rows (one '- {type: revolute, a: ..., alpha: ..., d: ..., "
           "theta: ...}' per joint); found " +
               kind(js));
  if (js.size() == 0) r.fail(js, "joints is empty; a robot needs at least one joint");
  if (js.size() > static_cast<std::size_t>(kMaxJoints))
    r.fail(js,
           "at most " + std::to_string(kMaxJoints) +
               " joints are supported (the symbolic "
               "determinant and the generated code grow exponentially with the number of joints; "
               "serial arms have at most 7 or 8); found " +
               std::to_string(js.size()));
  // Every joint's variable name first, so that values referring to them get a clear message.
  int i = 0;
  for (const auto& j : js) {
    std::string name = "q" + std::to_string(i + 1);
    if (j.IsMap() && j["name"] && j["name"].IsScalar()) name = trim(j["name"].Scalar());
    r.joint_names.emplace(name, i);
    ++i;
  }
  std::map<std::string, int> seen_names;
  i = 0;
  for (const auto& j : js) r.spec.joints.push_back(read_joint(r, j, i++, seen_names));
}

void read_task_rows(SpecReader& r, const YAML::Node& tr) {
  const std::string what = "task_rows must be a list of rows drawn from " + std::string(kRowList) +
                           " (e.g. [vx, vy, wz])";
  if (!tr.IsSequence()) r.fail(tr, what + "; found " + kind(tr));
  if (tr.size() == 0)
    r.fail(tr, "task_rows is empty; list the rows to analyse (" + std::string(kRowList) +
                   ") or leave task_rows out for all six");
  if (tr.size() > 6)
    r.fail(tr, "task_rows has " + std::to_string(tr.size()) +
                   " entries; there are only six rows (" + kRowList +
                   "), each listed at most once");
  const std::vector<std::string> valid(std::begin(kTaskRowNames), std::end(kTaskRowNames));
  std::map<int, SourcePos> seen;
  for (const auto& row : tr) {
    const std::string s =
        trim(r.scalar(row, "task_rows", "a row name (" + std::string(kRowList) + ")"));
    auto it = std::find(valid.begin(), valid.end(), s);
    if (it == valid.end())
      r.fail(row, "task_rows: unknown row '" + s + "'" + did_you_mean(s, valid) +
                      "; valid rows: " + kRowList);
    const int idx = static_cast<int>(it - valid.begin());
    if (auto [at, fresh] = seen.emplace(idx, pos_of(row)); !fresh)
      r.fail(row, "task_rows: row '" + s + "' is repeated (first at line " +
                      std::to_string(at->second.line) + ", column " +
                      std::to_string(at->second.column) + "); list each row once");
    r.spec.task_rows.push_back(idx);
  }
}

}  // namespace kinegen::spec_detail
