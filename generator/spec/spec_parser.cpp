#include "spec/spec_parser.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "spec/spec_error.hpp"

namespace kinegen {
namespace {

using GiNaC::numeric;

constexpr std::size_t kMaxValueChars = 100;  // one DH value or name; descriptions may be longer
constexpr std::size_t kMaxNameChars = 64;
const char* const kRowList = "vx, vy, vz, wx, wy, wz";

// ---------------------------------------------------------------------------------------------
// Text-level checks, before YAML sees the bytes.

SourcePos pos_at(const std::string& text, std::size_t offset) {
  int line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  return {line, static_cast<int>(offset - start) + 1};
}

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// Length of the well-formed UTF-8 sequence at s[i] (no overlongs, surrogates or > U+10FFFF), or 0.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned cp, min;
  if ((c & 0xE0) == 0xC0)
    n = 2, cp = c & 0x1Fu, min = 0x80;
  else if ((c & 0xF0) == 0xE0)
    n = 3, cp = c & 0x0Fu, min = 0x800;
  else if ((c & 0xF8) == 0xF0)
    n = 4, cp = c & 0x07u, min = 0x10000;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned char d = static_cast<unsigned char>(s[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

std::string too_large_message(std::size_t bytes) {
  return "the file is " + std::to_string(bytes) + " bytes; a robot spec may be at most " +
         std::to_string(kMaxSpecBytes) + " bytes (real ones are a few kB): is this the right file?";
}

void check_text(const std::string& text, const std::string& file) {
  if (text.size() > kMaxSpecBytes) throw SpecError(file, {}, too_large_message(text.size()));
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      throw SpecError(file, pos_at(text, i),
                      "the file contains a control character (byte " + hex_byte(c) +
                          "); a robot spec is plain UTF-8 text: is this the right file?");
    const std::size_t n = utf8_length(text, i);
    if (n == 0)
      throw SpecError(file, pos_at(text, i),
                      "the file is not valid UTF-8 (byte " + hex_byte(c) +
                          " here); save it as UTF-8 (plain ASCII is fine)");
    i += n;
  }
}

// ---------------------------------------------------------------------------------------------
// Small helpers.

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

// "a mapping", "a list", "an empty value", "a value": what was found instead.
std::string kind(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "an empty value";
  return "a value";
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string did_you_mean(const std::string& found, const std::vector<std::string>& valid) {
  if (found.size() > kMaxValueChars) return "";
  std::string best;
  int best_d = 3;
  for (const auto& v : valid) {
    const int d = edit_distance(found, v);
    if (d < best_d) best_d = d, best = v;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

bool is_identifier(const std::string& s) {
  if (s.empty() || !(is_alpha(s[0]) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return is_alpha(c) || is_digit(c) || c == '_'; });
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), is_digit);
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

// Identifier-like words in s, for spotting joint variables inside expressions.
std::vector<std::string> words_in(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < s.size();) {
    if (is_alpha(s[i]) || s[i] == '_') {
      std::size_t j = i;
      while (j < s.size() && (is_alpha(s[j]) || is_digit(s[j]) || s[j] == '_')) ++j;
      out.push_back(s.substr(i, j - i));
      i = j;
    } else if (is_digit(s[i])) {
      while (i < s.size() && (is_alpha(s[i]) || is_digit(s[i]) || s[i] == '_' || s[i] == '.')) ++i;
    } else {
      ++i;
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Exact decimals.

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

// ---------------------------------------------------------------------------------------------
// Names.

const std::set<std::string>& cpp_keywords() {
  static const std::set<std::string> k = {"alignas",
                                          "alignof",
                                          "and",
                                          "and_eq",
                                          "asm",
                                          "auto",
                                          "bitand",
                                          "bitor",
                                          "bool",
                                          "break",
                                          "case",
                                          "catch",
                                          "char",
                                          "char8_t",
                                          "char16_t",
                                          "char32_t",
                                          "class",
                                          "compl",
                                          "concept",
                                          "const",
                                          "consteval",
                                          "constexpr",
                                          "constinit",
                                          "const_cast",
                                          "continue",
                                          "co_await",
                                          "co_return",
                                          "co_yield",
                                          "decltype",
                                          "default",
                                          "delete",
                                          "do",
                                          "double",
                                          "dynamic_cast",
                                          "else",
                                          "enum",
                                          "explicit",
                                          "export",
                                          "extern",
                                          "false",
                                          "final",
                                          "float",
                                          "for",
                                          "friend",
                                          "goto",
                                          "if",
                                          "import",
                                          "inline",
                                          "int",
                                          "long",
                                          "module",
                                          "mutable",
                                          "namespace",
                                          "new",
                                          "noexcept",
                                          "not",
                                          "not_eq",
                                          "nullptr",
                                          "operator",
                                          "or",
                                          "or_eq",
                                          "override",
                                          "private",
                                          "protected",
                                          "public",
                                          "register",
                                          "reinterpret_cast",
                                          "requires",
                                          "return",
                                          "short",
                                          "signed",
                                          "sizeof",
                                          "static",
                                          "static_assert",
                                          "static_cast",
                                          "struct",
                                          "switch",
                                          "template",
                                          "this",
                                          "thread_local",
                                          "throw",
                                          "true",
                                          "try",
                                          "typedef",
                                          "typeid",
                                          "typename",
                                          "union",
                                          "unsigned",
                                          "using",
                                          "virtual",
                                          "void",
                                          "volatile",
                                          "wchar_t",
                                          "while",
                                          "xor",
                                          "xor_eq"};
  return k;
}

// Macros the generated headers' includes (<cmath>) may define.
bool is_standard_macro(const std::string& n) {
  static const std::set<std::string> m = {
      "NULL", "NAN",    "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL",       "EOF",
      "EDOM", "ERANGE", "EILSEQ",   "errno",    "assert",    "math_errhandling"};
  return m.count(n) || n.rfind("M_", 0) == 0 || n.rfind("FP_", 0) == 0 || n.rfind("MATH_", 0) == 0;
}

bool is_prefix_number(const std::string& n, const std::string& prefix) {
  return n.size() > prefix.size() && n.rfind(prefix, 0) == 0 && all_digits(n.substr(prefix.size()));
}

// Why a name would clash with something kinegen generates (code or formulas), or "".
std::string generated_clash(const std::string& n) {
  static const std::set<std::string> exact = {"q",
                                              "p",
                                              "T",
                                              "J",
                                              "f",
                                              "S",
                                              "kg_zero",
                                              "dof",
                                              "Params",
                                              "num_task_rows",
                                              "task_rows",
                                              "num_singular_factors",
                                              "forward",
                                              "frames",
                                              "jacobian",
                                              "singular_factors",
                                              "det_jacobian",
                                              "rows",
                                              "table",
                                              "has_limits",
                                              "limits",
                                              "spec",
                                              "std",
                                              "kinegen",
                                              "robots",
                                              "runtime",
                                              "Convention",
                                              "JointType",
                                              "DhRow",
                                              "DhTable"};
  if (n == "pi" || n == "deg") return "it is reserved for angle literals (pi/2, 90deg)";
  static const std::set<std::string> math = {"sin", "cos", "tan", "atan2", "sqrt", "exp",
                                             "log", "abs", "inf", "nan",   "rad"};
  if (math.count(n)) return "it is a function or constant name in the printed formulas";
  if (exact.count(n))
    return "it is a name in the generated code (q, p, T, J, f, S, kg_zero, dof, Params, "
           "task_rows, forward, jacobian, ...)";
  if (is_prefix_number(n, "c") || is_prefix_number(n, "s"))
    return "kinegen names the cosines and sines of joint angles c1, s1, c23, ...";
  if (is_prefix_number(n, "t"))
    return "kinegen names the temporaries of the generated code t0, t1, ...";
  if (is_prefix_number(n, "kc") || is_prefix_number(n, "ks") || is_prefix_number(n, "ca") ||
      is_prefix_number(n, "sa"))
    return "kinegen names the cosines and sines of constant angles kc0, ks0, ca0, sa0, ...";
  return "";
}

// A name like `name` that passes the checks, for "rename it (e.g. ...)".
std::string suggested_name(const std::string& name) {
  std::string s;
  for (char c : name)
    if (!(c == '_' && (s.empty() || s.back() == '_'))) s += c;
  if (s.empty() || !(is_alpha(s[0]))) s = "x" + s;
  return s == name || cpp_keywords().count(s) || !generated_clash(s).empty() || is_standard_macro(s)
             ? s + "_1"
             : s;
}

// ---------------------------------------------------------------------------------------------

enum class Field { A, Alpha, D, Theta, Limit };

struct JointContext {
  int index = 0;  // 0-based
  JointType type = JointType::Revolute;
  std::string name;
};

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  RobotSpec parse(const std::string& text);

 private:
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw SpecError(file_, pos_of(n), msg);
  }

  // A scalar's text; `valid` says what was expected, for the message.
  std::string scalar(const YAML::Node& n, const std::string& field, const std::string& valid,
                     std::size_t max_chars = kMaxValueChars) const {
    if (n.IsNull()) fail(n, field + " has no value; expected " + valid);
    if (!n.IsScalar()) fail(n, field + " must be a single value (" + valid + "); found " + kind(n));
    const std::string& s = n.Scalar();
    if (s.size() > max_chars)
      fail(n, field + " is " + std::to_string(s.size()) + " characters long; expected " + valid +
                  " (at most " + std::to_string(max_chars) + " characters)");
    return s;
  }

  // Counts every node (an alias counts each time it is used), bounds the depth, and rejects
  // non-scalar and duplicate keys anywhere: yaml-cpp keeps duplicates, and lookups see the first.
  void scan(const YAML::Node& n, int depth, const std::string& where) {
    if (++visited_ > kMaxSpecNodes)
      fail(n, "the spec has more than " + std::to_string(kMaxSpecNodes) +
                  " YAML nodes once aliases (*name) are expanded; a robot spec has a few hundred, "
                  "so kinegen refuses to expand it");
    if (depth > kMaxSpecDepth)
      fail(n, "the YAML is nested more than " + std::to_string(kMaxSpecDepth) +
                  " levels deep (or an alias refers to itself); a robot spec needs 4 levels");
    if (n.IsMap()) {
      std::map<std::string, SourcePos> seen;
      for (const auto& kv : n) {
        ++visited_;
        if (!kv.first.IsScalar())
          fail(kv.first, where + ": a key must be a plain name such as 'type'; found " +
                             kind(kv.first) + " as a key");
        const std::string& k = kv.first.Scalar();
        // yaml-cpp keeps '<<' as an ordinary key: without this, it would be an unknown key with a
        // "did you mean" for a one-letter key.
        if (k == "<<")
          fail(kv.first, where +
                             ": YAML merge keys ('<<: *name') are not supported in a robot spec; "
                             "write the keys out in each mapping (an alias of a single value, "
                             "such as 'a: *len', is fine)");
        auto [it, fresh] = seen.emplace(k, pos_of(kv.first));
        if (!fresh)
          fail(kv.first, where + ": duplicate key '" +
                             (k.size() > kMaxValueChars ? k.substr(0, 40) + "..." : k) +
                             "' (first at line " + std::to_string(it->second.line) + ", column " +
                             std::to_string(it->second.column) +
                             "); YAML would silently use only one of them: remove one");
        std::string child = where;
        if (depth == 0) child = k == "joints" ? "joints" : k;
        scan(kv.second, depth + 1, child);
      }
    } else if (n.IsSequence()) {
      std::size_t i = 0;
      for (const auto& e : n) {
        ++i;
        scan(e, depth + 1, depth == 1 && where == "joints" ? "joint " + std::to_string(i) : where);
      }
    }
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& valid,
                  const std::string& where) const {
    for (const auto& kv : map) {
      const std::string& k = kv.first.Scalar();
      if (std::find(valid.begin(), valid.end(), k) == valid.end())
        fail(kv.first, where + ": unknown key '" +
                           (k.size() > kMaxValueChars ? k.substr(0, 40) + "..." : k) + "'" +
                           did_you_mean(k, valid) + "; valid keys: " + join(valid));
    }
  }

  // Joint and parameter names: identifiers that work in C++ and in the printed formulas.
  void check_name(const YAML::Node& n, const std::string& name, const std::string& what,
                  int joint_index) const {
    if (name.size() > kMaxNameChars)
      fail(n, what + " is " + std::to_string(name.size()) + " characters long; at most " +
                  std::to_string(kMaxNameChars) + " are allowed");
    if (!is_identifier(name))
      fail(n, what +
                  " must be an identifier (letters, digits and '_', not starting with a digit); "
                  "found '" +
                  name + "'");
    const std::string rename = "; rename it (e.g. '" + suggested_name(name) + "')";
    if (cpp_keywords().count(name))
      fail(n, what + " '" + name +
                  "' is a C++ keyword, and names become identifiers in the "
                  "generated C++ code" +
                  rename);
    if (name[0] == '_' || name.find("__") != std::string::npos)
      fail(n, what + " '" + name +
                  "' is a reserved identifier in C++ (names that begin with '_' "
                  "or contain '__' are reserved)" +
                  rename);
    if (is_standard_macro(name))
      fail(n, what + " '" + name + "' is a macro of the C/C++ standard library" + rename);
    if (is_prefix_number(name, "q") && name != "q" + std::to_string(joint_index + 1))
      fail(n, what + " '" + name + "' clashes with the default joint names q1, q2, ... (" + name +
                  " names joint " + name.substr(1) + " unless that joint is named otherwise)" +
                  rename);
    const std::string why = generated_clash(name);
    if (!why.empty())
      fail(n, what + " '" + name + "' clashes with a generated name: " + why + rename);
  }

  // A reference to a joint variable where a constant is expected: say what the field means.
  void check_not_variable(const YAML::Node& n, const std::string& raw, const std::string& field,
                          Field which, const JointContext* jc) const {
    for (const auto& w : words_in(raw)) {
      auto it = joint_names_.find(w);
      if (it == joint_names_.end() || spec_.find_parameter(w)) continue;
      const bool own = jc && it->second == jc->index;
      if (jc && own && which == Field::Theta && jc->type == JointType::Revolute)
        fail(n, field +
                    " of a revolute joint is the constant offset added to its variable (theta = " +
                    w + " + offset); found '" + raw + "', which uses the joint variable " + w +
                    ": write only the offset (e.g. 0 or pi/2)");
      if (jc && own && which == Field::D && jc->type == JointType::Prismatic)
        fail(n, field + " of a prismatic joint is the constant offset added to its variable (d = " +
                    w + " + offset); found '" + raw + "', which uses the joint variable " + w +
                    ": write only the offset (e.g. 0 or a parameter)");
      if (jc && which == Field::D && jc->type == JointType::Revolute)
        fail(n, field + " of a revolute joint is a constant (only theta varies); found '" + raw +
                    "', which uses the joint variable " + w +
                    ": write a number or a parameter, or make the joint 'type: prismatic'");
      if (jc && which == Field::Theta && jc->type == JointType::Prismatic)
        fail(n, field + " of a prismatic joint is a constant (only d varies); found '" + raw +
                    "', which uses the joint variable " + w +
                    ": write an angle such as 0 or 90deg, or make the joint 'type: revolute'");
      fail(n, field + " must be a constant; found '" + raw +
                  "', which uses the variable of joint " + std::to_string(it->second + 1) + " (" +
                  w + "): DH values cannot depend on joint variables");
    }
  }

  bool looks_like_expression(const std::string& s) const {
    return s.find_first_of("+-*/()^", 1) != std::string::npos ||
           s.find_first_of("*/()^") != std::string::npos;
  }

  // A checked exact number, or nullopt when s is not written as a number.
  std::optional<numeric> number(const YAML::Node& n, const std::string& s,
                                const std::string& field) const {
    const Number x = read_number(s);
    switch (x.status) {
      case NumberStatus::Ok:
        return x.value;
      case NumberStatus::NotANumber:
        return std::nullopt;
      case NumberStatus::NotFinite:
        fail(n, field + " must be a finite number; found '" + s + "'");
      case NumberStatus::TooManyDigits:
        fail(n, field + ": '" + s + "' has " + std::to_string(x.digits) +
                    " significant digits, too many to be exact: the generated code holds values as "
                    "doubles, which keep " +
                    std::to_string(kMaxSignificantDigits) + "; round it to at most " +
                    std::to_string(kMaxSignificantDigits) + " digits");
      case NumberStatus::TooLarge:
        fail(n, field + ": '" + s +
                    "' is too large; values may be at most 1e6 in magnitude "
                    "(lengths are in metres, angles in radians or degrees)");
      case NumberStatus::TooSmall:
        fail(n, field + ": '" + s +
                    "' is too small to mean anything (below 1e-12 in magnitude); "
                    "write 0 if you mean zero");
    }
    return std::nullopt;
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

  LengthValue length(const YAML::Node& n, const std::string& field, Field which,
                     const JointContext* jc) {
    LengthValue v;
    if (!n) return v;  // absent: zero
    v.pos = pos_of(n);
    const std::string valid = "a number in metres or a parameter name such as 'a2' or '-a2'";
    const std::string raw = trim(scalar(n, field, valid));
    if (raw.empty()) fail(n, field + " must be " + valid + "; found nothing");
    if (auto x = number(n, raw, field)) {
      v.number = *x;
      return v;
    }
    std::string s = raw;
    if (s[0] == '-' || s[0] == '+') {
      v.sign = s[0] == '-' ? -1 : 1;
      s = trim(s.substr(1));
    }
    check_not_variable(n, raw, field, which, jc);
    if (is_identifier(s)) {
      use_parameter(n, s, field);
      v.param = s;
      return v;
    }
    if (lower(s).find("deg") != std::string::npos || s.find("pi") != std::string::npos)
      fail(n, field + " is a length: it must be " + valid + "; found the angle '" + raw + "'");
    if (looks_like_expression(s))
      fail(n, field + " must be " + valid + "; found '" + raw +
                  "' (expressions are not supported: define a parameter for the value)");
    fail(n, field + " must be " + valid + "; found '" + raw + "'");
  }

  // reduce: to (-pi, pi] (DH angles); limits keep the angle as written (-170deg..170deg and
  // 0..340deg are different ranges).
  AngleValue angle(const YAML::Node& n, const std::string& field, Field which,
                   const JointContext* jc, bool reduce = true) {
    AngleValue v;
    v.text = "0";
    if (!n) return v;  // absent: zero
    v.pos = pos_of(n);
    const std::string valid =
        "an angle (a number in radians, '90deg', 'pi/2', 'pi') or a parameter";
    const std::string raw = trim(scalar(n, field, valid));
    v.text = raw;
    std::string s = raw;
    int sign = 1;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
      sign = s[0] == '-' ? -1 : 1;
      s = trim(s.substr(1));
    }
    if (s.empty()) fail(n, field + " must be " + valid + "; found nothing");
    if (s[0] == '-' || s[0] == '+') fail(n, field + " must be " + valid + "; found '" + raw + "'");
    auto finish_pi_multiple = [&](const numeric& turns) {
      v.kind = AngleValue::Kind::PiMultiple;
      v.number = reduce ? reduce_turns(sign * turns) : numeric(sign * turns);
      // The ring holds cos and sin of multiples of 15deg exactly (in sqrt(2), sqrt(3)); of any
      // other multiple of pi it knows only c^2 + s^2 = 1, not the algebraic relations of the value.
      if (reduce && !(v.number * 12).is_integer())
        spec_.warnings.push_back(spec_diagnostic(
            file_, v.pos,
            "warning: " + field + " is " + raw +
                ", not a multiple of 15deg: kinegen knows its cos and sin only as a point of the "
                "unit circle, so the analysis holds for a generic angle in its place and is not "
                "certified exact for this value (write it in radians as a number to make it a "
                "transcendental constant, for which the analysis is exact)"));
      return v;
    };
    if (s.size() > 3 && s.compare(s.size() - 3, 3, "deg") == 0) {
      const std::string num = trim(s.substr(0, s.size() - 3));
      const Number x = read_number(num);
      if (x.status == NumberStatus::Ok) return finish_pi_multiple(x.value / 180);
      if (x.status != NumberStatus::NotANumber) number(n, num, field);  // fails with the reason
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
            fail(n, field + ": the divisor of pi in '" + raw +
                        "' is too large (at most 6 digits); write "
                        "such a small angle as a number in radians");
          fail(n, field + ": the multiple of pi in '" + raw +
                      "' is too large; write the angle within one "
                      "or two turns (e.g. 2*pi)");
        }
        if (read_number(t).status == NumberStatus::NotANumber) return std::nullopt;
        return number(n, t, field);  // fails with the reason if out of range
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
        if (den && den->is_zero()) fail(n, field + ": division by zero in '" + raw + "'");
        k = den ? std::optional(*k / *den) : std::nullopt;
      }
      if (k) return finish_pi_multiple(*k);
      if (!before.empty() && read_number(before).status == NumberStatus::Ok && is_digit(before[0]))
        fail(n, field + " must be " + valid + "; found '" + raw + "' (write '" + before + "*pi')");
    }
    if (auto x = number(n, s, field)) {
      v.kind = x->is_zero() ? AngleValue::Kind::PiMultiple : AngleValue::Kind::Radians;
      v.number = sign * *x;
      // 'alpha: 90' is read as 90 radians; no DH angle needs more than a turn, and 30, 45, 90,
      // ... (all more than 2*pi) are almost surely degrees without their unit.
      if (std::abs(x->to_double()) > 2 * M_PI)
        spec_.warnings.push_back(spec_diagnostic(
            file_, v.pos,
            "warning: " + field + " is " + raw +
                " radians, more than a full turn (plain numbers are radians): if you mean "
                "degrees, write '" +
                raw + "deg'"));
      return v;
    }
    check_not_variable(n, raw, field, which, jc);
    if (is_identifier(s)) {
      if (!spec_.find_parameter(s)) {
        std::vector<std::string> names;
        for (const auto& p : spec_.parameters) names.push_back(p.name);
        fail(n, field + " must be " + valid + "; found '" + raw +
                    "' (no parameter of that name is defined)" + did_you_mean(s, names));
      }
      use_parameter(n, s, field);
      v.kind = AngleValue::Kind::Param;
      v.param = s;
      v.sign = sign;
      return v;
    }
    // A number followed by a word: a unit kinegen does not know.
    std::size_t k = 0;
    while (k < s.size() && (is_digit(s[k]) || s[k] == '.')) ++k;
    if (k > 0 && read_number(s.substr(0, k)).status == NumberStatus::Ok) {
      const std::string unit = trim(s.substr(k));
      const std::string plain = (sign < 0 ? "-" : "") + s.substr(0, k);
      if (unit == "rad" || unit == "rads" || unit == "radian" || unit == "radians")
        fail(n, field + " is '" + raw + "', but plain numbers are already radians: write '" +
                    plain + "' without the unit (degrees are written '90deg')");
      if (!unit.empty() && unit.find_first_of("+-*/()^ ") == std::string::npos)
        fail(n, field + " has an unknown angle unit '" + unit + "' in '" + raw +
                    "'; write degrees as '" + s.substr(0, k) +
                    "deg', or use 'pi/2' or a number in radians");
    }
    const auto ws = words_in(s);
    if (std::find(ws.begin(), ws.end(), "pi") != ws.end())
      fail(n, field + " must be " + valid + "; found '" + raw +
                  "' (a multiple of pi is written k*pi, pi*k, pi/m or k*pi/m with numbers k and "
                  "m, e.g. 0.5*pi or 3*pi/4; other expressions with pi are not supported)");
    if (looks_like_expression(s))
      fail(n, field + " must be " + valid + "; found '" + raw +
                  "' (expressions are not supported: define a parameter for the value)");
    fail(n, field + " must be " + valid + "; found '" + raw + "'");
  }

  double limit_value(const YAML::Node& n, const std::string& field, const JointContext& jc) {
    if (jc.type == JointType::Revolute) {
      AngleValue a = angle(n, field, Field::Limit, &jc, false);
      if (a.kind == AngleValue::Kind::Param)
        return a.sign * spec_.find_parameter(a.param)->value.to_double();
      const double x = a.number.to_double();
      return a.kind == AngleValue::Kind::PiMultiple ? x * M_PI : x;
    }
    LengthValue l = length(n, field, Field::Limit, &jc);
    if (!l.param.empty()) return l.sign * spec_.find_parameter(l.param)->value.to_double();
    return l.number.to_double();
  }

  void parse_parameters(const YAML::Node& ps) {
    if (ps.IsNull()) return;  // "parameters:" with nothing under it
    if (!ps.IsMap())
      fail(ps, "parameters must be a mapping of names to values (e.g. 'a2: 0.4318'); found " +
                   kind(ps));
    for (const auto& kv : ps) {
      ParameterSpec p;
      p.name = kv.first.Scalar();
      p.pos = pos_of(kv.first);
      check_name(kv.first, p.name, "parameter name", -2);
      const std::string field = "parameter " + p.name;
      const std::string valid = "a number (metres, or radians where it is used as an angle)";
      const std::string s = trim(scalar(kv.second, field, valid));
      auto x = number(kv.second, s, field);
      if (!x) {
        std::string t = s;
        if (!t.empty() && (t[0] == '-' || t[0] == '+')) t = trim(t.substr(1));
        if (is_identifier(t))
          fail(kv.second, field + " must be " + valid + "; found '" + s +
                              "' (a parameter cannot refer to another parameter)");
        if (t.find("deg") != std::string::npos || t.find("pi") != std::string::npos)
          fail(kv.second,
               field + " must be " + valid + "; found the angle literal '" + s +
                   "' (parameters are plain numbers: write the angle in the joint itself)");
        fail(kv.second, field + " must be " + valid + "; found '" + s + "'");
      }
      p.value = *x;
      spec_.parameters.push_back(p);
    }
  }

  void parse_joints(const YAML::Node& js) {
    if (!js.IsSequence())
      fail(js,
           "joints must be a list of DH rows (one '- {type: revolute, a: ..., alpha: ..., d: ..., "
           "theta: ...}' per joint); found " +
               kind(js));
    if (js.size() == 0) fail(js, "joints is empty; a robot needs at least one joint");
    if (js.size() > static_cast<std::size_t>(kMaxJoints))
      fail(js,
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
      joint_names_.emplace(name, i);
      ++i;
    }
    std::map<std::string, int> seen_names;
    i = 0;
    for (const auto& j : js) {
      const std::string where = "joint " + std::to_string(i + 1);
      if (!j.IsMap())
        fail(j, where + " must be a mapping {type, a, alpha, d, theta}; found " + kind(j));
      check_keys(j, {"type", "name", "a", "alpha", "d", "theta", "limits"}, where);
      JointSpec jt;
      jt.pos = pos_of(j);
      if (!j["type"]) fail(j, where + ": missing 'type' (revolute or prismatic)");
      const std::string t = trim(scalar(j["type"], where + ": 'type'", "revolute or prismatic"));
      if (t == "revolute")
        jt.type = JointType::Revolute;
      else if (t == "prismatic")
        jt.type = JointType::Prismatic;
      else
        fail(j["type"], where + ": 'type' must be revolute or prismatic; found '" + t + "'" +
                            did_you_mean(t, {"revolute", "prismatic"}));
      // Copies only: assigning one YAML::Node to another rebinds the node inside the document.
      const YAML::Node name_node =
          j["name"] ? YAML::Node(j["name"]) : YAML::Node(static_cast<const YAML::Node&>(j));
      jt.name =
          j["name"]
              ? trim(scalar(j["name"], where + ": 'name'", "an identifier such as 'shoulder'"))
              : "q" + std::to_string(i + 1);
      check_name(name_node, jt.name, where + ": joint name", i);
      if (auto [it, fresh] = seen_names.emplace(jt.name, i); !fresh)
        fail(name_node, where + ": duplicate joint name '" + jt.name + "' (joint " +
                            std::to_string(it->second + 1) + " is also called '" + jt.name + "')");
      if (spec_.find_parameter(jt.name))
        fail(name_node, where + ": joint name '" + jt.name +
                            "' is also a parameter; joint and parameter names must differ");
      const JointContext jc{i, jt.type, jt.name};
      jt.a = length(j["a"], where + ": 'a'", Field::A, &jc);
      jt.d = length(j["d"], where + ": 'd'", Field::D, &jc);
      jt.alpha = angle(j["alpha"], where + ": 'alpha'", Field::Alpha, &jc);
      jt.theta = angle(j["theta"], where + ": 'theta'", Field::Theta, &jc);
      if (const YAML::Node l = j["limits"]) {
        const std::string unit = jt.type == JointType::Revolute ? "angles, e.g. [-170deg, 170deg]"
                                                                : "metres, e.g. [0, 0.2]";
        if (!l.IsSequence())
          fail(l, where + ": 'limits' must be a list of two values [lo, hi] in " + unit +
                      "; found " + kind(l));
        if (l.size() != 2)
          fail(l, where + ": 'limits' must be a list of two values [lo, hi] in " + unit +
                      "; found " + std::to_string(l.size()) + " value" +
                      (l.size() == 1 ? "" : "s"));
        const double lo = limit_value(l[0], where + ": limits[0]", jc);
        const double hi = limit_value(l[1], where + ": limits[1]", jc);
        if (!(lo < hi))
          fail(l, where + ": 'limits' must be [lo, hi] with lo < hi; found lo = " +
                      trim(l[0].Scalar()) + ", hi = " + trim(l[1].Scalar()));
        jt.limits = std::make_pair(lo, hi);
      }
      spec_.joints.push_back(jt);
      ++i;
    }
  }

  void parse_task_rows(const YAML::Node& tr) {
    const std::string what = "task_rows must be a list of rows drawn from " +
                             std::string(kRowList) + " (e.g. [vx, vy, wz])";
    if (!tr.IsSequence()) fail(tr, what + "; found " + kind(tr));
    if (tr.size() == 0)
      fail(tr, "task_rows is empty; list the rows to analyse (" + std::string(kRowList) +
                   ") or leave task_rows out for all six");
    if (tr.size() > 6)
      fail(tr, "task_rows has " + std::to_string(tr.size()) +
                   " entries; there are only six rows (" + kRowList +
                   "), each listed at most once");
    const std::vector<std::string> valid(std::begin(kTaskRowNames), std::end(kTaskRowNames));
    std::map<int, SourcePos> seen;
    for (const auto& r : tr) {
      const std::string s =
          trim(scalar(r, "task_rows", "a row name (" + std::string(kRowList) + ")"));
      auto it = std::find(valid.begin(), valid.end(), s);
      if (it == valid.end())
        fail(r, "task_rows: unknown row '" + s + "'" + did_you_mean(s, valid) +
                    "; valid rows: " + kRowList);
      const int idx = static_cast<int>(it - valid.begin());
      if (auto [at, fresh] = seen.emplace(idx, pos_of(r)); !fresh)
        fail(r, "task_rows: row '" + s + "' is repeated (first at line " +
                    std::to_string(at->second.line) + ", column " +
                    std::to_string(at->second.column) + "); list each row once");
      spec_.task_rows.push_back(idx);
    }
  }

  std::string file_;
  RobotSpec spec_;
  std::set<std::string> used_;
  std::map<std::string, int> joint_names_;
  long visited_ = 0;
};

RobotSpec Parser::parse(const std::string& text) {
  check_text(text, file_);
  spec_.file = file_;
  spec_.source_text = text;
  YAML::Node loaded;
  try {
    loaded = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(file_, {e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
  }
  const YAML::Node& root = loaded;
  if (!root || root.IsNull())
    throw SpecError(file_, {},
                    "the file is empty; expected a robot spec (name: ..., joints: [...])");
  if (!root.IsMap())
    fail(root, "a robot spec must be a mapping with keys name, joints, ...; found " + kind(root) +
                   (root.IsScalar() ? " ('" + root.Scalar().substr(0, 40) + "')" : ""));
  scan(root, 0, "robot spec");
  check_keys(root, {"name", "convention", "parameters", "joints", "task_rows", "description"},
             "robot spec");

  if (!root["name"]) throw SpecError(file_, {1, 1}, "missing 'name' (e.g. name: ur5)");
  const YAML::Node name = root["name"];
  spec_.name = trim(scalar(name, "name", "a name such as ur5"));
  const bool name_ok = !spec_.name.empty() && spec_.name[0] >= 'a' && spec_.name[0] <= 'z' &&
                       std::all_of(spec_.name.begin(), spec_.name.end(), [](char c) {
                         return (c >= 'a' && c <= 'z') || is_digit(c) || c == '_';
                       });
  if (!name_ok)
    fail(name, "name must match [a-z][a-z0-9_]* (it names a C++ namespace and files); found '" +
                   spec_.name + "'");
  if (spec_.name.size() > kMaxNameChars)
    fail(name, "name is " + std::to_string(spec_.name.size()) + " characters long; at most " +
                   std::to_string(kMaxNameChars) + " are allowed");
  if (cpp_keywords().count(spec_.name))
    fail(name, "name '" + spec_.name +
                   "' is a C++ keyword, and it names a C++ namespace; choose another (e.g. '" +
                   spec_.name + "_arm')");
  if (spec_.name.find("__") != std::string::npos)
    fail(name, "name '" + spec_.name + "' contains '__', which C++ reserves; use a single '_'");

  if (const YAML::Node d = root["description"])
    if (!d.IsNull()) scalar(d, "description", "a line of text", kMaxSpecBytes);

  if (const YAML::Node c = root["convention"]) {
    const std::string s = trim(scalar(c, "convention", "standard or modified"));
    if (s == "standard")
      spec_.convention = Convention::Standard;
    else if (s == "modified")
      spec_.convention = Convention::Modified;
    else
      fail(c, "convention must be 'standard' or 'modified'; found '" + s + "'" +
                  did_you_mean(s, {"standard", "modified"}));
  }

  if (const YAML::Node ps = root["parameters"]) parse_parameters(ps);

  const YAML::Node js = root["joints"];
  if (!js) throw SpecError(file_, {1, 1}, "missing 'joints' (a list of DH rows, base to tool)");
  parse_joints(js);

  if (const YAML::Node tr = root["task_rows"])
    parse_task_rows(tr);
  else
    spec_.task_rows = {0, 1, 2, 3, 4, 5};

  for (const auto& p : spec_.parameters)
    if (!used_.count(p.name))
      spec_.warnings.push_back(spec_diagnostic(
          file_, p.pos,
          "warning: parameter '" + p.name + "' is defined but not used by any joint"));
  return spec_;
}

struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<GiNaC::numeric> parse_exact_decimal(const std::string& s) {
  const Number x = read_number(s);
  if (x.status != NumberStatus::Ok) return std::nullopt;
  return x.value;
}

RobotSpec parse_robot_spec_text(const std::string& text, const std::string& file) {
  return Parser(file).parse(text);
}

RobotSpec parse_robot_spec_file(const std::string& path) {
  if (path.empty()) throw SpecError("kinegen", {}, "the spec path is empty");
  FileDescriptor f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) {
    const int e = errno;
    std::string why = e == ENOENT    ? "no such file"
                      : e == EACCES  ? "permission denied (the file is not readable)"
                      : e == ENOTDIR ? "a part of the path is not a directory"
                                     : std::strerror(e);
    throw SpecError(path, {}, "cannot open the robot spec: " + why);
  }
  struct stat st {};
  if (::fstat(f.fd, &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw SpecError(
          path, {},
          "is a directory, not a robot spec file (give a .yaml file such as robots/ur5.yaml)");
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMaxSpecBytes)
      throw SpecError(path, {}, too_large_message(static_cast<std::size_t>(st.st_size)));
  }
  std::string text;
  char buf[65536];
  while (text.size() <= kMaxSpecBytes) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      throw SpecError(path, {},
                      std::string("cannot read the robot spec: ") +
                          (e == EISDIR ? "it is a directory" : std::strerror(e)));
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  if (text.size() > kMaxSpecBytes) throw SpecError(path, {}, too_large_message(text.size()));
  return parse_robot_spec_text(text, path);
}

}  // namespace kinegen
