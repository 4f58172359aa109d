#include "spec/names.hpp"

#include <algorithm>
#include <set>

#include "spec/text_util.hpp"

namespace kinegen::spec_detail {
namespace {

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
                                              "inverse",
                                              "max_ik_solutions",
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

}  // namespace

std::string name_problem(const std::string& name, const std::string& what, int joint_index) {
  if (name.size() > kMaxNameChars)
    return what + " is " + std::to_string(name.size()) + " characters long; at most " +
           std::to_string(kMaxNameChars) + " are allowed";
  if (!is_identifier(name))
    return what +
           " must be an identifier (letters, digits and '_', not starting with a digit); "
           "found '" +
           name + "'";
  const std::string rename = "; rename it (e.g. '" + suggested_name(name) + "')";
  if (cpp_keywords().count(name))
    return what + " '" + name +
           "' is a C++ keyword, and names become identifiers in the "
           "generated C++ code" +
           rename;
  if (name[0] == '_' || name.find("__") != std::string::npos)
    return what + " '" + name +
           "' is a reserved identifier in C++ (names that begin with '_' "
           "or contain '__' are reserved)" +
           rename;
  if (is_standard_macro(name))
    return what + " '" + name + "' is a macro of the C/C++ standard library" + rename;
  if (is_prefix_number(name, "q") && name != "q" + std::to_string(joint_index + 1))
    return what + " '" + name + "' clashes with the default joint names q1, q2, ... (" + name +
           " names joint " + name.substr(1) + " unless that joint is named otherwise)" + rename;
  const std::string why = generated_clash(name);
  if (!why.empty()) return what + " '" + name + "' clashes with a generated name: " + why + rename;
  return "";
}

std::string robot_name_problem(const std::string& name) {
  const bool name_ok = !name.empty() && name[0] >= 'a' && name[0] <= 'z' &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                         return (c >= 'a' && c <= 'z') || is_digit(c) || c == '_';
                       });
  if (!name_ok)
    return "name must match [a-z][a-z0-9_]* (it names a C++ namespace and files); found '" + name +
           "'";
  if (name.size() > kMaxNameChars)
    return "name is " + std::to_string(name.size()) + " characters long; at most " +
           std::to_string(kMaxNameChars) + " are allowed";
  if (cpp_keywords().count(name))
    return "name '" + name +
           "' is a C++ keyword, and it names a C++ namespace; choose another (e.g. '" + name +
           "_arm')";
  if (name.find("__") != std::string::npos)
    return "name '" + name + "' contains '__', which C++ reserves; use a single '_'";
  return "";
}

}  // namespace kinegen::spec_detail
