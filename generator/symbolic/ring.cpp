#include "symbolic/ring.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "symbolic/numeric_eval.hpp"

namespace kinegen {

using namespace GiNaC;

Ring::Ring(const RobotSpec& spec) {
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
      name_symbol(v.c, {"c" + tidx, "cos(" + js.name + ")", "c_{" + idx + "}", 1000 + 100 * i});
      name_symbol(v.s, {"s" + tidx, "sin(" + js.name + ")", "s_{" + idx + "}", 1000 + 100 * i + 1});
      trig_.push_back({v.c, v.s, i, {}, 0});
    } else {
      std::string latex = default_names ? "q_{" + idx + "}" : js.name;
      name_symbol(v.q, {js.name, js.name, latex, 1000 + 100 * i + 2});
    }
    joints_.push_back(v);
  }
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

std::pair<ex, ex> Ring::cos_sin(const AngleValue& a) {
  if (a.kind == AngleValue::Kind::PiMultiple) {
    const numeric k = a.number;  // in (-1, 1]
    if (k.is_zero()) return {1, 0};
    if (k == 1) return {-1, 0};
    if (k == numeric(1, 2)) return {0, 1};
    if (k == numeric(-1, 2)) return {0, -1};
  }
  // Any other constant angle gets its own (c, s) pair: exact and factorisable, unlike sqrt(3)/2.
  std::string plain =
      a.kind == AngleValue::Kind::Param
          ? (a.sign < 0 ? "-" : "") + a.param
          : (a.kind == AngleValue::Kind::PiMultiple ? "(" + to_string(ex(a.number * Pi)) + ")"
                                                    : "(" + to_string(ex(a.number)) + ")");
  auto it = constant_angle_by_text_.find(plain);
  if (it == constant_angle_by_text_.end()) {
    double value =
        a.kind == AngleValue::Kind::Param
            ? a.sign *
                  [&] {
                    for (auto& [s, v] : params_)
                      if (s.get_name() == a.param) return v.to_double();
                    return 0.0;
                  }()
            : a.number.to_double() * (a.kind == AngleValue::Kind::PiMultiple ? M_PI : 1.0);
    const int n = static_cast<int>(constant_angle_by_text_.size());
    symbol c("ca" + std::to_string(n)), s("sa" + std::to_string(n));
    // Multiples of pi as people (and sympy, reading the JSON) write them: sin(pi/6), cos(-2*pi/3).
    std::string arg = plain, latex_arg = plain;
    if (a.kind == AngleValue::Kind::PiMultiple) {
      const numeric p = a.number.numer(), q = a.number.denom();
      const std::string head = p == 1 ? "" : p == -1 ? "-" : to_string(ex(p)) + "*";
      const std::string tail = q == 1 ? "" : "/" + to_string(ex(q));
      arg = "(" + head + "pi" + tail + ")";
      latex_arg = "(" + (p == 1 ? "" : p == -1 ? "-" : to_string(ex(p))) + "\\pi" + tail + ")";
    }
    const std::string call = a.kind == AngleValue::Kind::Param ? "(" + arg + ")" : arg;
    name_symbol(c, {"cos" + call, "cos" + call, "\\cos " + latex_arg, 500 + 2 * n});
    name_symbol(s, {"sin" + call, "sin" + call, "\\sin " + latex_arg, 500 + 2 * n + 1});
    trig_.push_back({c, s, -1, {}, value});
    it = constant_angle_by_text_.emplace(plain, static_cast<int>(trig_.size()) - 1).first;
  }
  return {trig_[it->second].c, trig_[it->second].s};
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
  name_symbol(c, {"c" + idx, "cos(" + arg + ")", "c_{" + idx + "}", rank});
  name_symbol(s, {"s" + idx, "sin(" + arg + ")", "s_{" + idx + "}", rank + 1});
  trig_.push_back({c, s, -1, js, 0});
  sum_pair_index_[js] = static_cast<int>(trig_.size()) - 1;
  return trig_.back();
}

namespace {

// s^k -> s^(k mod 2) (1 - c^2)^(k div 2) for every pair, in one term of an expanded sum.
ex reduce_term(const ex& term, const std::map<ex, ex, ex_is_less>& cos_of_sin, bool& changed) {
  auto reduce_factor = [&](const ex& f) -> ex {
    if (is_a<power>(f) && is_a<symbol>(f.op(0)) && is_a<numeric>(f.op(1))) {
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
  ex x = expand(e);
  bool changed = false;
  if (is_a<add>(x)) {
    exvector terms;
    terms.reserve(x.nops());
    for (size_t i = 0; i < x.nops(); ++i)
      terms.push_back(reduce_term(x.op(i), cos_of_sin, changed));
    return changed ? ex(add(terms)) : x;
  }
  return reduce_term(x, cos_of_sin, changed);
}

ex Ring::reduce(const ex& e) const { return reduce_with(e, trig_); }

const SymbolNames& Ring::names(const ex& sym) const {
  auto it = names_.find(sym);
  if (it == names_.end()) throw std::logic_error("symbol without a name: " + to_string(sym));
  return it->second;
}

bool Ring::is_joint_symbol(const ex& sym) const {
  for (const auto& t : trig_)
    if ((t.joint >= 0 || !t.sum_of.empty()) && (sym.is_equal(t.c) || sym.is_equal(t.s)))
      return true;
  for (const auto& j : joints_)
    if (j.type == JointType::Prismatic && sym.is_equal(j.q)) return true;
  return false;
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
