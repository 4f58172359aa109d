#include "symbolic/ring.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "symbolic/numeric_eval.hpp"

namespace kinegen {

using namespace GiNaC;

Ring::Ring(const ArmModel& spec) {
  int rank = 0;
  for (const auto& p : spec.parameters) {
    symbol s(p.name);
    params_.emplace_back(s, p.value);
    param_by_name_.emplace(p.name, s);
    std::string latex = p.name;
    // a2 -> a_{2}: the usual way link lengths are typeset
    size_t k = latex.find_first_of("0123456789");
    if (k != std::string::npos && k > 0) latex = latex.substr(0, k) + "_{" + latex.substr(k) + "}";
    name_symbol(s, {p.name, p.name, latex, rank++});
  }
  const bool default_names = [&] {
    for (int i = 0; i < spec.dof(); ++i)
      if (spec.joints[i].name != "q" + std::to_string(i + 1)) return false;
    return true;
  }();
  for (int i = 0; i < spec.dof(); ++i) {
    const auto& js = spec.joints[i];
    JointVariable v{js.type,
                    js.name,
                    symbol("c" + std::to_string(i + 1)),
                    symbol("s" + std::to_string(i + 1)),
                    symbol(js.name),
                    symbol(js.name + "d")};
    name_symbol(v.qd,
                {js.name + "'", js.name + "d",
                 "\\dot{" + (default_names ? "q}_{" + std::to_string(i + 1) + "}" : js.name + "}"),
                 5000 + i});
    const std::string idx = default_names ? std::to_string(i + 1) : js.name;
    const std::string tidx = default_names ? idx : "(" + idx + ")";
    if (js.type == JointType::Revolute) {
      name_symbol(v.c,
                  {"c" + tidx, "cos(" + js.name + ")", "c_{" + idx + "}", 1000 + 100 * i, true});
      name_symbol(
          v.s, {"s" + tidx, "sin(" + js.name + ")", "s_{" + idx + "}", 1000 + 100 * i + 1, true});
      trig_.push_back({v.c, v.s, i, {}, 0, "", false});
    } else {
      std::string latex = default_names ? "q_{" + idx + "}" : js.name;
      name_symbol(v.q, {js.name, js.name, latex, 1000 + 100 * i + 2, true});
    }
    joints_.push_back(v);
  }
  group_radian_angles(spec);
}

const symbol& Ring::parameter(const std::string& name) const {
  auto it = param_by_name_.find(name);
  if (it == param_by_name_.end()) throw std::logic_error("unknown parameter " + name);
  return it->second;
}

ex Ring::length(const LengthValue& v) const {
  if (v.param.empty()) return v.number;
  return v.sign * parameter(v.param);
}

namespace {

// The largest multiple of a group's base angle kept in one group: cos(k u) is a polynomial of
// degree k in (cos u, sin u), so larger k would swell every expression.
constexpr int kMaxRadianMultiple = 12;

numeric rational_gcd(const numeric& a, const numeric& b) {
  const numeric l = lcm(a.denom(), b.denom());
  return gcd(a * l, b * l) / l;
}

std::string pi_multiple_text(const numeric& k, bool latex) {
  const numeric p = k.numer(), q = k.denom();
  const std::string head = p == 1 ? "" : p == -1 ? "-" : to_string(ex(p)) + (latex ? "" : "*");
  const std::string tail = q == 1 ? "" : "/" + to_string(ex(q));
  return "(" + head + (latex ? "\\pi" : "pi") + tail + ")";
}

}  // namespace

void Ring::group_radian_angles(const ArmModel& model) {
  std::vector<numeric> values;
  for (const ChainOp& op : model.ops)
    if (op.is_rotation() && op.angle.kind == AngleValue::Kind::Radians &&
        !op.angle.number.is_zero())
      values.push_back(abs(op.angle.number));
  std::sort(values.begin(), values.end(), [](auto& x, auto& y) { return x < y; });
  values.erase(std::unique(values.begin(), values.end(), [](auto& x, auto& y) { return x == y; }),
               values.end());
  // Greedy: an angle joins the first group in which it and every member stay small multiples of
  // the common base. Groups apart have ratios p/q with p or q above kMaxRadianMultiple.
  for (const auto& v : values) {
    bool joined = false;
    for (auto& g : radian_groups_) {
      const numeric u = rational_gcd(g.base, v);
      bool small = v / u <= kMaxRadianMultiple;
      for (const auto& m : g.members) small = small && m / u <= kMaxRadianMultiple;
      if (!small) continue;
      g.base = u;
      g.members.push_back(v);
      joined = true;
      break;
    }
    if (!joined) radian_groups_.push_back({v, {v}, -1});
  }
}

const symbol& Ring::algebraic(int square) {
  for (const auto& a : algebraic_)
    if (a.square == square) return a.sym;
  const std::string n = std::to_string(square);
  symbol s("sqrt" + n);
  // Ranked before every parameter: they read as coefficients (sqrt(2)*a2*c3).
  name_symbol(s, {"sqrt(" + n + ")", "sqrt(" + n + ")", "\\sqrt{" + n + "}", -100 + square});
  algebraic_.push_back({s, square});
  return algebraic_.back().sym;
}

bool Ring::is_number(const ex& e) const {
  if (is_a<numeric>(e)) return true;
  if (is_a<symbol>(e)) return is_algebraic_constant(e);
  for (size_t i = 0; i < e.nops(); ++i)
    if (!is_number(e.op(i))) return false;
  return true;
}

bool Ring::is_algebraic_constant(const ex& sym) const {
  for (const auto& a : algebraic_)
    if (sym.is_equal(a.sym)) return true;
  return false;
}

// cos and sin of m * 15 degrees, exactly.
std::pair<ex, ex> Ring::multiple_of_15deg(int m) {
  m = ((m % 24) + 24) % 24;
  const int quadrant = m / 6, j = m % 6;
  auto first_quadrant_cos = [&](int k) -> ex {  // cos(k * 15deg), k = 0..6
    switch (k) {
      case 0:
        return 1;
      case 1:
        return (algebraic(2) * algebraic(3) + algebraic(2)) / 4;
      case 2:
        return algebraic(3) / 2;
      case 3:
        return algebraic(2) / 2;
      case 4:
        return numeric(1, 2);
      case 5:
        return (algebraic(2) * algebraic(3) - algebraic(2)) / 4;
      default:
        return 0;
    }
  };
  ex c = first_quadrant_cos(j), s = first_quadrant_cos(6 - j);
  for (int k = 0; k < quadrant; ++k) {  // + 90deg: (c, s) -> (-s, c)
    ex t = c;
    c = -s;
    s = t;
  }
  return {expand(c), expand(s)};
}

int Ring::constant_pair(const std::string& key, const std::string& arg,
                        const std::string& latex_arg, double value, const std::string& param,
                        bool inexact) {
  auto it = constant_angle_by_text_.find(key);
  if (it != constant_angle_by_text_.end()) return it->second;
  const int n = static_cast<int>(constant_angle_by_text_.size());
  symbol c("ca" + std::to_string(n)), s("sa" + std::to_string(n));
  name_symbol(c, {"cos" + arg, "cos" + arg, "\\cos " + latex_arg, 500 + 2 * n});
  name_symbol(s, {"sin" + arg, "sin" + arg, "\\sin " + latex_arg, 500 + 2 * n + 1});
  TrigPair t{c, s, -1, {}, value, param, inexact};
  trig_.push_back(t);
  const int index = static_cast<int>(trig_.size()) - 1;
  constant_angle_by_text_.emplace(key, index);
  return index;
}

std::pair<ex, ex> Ring::cos_sin(const AngleValue& a) {
  if (a.kind == AngleValue::Kind::PiMultiple) {
    const numeric k = a.number;  // in (-1, 1]
    if ((k * 12).is_integer()) return multiple_of_15deg((k * 12).to_int());
    const std::string arg = pi_multiple_text(k, false);
    const int i =
        constant_pair(arg, arg, pi_multiple_text(k, true), k.to_double() * M_PI, "", true);
    return {trig_[i].c, trig_[i].s};
  }
  if (a.kind == AngleValue::Kind::Param) {
    double value = 0;
    for (auto& [s, v] : params_)
      if (s.get_name() == a.param) value = v.to_double();
    const std::string arg = "(" + a.param + ")";
    const int i = constant_pair("param " + a.param, arg, arg, value, a.param, false);
    return {trig_[i].c, a.sign < 0 ? ex(-trig_[i].s) : ex(trig_[i].s)};
  }
  if (a.kind == AngleValue::Kind::Constant) {
    const std::string arg = "(" + a.text + ")";
    const int i = constant_pair("constant " + a.text, arg, arg, a.radians, "", false);
    return {trig_[i].c, a.sign < 0 ? ex(-trig_[i].s) : ex(trig_[i].s)};
  }
  // Radians: k times its group's base angle u, by the angle-addition formulas in (cos u, sin u).
  const numeric r = abs(a.number);
  for (auto& g : radian_groups_) {
    const numeric k = r / g.base;
    if (!k.is_integer() || std::find_if(g.members.begin(), g.members.end(),
                                        [&](auto& m) { return m == r; }) == g.members.end())
      continue;
    if (g.pair < 0) {
      const std::string arg = "(" + to_string(ex(g.base)) + ")";
      g.pair = constant_pair(arg, arg, arg, g.base.to_double(), "", false);
    }
    const ex cu = trig_[g.pair].c, su = trig_[g.pair].s;
    ex c = cu, s = su;
    for (int m = 1; m < k.to_int(); ++m) {
      ex c2 = reduce(c * cu - s * su), s2 = reduce(s * cu + c * su);
      c = c2, s = s2;
    }
    return {c, a.number < 0 ? ex(-s) : s};
  }
  throw std::logic_error("radian angle outside every group: " + a.text);
}

std::string Ring::joint_index_text(const std::vector<int>& js) const {
  bool default_names = true;
  for (int j : js)
    if (joints_[j].name != "q" + std::to_string(j + 1)) default_names = false;
  std::string s;
  for (int j : js)
    s += default_names ? std::to_string(j + 1) : (s.empty() ? "" : ",") + joints_[j].name;
  return s;
}

const TrigPair& Ring::angle_sum_pair(const std::vector<int>& js) {
  auto it = sum_pair_index_.find(js);
  if (it != sum_pair_index_.end()) return trig_[it->second];
  const std::string idx = joint_index_text(js);
  std::string arg;
  for (int j : js) arg += (arg.empty() ? "" : "+") + joints_[j].name;
  symbol c("c" + idx), s("s" + idx);
  // Just after the first joint's own symbols: c2 < s2 < c23 < s23 < c234 < ... < c3
  const int rank = 1000 + 100 * js.front() + 10 + 2 * static_cast<int>(js.size());
  name_symbol(c, {"c" + idx, "cos(" + arg + ")", "c_{" + idx + "}", rank, true});
  name_symbol(s, {"s" + idx, "sin(" + arg + ")", "s_{" + idx + "}", rank + 1, true});
  trig_.push_back({c, s, -1, js, 0, "", false});
  sum_pair_index_[js] = static_cast<int>(trig_.size()) - 1;
  return trig_.back();
}

namespace {

// s^k -> s^(k mod 2) (1 - c^2)^(k div 2) for every pair, and sqrt(n)^k -> n^(k div 2)
// sqrt(n)^(k mod 2), in one term of an expanded sum.
ex reduce_term(const ex& term, const std::map<ex, ex, ex_is_less>& cos_of_sin,
               const std::map<ex, int, ex_is_less>& squares, bool& changed) {
  auto reduce_factor = [&](const ex& f) -> ex {
    if (is_a<power>(f) && is_a<symbol>(f.op(0)) && is_a<numeric>(f.op(1))) {
      if (auto sq = squares.find(f.op(0)); sq != squares.end()) {
        const int k = ex_to<numeric>(f.op(1)).to_int();
        if (k >= 2) {
          changed = true;
          return pow(numeric(sq->second), k / 2) * pow(f.op(0), k % 2);
        }
      }
      auto it = cos_of_sin.find(f.op(0));
      if (it != cos_of_sin.end()) {
        const int k = ex_to<numeric>(f.op(1)).to_int();
        if (k >= 2) {
          changed = true;
          return pow(f.op(0), k % 2) * pow(1 - it->second * it->second, k / 2);
        }
      }
    }
    return f;
  };
  if (is_a<mul>(term)) {
    exvector v;
    v.reserve(term.nops());
    bool any = false;
    for (size_t i = 0; i < term.nops(); ++i) {
      bool c = false;
      ex r = reduce_factor(term.op(i));
      (void)c;
      if (!are_ex_trivially_equal(r, term.op(i))) any = true;
      v.push_back(r);
    }
    return any ? expand(mul(v)) : term;
  }
  ex r = reduce_factor(term);
  return are_ex_trivially_equal(r, term) ? term : expand(r);
}

}  // namespace

ex Ring::reduce_with(const ex& e, const std::vector<TrigPair>& pairs) const {
  std::map<ex, ex, ex_is_less> cos_of_sin;
  for (const auto& p : pairs) cos_of_sin[p.s] = p.c;
  std::map<ex, int, ex_is_less> squares;
  for (const auto& a : algebraic_) squares[a.sym] = a.square;
  ex x = expand(e);
  bool changed = false;
  if (is_a<add>(x)) {
    exvector terms;
    terms.reserve(x.nops());
    for (size_t i = 0; i < x.nops(); ++i)
      terms.push_back(reduce_term(x.op(i), cos_of_sin, squares, changed));
    return changed ? ex(add(terms)) : x;
  }
  return reduce_term(x, cos_of_sin, squares, changed);
}

ex Ring::reduce(const ex& e) const { return reduce_with(e, trig_); }

const SymbolNames& Ring::names(const ex& sym) const {
  auto it = names_.find(sym);
  if (it == names_.end()) throw std::logic_error("symbol without a name: " + to_string(sym));
  return it->second;
}

bool Ring::is_joint_symbol(const ex& sym) const {
  const auto it = names_.find(sym);
  return it != names_.end() && it->second.joint;
}

std::vector<int> Ring::joints_in(const ex& e) const {
  std::set<int> js;
  for (const auto& t : trig_) {
    if (!e.has(t.c) && !e.has(t.s)) continue;
    if (t.joint >= 0) js.insert(t.joint);
    for (int j : t.sum_of) js.insert(j);
  }
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].type == JointType::Prismatic && e.has(joints_[i].q))
      js.insert(static_cast<int>(i));
  return {js.begin(), js.end()};
}

exmap Ring::numeric_point(const std::vector<double>& q) const {
  exmap m;
  for (const auto& a : algebraic_) m[a.sym] = std::sqrt(static_cast<double>(a.square));
  for (const auto& [s, v] : params_) m[s] = v;
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].type == JointType::Prismatic) {
      m[joints_[i].q] = q[i];
    } else {
      m[joints_[i].c] = std::cos(q[i]);
      m[joints_[i].s] = std::sin(q[i]);
    }
  }
  for (const auto& t : trig_) {
    if (t.joint >= 0) continue;
    double a = t.value;
    if (!t.sum_of.empty()) {
      a = 0;
      for (int j : t.sum_of) a += q[j];
    }
    m[t.c] = std::cos(a);
    m[t.s] = std::sin(a);
  }
  return m;
}

double Ring::evaluate(const ex& e, const std::vector<double>& q) const {
  // One evaluation; loops over many configurations compile once through NumericEvaluator.
  const NumericEvaluator evaluator(*this);
  return NumericEvaluator::eval(evaluator.compile(e), evaluator.slots(q));
}

}  // namespace kinegen

namespace kinegen {
std::string to_string(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}
}  // namespace kinegen
