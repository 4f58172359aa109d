#include "spec/spec_parser.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "spec/spec_error.hpp"

namespace kinegen {
namespace {

// Joints beyond this make the determinant's Laplace expansion and the generated code unreasonably
// large; real serial arms have at most 7 or 8.
constexpr int kMaxJoints = 12;

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string did_you_mean(const std::string& found, const std::vector<std::string>& valid) {
  std::string best;
  int best_d = 3;
  for (const auto& v : valid) {
    int d = edit_distance(found, v);
    if (d < best_d) best_d = d, best = v;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool is_identifier(const std::string& s) {
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw SpecError(file_, pos_of(n), msg);
  }

  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field + " must be a single value; found a " + kind(n));
    return n.Scalar();
  }

  static std::string kind(const YAML::Node& n) {
    if (n.IsMap()) return "mapping";
    if (n.IsSequence()) return "list";
    if (n.IsNull()) return "empty value";
    return "value";
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& valid,
                  const std::string& where) const {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::find(valid.begin(), valid.end(), k) == valid.end())
        fail(kv.first, where + ": unknown key '" + k + "'" + did_you_mean(k, valid) +
                           "; valid keys: " + join(valid));
      if (!seen.insert(k).second) fail(kv.first, where + ": duplicate key '" + k + "'");
    }
  }

  LengthValue length(const YAML::Node& n, const std::string& field) {
    LengthValue v;
    if (!n) return v;  // absent: zero
    v.pos = pos_of(n);
    std::string s = trim(scalar(n, field));
    const std::string valid = "a number in metres or a parameter name such as 'a2' or '-a2'";
    if (s.empty()) fail(n, field + " must be " + valid + "; found nothing");
    if (auto x = parse_exact_decimal(s)) {
      v.number = *x;
      return v;
    }
    if (s[0] == '-' || s[0] == '+') {
      v.sign = s[0] == '-' ? -1 : 1;
      s = trim(s.substr(1));
    }
    if (!is_identifier(s)) fail(n, field + " must be " + valid + "; found '" + n.Scalar() + "'");
    use_parameter(n, s, field);
    v.param = s;
    return v;
  }

  AngleValue angle(const YAML::Node& n, const std::string& field) {
    AngleValue v;
    v.text = "0";
    if (!n) return v;  // absent: zero
    v.pos = pos_of(n);
    const std::string raw = trim(scalar(n, field));
    v.text = raw;
    const std::string valid = "an angle (a number in radians, '90deg', 'pi/2', 'pi') or a parameter";
    std::string s = raw;
    int sign = 1;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
      sign = s[0] == '-' ? -1 : 1;
      s = trim(s.substr(1));
    }
    static const std::regex deg_re(R"(([0-9.eE+\-]+)\s*deg)");
    static const std::regex pi_re(R"((?:([0-9]+)\s*\*\s*)?pi(?:\s*/\s*([0-9]+))?)");
    std::smatch m;
    if (std::regex_match(s, m, deg_re)) {
      auto x = parse_exact_decimal(m[1]);
      if (!x) fail(n, field + " must be " + valid + "; found '" + raw + "'");
      v.kind = AngleValue::Kind::PiMultiple;
      v.number = sign * *x / 180;
    } else if (std::regex_match(s, m, pi_re)) {
      GiNaC::numeric k = m[1].matched ? GiNaC::numeric(std::stol(m[1])) : GiNaC::numeric(1);
      if (m[2].matched) {
        long den = std::stol(m[2]);
        if (den == 0) fail(n, field + ": division by zero in '" + raw + "'");
        k = k / den;
      }
      v.kind = AngleValue::Kind::PiMultiple;
      v.number = sign * k;
    } else if (auto x = parse_exact_decimal(s)) {
      v.kind = x->is_zero() ? AngleValue::Kind::PiMultiple : AngleValue::Kind::Radians;
      v.number = sign * *x;
    } else if (is_identifier(s)) {
      if (!spec_.find_parameter(s))
        fail(n, field + " must be " + valid + "; found '" + raw + "' (no parameter of that name is defined)");
      use_parameter(n, s, field);
      v.kind = AngleValue::Kind::Param;
      v.param = s;
      v.sign = sign;
    } else {
      fail(n, field + " must be " + valid + "; found '" + raw + "'");
    }
    if (v.kind == AngleValue::Kind::PiMultiple) {
      // Reduce to (-1, 1] turns of pi so that equal angles compare equal.
      GiNaC::numeric k = v.number;
      while (k > 1) k -= 2;
      while (k <= -1) k += 2;
      v.number = k;
    }
    return v;
  }

  double limit_value(const YAML::Node& n, const std::string& field) {
    AngleValue a = angle(n, field);
    if (a.kind == AngleValue::Kind::Param) return param_double(a.param) * a.sign;
    double x = GiNaC::numeric(a.number).to_double();
    return a.kind == AngleValue::Kind::PiMultiple ? x * M_PI : x;
  }

  double param_double(const std::string& name) const {
    for (const auto& p : spec_.parameters)
      if (p.name == name) return p.value.to_double();
    return 0;
  }

  void use_parameter(const YAML::Node& n, const std::string& name, const std::string& field) {
    if (!spec_.find_parameter(name)) {
      std::vector<std::string> names;
      for (const auto& p : spec_.parameters) names.push_back(p.name);
      fail(n, field + ": parameter '" + name + "' is not defined under 'parameters'" +
                  did_you_mean(name, names) +
                  (names.empty() ? "" : "; defined parameters: " + join(names)));
    }
    used_.insert(name);
  }

  static std::string trim(const std::string& s) {
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }

  RobotSpec parse(const std::string& text) {
    spec_.file = file_;
    spec_.source_text = text;
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw SpecError(file_, {e.mark.line + 1, e.mark.column + 1},
                      "not valid YAML: " + e.msg);
    }
    if (!root || root.IsNull()) throw SpecError(file_, {}, "the file is empty; expected a robot spec");
    if (!root.IsMap()) fail(root, "a robot spec must be a mapping with keys name, joints, ...");
    check_keys(root, {"name", "convention", "parameters", "joints", "task_rows", "description"},
               "robot spec");

    if (!root["name"]) throw SpecError(file_, {1, 1}, "missing 'name' (e.g. name: ur5)");
    spec_.name = scalar(root["name"], "name");
    static const std::regex name_re("[a-z][a-z0-9_]*");
    if (!std::regex_match(spec_.name, name_re))
      fail(root["name"], "name must match [a-z][a-z0-9_]* (it names a C++ namespace and files); found '" +
                             spec_.name + "'");

    if (auto c = root["convention"]) {
      std::string s = scalar(c, "convention");
      if (s == "standard") spec_.convention = Convention::Standard;
      else if (s == "modified") spec_.convention = Convention::Modified;
      else fail(c, "convention must be 'standard' or 'modified'; found '" + s + "'" +
                       did_you_mean(s, {"standard", "modified"}));
    }

    if (auto ps = root["parameters"]) {
      if (!ps.IsMap() && !ps.IsNull()) fail(ps, "parameters must be a mapping name: value");
      check_keys(ps, keys_of(ps), "parameters");
      for (const auto& kv : ps) {
        ParameterSpec p;
        p.name = kv.first.as<std::string>();
        p.pos = pos_of(kv.first);
        if (!is_identifier(p.name))
          fail(kv.first, "parameter name must be an identifier; found '" + p.name + "'");
        if (p.name == "pi" || p.name == "deg")
          fail(kv.first, "parameter name '" + p.name + "' is reserved");
        std::string s = trim(scalar(kv.second, "parameter " + p.name));
        auto x = parse_exact_decimal(s);
        if (!x) fail(kv.second, "parameter " + p.name + " must be a finite number; found '" + s + "'");
        p.value = *x;
        spec_.parameters.push_back(p);
      }
    }

    const YAML::Node js = root["joints"];
    if (!js) throw SpecError(file_, {1, 1}, "missing 'joints' (a list of DH rows, base to tool)");
    if (!js.IsSequence()) fail(js, "joints must be a list of DH rows");
    if (js.size() == 0) fail(js, "joints is empty; a robot needs at least one joint");
    if (js.size() > kMaxJoints)
      fail(js, "at most " + std::to_string(kMaxJoints) + " joints are supported (the symbolic "
               "determinant grows exponentially); found " + std::to_string(js.size()));
    std::set<std::string> joint_names;
    for (size_t i = 0; i < js.size(); ++i) {
      const YAML::Node j = js[i];
      const std::string where = "joint " + std::to_string(i + 1);
      if (!j.IsMap()) fail(j, where + " must be a mapping {type, a, alpha, d, theta}");
      check_keys(j, {"type", "name", "a", "alpha", "d", "theta", "limits"}, where);
      JointSpec jt;
      jt.pos = pos_of(j);
      if (!j["type"]) fail(j, where + ": missing 'type' (revolute or prismatic)");
      std::string t = scalar(j["type"], where + ": 'type'");
      if (t == "revolute") jt.type = JointType::Revolute;
      else if (t == "prismatic") jt.type = JointType::Prismatic;
      else fail(j["type"], where + ": 'type' must be revolute or prismatic; found '" + t + "'" +
                               did_you_mean(t, {"revolute", "prismatic"}));
      jt.name = j["name"] ? scalar(j["name"], where + ": 'name'") : "q" + std::to_string(i + 1);
      if (!is_identifier(jt.name))
        fail(j["name"], where + ": 'name' must be an identifier; found '" + jt.name + "'");
      if (!joint_names.insert(jt.name).second)
        fail(j["name"] ? j["name"] : j, where + ": duplicate joint name '" + jt.name + "'");
      if (spec_.find_parameter(jt.name))
        fail(j["name"] ? j["name"] : j, where + ": joint name '" + jt.name + "' is also a parameter");
      jt.a = length(j["a"], where + ": 'a'");
      jt.d = length(j["d"], where + ": 'd'");
      jt.alpha = angle(j["alpha"], where + ": 'alpha'");
      jt.theta = angle(j["theta"], where + ": 'theta'");
      if (auto l = j["limits"]) {
        if (!l.IsSequence() || l.size() != 2)
          fail(l, where + ": 'limits' must be a list [lo, hi]");
        double lo = limit_value(l[0], where + ": limits[0]");
        double hi = limit_value(l[1], where + ": limits[1]");
        if (!(lo < hi)) fail(l, where + ": 'limits' must have lo < hi");
        jt.limits = std::make_pair(lo, hi);
      }
      spec_.joints.push_back(jt);
    }

    if (auto tr = root["task_rows"]) {
      if (!tr.IsSequence() || tr.size() == 0)
        fail(tr, "task_rows must be a non-empty list drawn from vx, vy, vz, wx, wy, wz");
      std::vector<std::string> valid(std::begin(kTaskRowNames), std::end(kTaskRowNames));
      for (const auto& r : tr) {
        std::string s = scalar(r, "task_rows");
        auto it = std::find(valid.begin(), valid.end(), s);
        if (it == valid.end())
          fail(r, "task_rows: unknown row '" + s + "'" + did_you_mean(s, valid) +
                      "; valid rows: " + join(valid));
        int idx = static_cast<int>(it - valid.begin());
        if (std::find(spec_.task_rows.begin(), spec_.task_rows.end(), idx) != spec_.task_rows.end())
          fail(r, "task_rows: row '" + s + "' is repeated");
        spec_.task_rows.push_back(idx);
      }
    } else {
      spec_.task_rows = {0, 1, 2, 3, 4, 5};
    }
    return spec_;
  }

  static std::vector<std::string> keys_of(const YAML::Node& m) {
    std::vector<std::string> k;
    for (const auto& kv : m) k.push_back(kv.first.as<std::string>());
    return k;
  }

 private:
  std::string file_;
  RobotSpec spec_;
  std::set<std::string> used_;
};

}  // namespace

