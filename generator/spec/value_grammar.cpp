#include "spec/value_grammar.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "spec/spec_parser.hpp"
#include "spec/text_util.hpp"

namespace kinegen {

using GiNaC::numeric;
using namespace spec_detail;

namespace {

enum class NumberStatus { Ok, NotANumber, NotFinite, TooManyDigits, TooLarge, TooSmall };

struct Number {
  NumberStatus status = NumberStatus::NotANumber;
  numeric value = 0;
  int digits = 0;  // significant digits
};

// [+-] digits [. digits] [e [+-] digits], read exactly. Values must have at most
// kMaxSignificantDigits significant digits and lie in 1e-12 <= |x| <= 1e6 (or be 0): the generated
// code holds them as doubles, and lengths are in metres, angles in radians or degrees.
Number read_number(const std::string& s) {
  Number r;
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  {
    const std::string rest = lower(s.substr(i));
    if (rest == "inf" || rest == ".inf" || rest == "infinity" || rest == "nan" || rest == ".nan") {
      r.status = NumberStatus::NotFinite;
      return r;
    }
  }
  std::string ip, fp;
  while (i < s.size() && is_digit(s[i])) ip += s[i++];
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) fp += s[i++];
  }
  if (ip.empty() && fp.empty()) return r;
  long exponent = 0;
  bool huge_exponent = false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    std::string ed;
    while (i < s.size() && is_digit(s[i])) ed += s[i++];
    if (ed.empty()) return r;
    ed.erase(0, std::min(ed.find_first_not_of('0'), ed.size()));
    if (ed.size() > 6)
      huge_exponent = true;
    else if (!ed.empty())
      exponent = std::stol(ed);
    if (eneg) exponent = -exponent;
    if (huge_exponent) exponent = eneg ? -10000000 : 10000000;
  }
  if (i != s.size()) return r;
  std::string digits = ip + fp;
  long exp10 = exponent - static_cast<long>(fp.size());
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
  if (digits.empty()) {
    r.status = NumberStatus::Ok;
    return r;
  }
  while (digits.back() == '0') digits.pop_back(), ++exp10;
  r.digits = static_cast<int>(digits.size());
  if (r.digits > kMaxSignificantDigits) {
    r.status = NumberStatus::TooManyDigits;
    return r;
  }
  const long order = r.digits - 1 + exp10;  // floor(log10 |x|)
  if (order > 6) {
    r.status = NumberStatus::TooLarge;
    return r;
  }
  if (order < -12) {
    r.status = NumberStatus::TooSmall;
    return r;
  }
  numeric x(digits.c_str());
  const numeric ten(10);
  x = exp10 >= 0 ? x * ten.power(exp10) : x / ten.power(-exp10);
  if (x > numeric(1000000)) {
    r.status = NumberStatus::TooLarge;
    return r;
  }
  r.value = negative ? -x : x;
  r.status = NumberStatus::Ok;
  return r;
}

// An angle in units of pi reduced to (-1, 1], so that equal angles compare equal.
numeric reduce_turns(const numeric& k) {
  const numeric p = k.numer(), q = k.denom();
  numeric r = GiNaC::mod(p, 2 * q) / q;  // in [0, 2)
  if (r > 1) r -= 2;
  return r;
}

bool looks_like_expression(const std::string& s) {
  return s.find_first_of("+-*/()^", 1) != std::string::npos ||
         s.find_first_of("*/()^") != std::string::npos;
}

std::vector<std::string> parameter_names(const ValueScope& scope) {
  std::vector<std::string> names;
  if (scope.parameters)
    for (const auto& p : *scope.parameters) names.push_back(p.name);
  return names;
}

const ParameterSpec* find_parameter(const ValueScope& scope, const std::string& name) {
  if (scope.parameters)
    for (const auto& p : *scope.parameters)
      if (p.name == name) return &p;
  return nullptr;
}

