// Straight-line code with constants folded and common subexpressions computed once: every
// non-trivial product or sum becomes one named temporary, keyed by its canonical text.
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace kinegen {

struct CodeValue {
  enum class Kind { Number, Symbol } kind = Kind::Number;
  double number = 0;  // Number
  std::string code;   // Symbol: a variable name or p.<param>
  bool negated = false;
  bool scalar = false;  // Symbol depends on parameters only: a double, not S
  bool is_zero() const { return kind == Kind::Number && number == 0; }
};

// The identifiers of C++ text: maximal runs of [A-Za-z0-9_] (what regex \bNAME\b delimits). One
// scan per text instead of a std::regex per name, which dominated emission time.
template <class F>
void for_each_word(const std::string& text, F&& f) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t i = 0; i < text.size();) {
    if (!word(text[i])) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && word(text[j])) ++j;
    f(std::string_view(text).substr(i, j - i));
    i = j;
  }
}

class CodeBuilder {
 public:
  // Temporaries are named prefix0, prefix1, ...: code of two builders in one scope (a lambda's
  // body inside the function's) needs two prefixes.
  explicit CodeBuilder(std::string prefix = "t") : prefix_(std::move(prefix)) {}
  static CodeValue num(double x) { return {CodeValue::Kind::Number, x, "", false, true}; }
  static CodeValue sym(std::string code, bool scalar) {
    return {CodeValue::Kind::Symbol, 0, std::move(code), false, scalar};
  }

  CodeValue neg(CodeValue a) const;
  CodeValue mul(const CodeValue& a, const CodeValue& b);
  CodeValue add(const CodeValue& a, const CodeValue& b);
  CodeValue sub(const CodeValue& a, const CodeValue& b) { return add(a, neg(b)); }

  // An expression for an output slot of type S.
  std::string as_output(const CodeValue& v);
  const std::vector<std::string>& lines() const { return lines_; }
  // The lines the given statements need, in order (a link's rotation, say, that no output reads
  // is left out).
  std::vector<std::string> live_lines(const std::vector<std::string>& outputs) const;
  bool uses_zero() const { return uses_zero_; }
  int multiplications() const { return muls_; }
  int additions() const { return adds_; }

  // v as a C++ expression of its own type (a literal, or the name with its sign).
  static std::string expression(const CodeValue& v);
  static std::string literal(double x);
  static std::string quote(const std::string& s);  // a C++ string literal

 private:
  CodeValue temp(const std::string& expr, bool scalar, bool negated);
  static std::string operand(const CodeValue& v);  // without sign

  std::string prefix_;
  std::vector<std::string> lines_;
  std::map<std::string, std::string> cse_;
  int next_ = 0, muls_ = 0, adds_ = 0;
  bool uses_zero_ = false;
};

}  // namespace kinegen