std::optional<GiNaC::numeric> parse_exact_decimal(const std::string& s) {
  static const std::regex re(R"(([+-]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([+-]?[0-9]+))?)");
  std::smatch m;
  if (!std::regex_match(s, m, re)) return std::nullopt;
  std::string ip = m[2], fp = m[3].matched ? std::string(m[3]) : "";
  if (ip.empty() && fp.empty()) return std::nullopt;
  std::string digits = ip + fp;
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
  if (digits.size() > 30) return std::nullopt;  // more digits than any measured length has
  long exp10 = -static_cast<long>(fp.size());
  if (m[4].matched) {
    long e = std::stol(m[4]);
    if (e > 30 || e < -30) return std::nullopt;
    exp10 += e;
  }
  GiNaC::numeric x = digits.empty() ? GiNaC::numeric(0) : GiNaC::numeric(digits.c_str());
  GiNaC::numeric ten(10);
  x = exp10 >= 0 ? x * ten.power(exp10) : x / ten.power(-exp10);
  return m[1] == "-" ? -x : x;
}

RobotSpec parse_robot_spec_text(const std::string& text, const std::string& file) {
  return Parser(file).parse(text);
}

RobotSpec parse_robot_spec_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(path, {}, "cannot open the file (missing or unreadable)");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SpecError(path, {}, "cannot read the file (is it a directory?)");
  return parse_robot_spec_text(ss.str(), path);
}

}  // namespace kinegen