void use_parameter(ValueScope& scope, const std::string& name, const std::string& field) {
  if (!find_parameter(scope, name)) {
    const auto names = parameter_names(scope);
    throw ValueError(field + ": parameter '" + name + "' is not defined under 'parameters'" +
                         did_you_mean(name, names) +
                         (names.empty() ? "" : "; defined parameters: " + join(names)),
                     true);
  }
  if (scope.used) scope.used->insert(name);
}

void warn(ValueScope& scope, const std::string& message) {
  if (scope.warnings) scope.warnings->push_back("warning: " + message);
}

// The length of a number followed by a word, such as 100mm or 90rad, or 0.
std::size_t number_prefix(const std::string& s) {
  std::size_t k = 0;
  while (k < s.size() && (is_digit(s[k]) || s[k] == '.')) ++k;
  return k > 0 && read_number(s.substr(0, k)).status == NumberStatus::Ok ? k : 0;
}

}  // namespace

std::optional<numeric> checked_number(const std::string& s, const std::string& field) {
  const Number x = read_number(s);
  switch (x.status) {
    case NumberStatus::Ok:
      return x.value;
    case NumberStatus::NotANumber:
      return std::nullopt;
    case NumberStatus::NotFinite:
      throw ValueError(field + " must be a finite number; found '" + s + "'");
    case NumberStatus::TooManyDigits:
      throw ValueError(field + ": '" + s + "' has " + std::to_string(x.digits) +
                       " significant digits, too many to be exact: the generated code holds "
                       "values as doubles, which keep " +
                       std::to_string(kMaxSignificantDigits) + "; round it to at most " +
                       std::to_string(kMaxSignificantDigits) + " digits");
    case NumberStatus::TooLarge:
      throw ValueError(field + ": '" + s +
                       "' is too large; values may be at most 1e6 in magnitude "
                       "(lengths are in metres, angles in radians or degrees)");
    case NumberStatus::TooSmall:
      throw ValueError(field + ": '" + s +
                       "' is too small to mean anything (below 1e-12 in magnitude); "
                       "write 0 if you mean zero");
  }
  return std::nullopt;
}

LengthValue read_length(const std::string& text, const std::string& field, ValueScope& scope) {
  LengthValue v;
  const std::string valid = kLengthValid;
  const std::string raw = trim(text);
  if (raw.empty()) throw ValueError(field + " must be " + valid + "; found nothing", true);
  if (auto x = checked_number(raw, field)) {
    v.number = *x;
    return v;
  }
  std::string s = raw;
  if (s[0] == '-' || s[0] == '+') {
    v.sign = s[0] == '-' ? -1 : 1;
    s = trim(s.substr(1));
  }
  if (scope.check_not_variable) scope.check_not_variable(raw);
  if (is_identifier(s)) {
    use_parameter(scope, s, field);
    v.param = s;
    return v;
  }
  if (lower(s).find("deg") != std::string::npos || s.find("pi") != std::string::npos)
    throw ValueError(field + " is a length: it must be " + valid + "; found the angle '" + raw +
                     "'");
  if (const std::size_t k = number_prefix(s)) {
    const std::string unit = trim(s.substr(k));
    const int per_metre = unit == "m" ? 1 : unit == "cm" ? 100 : unit == "mm" ? 1000 : 0;
    if (per_metre != 0) {
      // Divided exactly, then the shortest decimal of the double (0.3, not 0.30000000000000004).
      const std::string metres_text =
          fmt::format("{}{}", v.sign < 0 ? "-" : "",
                      (read_number(s.substr(0, k)).value / per_metre).to_double());
      throw ValueError(field + " is '" + raw +
                       "', but lengths are plain numbers in metres: write '" + metres_text +
                       "' without the unit");
    }
  }
  if (looks_like_expression(s))
    throw ValueError(field + " must be " + valid + "; found '" + raw +
                     "' (expressions are not supported: define a parameter for the value)");
  throw ValueError(field + " must be " + valid + "; found '" + raw + "'", true);
}

