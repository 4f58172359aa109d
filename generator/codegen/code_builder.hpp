// Straight-line code with constants folded and common subexpressions computed once: every
// non-trivial product or sum becomes one named temporary, keyed by its canonical text.
#pragma once

#include <map>
#include <string>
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

class CodeBuilder {
 public:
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
  bool uses_zero() const { return uses_zero_; }
  int multiplications() const { return muls_; }
  int additions() const { return adds_; }

  static std::string literal(double x);
  static std::string quote(const std::string& s);  // a C++ string literal

 private:
  CodeValue temp(const std::string& expr, bool scalar, bool negated);
  static std::string operand(const CodeValue& v);  // without sign

  std::vector<std::string> lines_;
  std::map<std::string, std::string> cse_;
  int next_ = 0, muls_ = 0, adds_ = 0;
  bool uses_zero_ = false;
};

}  // namespace kinegen
