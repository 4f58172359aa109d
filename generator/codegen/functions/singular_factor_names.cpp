// singular_factor_name() and singular_factor_class(): the factors of det J as `kinegen analyze`
// prints them, as functions (the seed arms have none, and a zero-length array is not C++).
#include "codegen/code_builder.hpp"
#include "codegen/functions/functions.hpp"
#include "symbolic/canonical.hpp"

namespace kinegen::emitters {

namespace {

int factor_count(const Analysis& a) {
  return a.identically_singular ? 0 : static_cast<int>(a.factorization.factors.size());
}

std::string string_switch(const api::Function& f, const std::vector<std::string>& v) {
  std::string out = std::string(f.signature) + " {\n";
  if (v.empty()) return out + "  (void)i;\n  return \"\";\n}\n";
  out += "  constexpr const char* names[] = {";
  for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + CodeBuilder::quote(v[k]);
  return out + "};\n  return i >= 0 && i < " + std::to_string(v.size()) +
         " ? names[i] : \"\";\n}\n";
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
  return string_switch(f, classes) + "\n";
}

}  // namespace kinegen::emitters
