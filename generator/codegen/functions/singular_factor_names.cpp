// singular_factor_name(), _class() and _power(): the factors of det J as `kinegen analyze`
// prints them, as functions (the seed arms have none, and a zero-length array is not C++).
#include "codegen/code_builder.hpp"
#include "codegen/functions/functions.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen::emitters {

namespace {

int factor_count(const Analysis& a) {
  return a.identically_singular ? 0 : static_cast<int>(a.factorization.factors.size());
}

// A lookup of literals: `type array[] = {...}; return array[i]`, `none` outside.
std::string literal_switch(const api::Function& f, const std::string& type,
                           const std::string& array, const std::vector<std::string>& literals,
                           const std::string& none) {
  std::string out = std::string(f.signature) + " {\n";
  if (literals.empty()) return out + "  (void)i;\n  return " + none + ";\n}\n";
  out += "  constexpr " + type + " " + array + "[] = {";
  for (size_t k = 0; k < literals.size(); ++k) out += (k ? ", " : "") + literals[k];
  return out + "};\n  return i >= 0 && i < " + std::to_string(literals.size()) + " ? " + array +
         "[i] : " + none + ";\n}\n";
}

// The C++ standard asks compilers to support string literals of 65,536 characters at least, and
// clang -Wpedantic warns beyond that; the factors of a general arm print longer (100 kB), and both
// compilers take them, so the lookup says so for its own lines only.
constexpr std::size_t kPortableLiteral = 65536;

std::string string_switch(const api::Function& f, const std::vector<std::string>& v) {
  std::vector<std::string> quoted;
  bool long_literal = false;
  for (const auto& s : v) {
    quoted.push_back(CodeBuilder::quote(s));
    long_literal = long_literal || s.size() >= kPortableLiteral;
  }
  const std::string body = literal_switch(f, "const char*", "names", quoted, "\"\"");
  if (!long_literal) return body;
  return "#pragma GCC diagnostic push\n#pragma GCC diagnostic ignored \"-Woverlength-strings\"\n" +
         body + "#pragma GCC diagnostic pop\n";
}

}  // namespace

// The first of the factor functions also declares their count.
std::string singular_factor_name(const Analysis& a, const api::Function& f) {
  std::vector<std::string> texts;
  if (!a.identically_singular)
    for (const auto& c : a.conditions)
      texts.push_back(print_polynomial(*a.ring, c.display, Notation::Text));
  return "// The factors of det J in the order `kinegen analyze` prints them.\n"
         "inline constexpr int num_singular_factors = " +
         std::to_string(factor_count(a)) + ";\n\n" + string_switch(f, texts);
}

std::string singular_factor_class(const Analysis& a, const api::Function& f) {
  std::vector<std::string> classes;
  if (!a.identically_singular)
    for (const auto& c : a.conditions) classes.push_back(to_string(c.cls));
  return string_switch(f, classes);
}

std::string singular_factor_power(const Analysis& a, const api::Function& f) {
  std::vector<std::string> powers;
  if (!a.identically_singular)
    for (const auto& factor : a.factorization.factors)
      powers.push_back(std::to_string(factor.power));
  return std::string(f.doc) + literal_switch(f, "int", "powers", powers, "0") + "\n";
}

}  // namespace kinegen::emitters