AngleValue read_angle(const std::string& text, const std::string& field, ValueScope& scope,
                      bool reduce) {
  AngleValue v;
  const std::string valid = kAngleValid;
  const std::string raw = trim(text);
  v.text = raw;
  std::string s = raw;
  int sign = 1;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    sign = s[0] == '-' ? -1 : 1;
    s = trim(s.substr(1));
  }
  if (s.empty()) throw ValueError(field + " must be " + valid + "; found nothing", true);
  if (s[0] == '-' || s[0] == '+')
    throw ValueError(field + " must be " + valid + "; found '" + raw + "'", true);
  auto finish_pi_multiple = [&](const numeric& turns) {
    v.kind = AngleValue::Kind::PiMultiple;
    v.number = reduce ? reduce_turns(sign * turns) : numeric(sign * turns);
    // The ring holds cos and sin of multiples of 15deg exactly (in sqrt(2), sqrt(3)); of any
    // other multiple of pi it knows only c^2 + s^2 = 1, not the algebraic relations of the value.
    if (reduce && !(v.number * 12).is_integer())
      warn(scope, field + " is " + raw +
                      ", not a multiple of 15deg: kinegen knows its cos and sin only as a point of "
                      "the unit circle, so the analysis holds for a generic angle in its place and "
                      "is not certified exact for this value (write it in radians as a number to "
                      "make it a transcendental constant, for which the analysis is exact)");
    return v;
  };
  if (s.size() > 3 && s.compare(s.size() - 3, 3, "deg") == 0) {
    const std::string num = trim(s.substr(0, s.size() - 3));
    const Number x = read_number(num);
    if (x.status == NumberStatus::Ok) return finish_pi_multiple(x.value / 180);
    if (x.status != NumberStatus::NotANumber) checked_number(num, field);  // throws the reason
    // else perhaps a parameter whose name ends in "deg"
  }
  if (const std::size_t p = s.find("pi"); p != std::string::npos) {
    // k*pi, pi*k, pi/m, k*pi/m, pi*k/m with exact decimals k and m: the angle stays an exact
    // rational multiple of pi, which a parameter could not hold.
    const std::string before = trim(s.substr(0, p)), after = trim(s.substr(p + 2));
    auto factor = [&](const std::string& t, bool divisor) -> std::optional<numeric> {
      if (t.empty() || !(is_digit(t[0]) || t[0] == '.')) return std::nullopt;
      if (all_digits(t) && t.size() > 6) {
        if (divisor)
          throw ValueError(field + ": the divisor of pi in '" + raw +
                           "' is too large (at most 6 digits); write "
                           "such a small angle as a number in radians");
        throw ValueError(field + ": the multiple of pi in '" + raw +
                         "' is too large; write the angle within one "
                         "or two turns (e.g. 2*pi)");
      }
      if (read_number(t).status == NumberStatus::NotANumber) return std::nullopt;
      return checked_number(t, field);  // throws the reason if out of range
    };
    std::optional<numeric> k = numeric(1);
    if (!before.empty())
      k = before.back() == '*' ? factor(trim(before.substr(0, before.size() - 1)), false)
                               : std::nullopt;
    std::string rest = after;
    if (k && !rest.empty() && rest[0] == '*') {
      const std::size_t slash = rest.find('/');
      const auto f =
          factor(trim(rest.substr(1, slash == std::string::npos ? slash : slash - 1)), false);
      k = f ? std::optional(*k * *f) : std::nullopt;
      rest = slash == std::string::npos ? "" : rest.substr(slash);
    }
    if (k && !rest.empty()) {
      const auto den = rest[0] == '/' ? factor(trim(rest.substr(1)), true) : std::nullopt;
      if (den && den->is_zero()) throw ValueError(field + ": division by zero in '" + raw + "'");
      k = den ? std::optional(*k / *den) : std::nullopt;
    }
    if (k) return finish_pi_multiple(*k);
    if (!before.empty() && read_number(before).status == NumberStatus::Ok && is_digit(before[0]))
      throw ValueError(field + " must be " + valid + "; found '" + raw + "' (write '" + before +
                       "*pi')");
  }
  if (auto x = checked_number(s, field)) {
    v.kind = x->is_zero() ? AngleValue::Kind::PiMultiple : AngleValue::Kind::Radians;
    v.number = sign * *x;
    // 'alpha: 90' is read as 90 radians; no DH angle needs more than a turn, and 30, 45, 90,
    // ... (all more than 2*pi) are almost surely degrees without their unit.
    if (std::abs(x->to_double()) > 2 * M_PI)
      warn(scope, field + " is " + raw +
                      " radians, more than a full turn (plain numbers are radians): if you mean "
                      "degrees, write '" +
                      raw + "deg'");
    return v;
  }
  if (scope.check_not_variable) scope.check_not_variable(raw);
  if (is_identifier(s)) {
    if (!find_parameter(scope, s))
      throw ValueError(field + " must be " + valid + "; found '" + raw +
                           "' (no parameter of that name is defined)" +
                           did_you_mean(s, parameter_names(scope)),
                       true);
    use_parameter(scope, s, field);
    v.kind = AngleValue::Kind::Param;
    v.param = s;
    v.sign = sign;
    return v;
  }
  // A number followed by a word: a unit kinegen does not know.
  if (const std::size_t k = number_prefix(s)) {
    const std::string unit = trim(s.substr(k));
    const std::string plain = (sign < 0 ? "-" : "") + s.substr(0, k);
    if (unit == "rad" || unit == "rads" || unit == "radian" || unit == "radians")
      throw ValueError(field + " is '" + raw + "', but plain numbers are already radians: write '" +
                       plain + "' without the unit (degrees are written '90deg')");
    if (!unit.empty() && unit.find_first_of("+-*/()^ ") == std::string::npos)
      throw ValueError(field + " has an unknown angle unit '" + unit + "' in '" + raw +
                       "'; write degrees as '" + s.substr(0, k) +
                       "deg', or use 'pi/2' or a number in radians");
  }
  const auto ws = words_in(s);
  if (std::find(ws.begin(), ws.end(), "pi") != ws.end())
    throw ValueError(field + " must be " + valid + "; found '" + raw +
                     "' (a multiple of pi is written k*pi, pi*k, pi/m or k*pi/m with numbers k "
                     "and m, e.g. 0.5*pi or 3*pi/4; other expressions with pi are not supported)");
  if (looks_like_expression(s))
    throw ValueError(field + " must be " + valid + "; found '" + raw +
                     "' (expressions are not supported: define a parameter for the value)");
  throw ValueError(field + " must be " + valid + "; found '" + raw + "'", true);
}

double metres(const LengthValue& v, const std::vector<ParameterSpec>& parameters) {
  if (v.param.empty()) return v.number.to_double();
  for (const auto& p : parameters)
    if (p.name == v.param) return v.sign * p.value.to_double();
  throw std::logic_error("length refers to an undefined parameter " + v.param);
}

double radians(const AngleValue& v, const std::vector<ParameterSpec>& parameters) {
  if (v.kind == AngleValue::Kind::Param) {
    for (const auto& p : parameters)
      if (p.name == v.param) return v.sign * p.value.to_double();
    throw std::logic_error("angle refers to an undefined parameter " + v.param);
  }
  const double x = v.number.to_double();
  return v.kind == AngleValue::Kind::PiMultiple ? x * M_PI : x;
}

double read_joint_value(const std::string& text, JointType type,
                        const std::vector<ParameterSpec>& parameters, const std::string& field,
                        std::vector<std::string>* warnings) {
  ValueScope scope;
  scope.parameters = &parameters;
  scope.warnings = warnings;
  if (type == JointType::Prismatic) return metres(read_length(text, field, scope), parameters);
  return radians(read_angle(text, field, scope, false), parameters);
}

}  // namespace kinegen
