#include "codegen/code_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "util/shortest_double.hpp"

namespace kinegen {

std::string CodeBuilder::literal(double x) {
  std::string s = shortest_double(x);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string CodeBuilder::expression(const CodeValue& v) {
  if (v.kind == CodeValue::Kind::Number) return literal(v.number);
  return (v.negated ? "-" : "") + v.code;
}

std::string CodeBuilder::quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string CodeBuilder::operand(const CodeValue& v) {
  return v.kind == CodeValue::Kind::Number ? literal(std::fabs(v.number)) : v.code;
}

CodeValue CodeBuilder::neg(CodeValue a) const {
  if (a.kind == CodeValue::Kind::Number)
    a.number = -a.number;
  else
    a.negated = !a.negated;
  return a;
}

CodeValue CodeBuilder::temp(const std::string& expr, bool scalar, bool negated) {
  auto it = cse_.find(expr);
  std::string name;
  if (it != cse_.end()) {
    name = it->second;
  } else {
    name = prefix_ + std::to_string(next_++);
    cse_.emplace(expr, name);
    lines_.push_back(std::string("const ") + (scalar ? "double " : "S ") + name + " = " + expr +
                     ";");
  }
  CodeValue v = sym(name, scalar);
  v.negated = negated;
  return v;
}

CodeValue CodeBuilder::mul(const CodeValue& a, const CodeValue& b) {
  using K = CodeValue::Kind;
  if (a.is_zero() || b.is_zero()) return num(0);
  if (a.kind == K::Number && b.kind == K::Number) return num(a.number * b.number);
  if (a.kind == K::Number || b.kind == K::Number) {
    const CodeValue& n = a.kind == K::Number ? a : b;
    CodeValue s = a.kind == K::Number ? b : a;
    if (n.number == 1) return s;
    if (n.number == -1) return neg(s);
    bool negated = s.negated != (n.number < 0);
    ++muls_;
    return temp(literal(std::fabs(n.number)) + " * " + s.code, s.scalar, negated);
  }
  // Canonical operand order so that a*b and b*a share one temporary.
  std::string x = operand(a), y = operand(b);
  if (y < x) std::swap(x, y);
  ++muls_;
  return temp(x + " * " + y, a.scalar && b.scalar, a.negated != b.negated);
}

CodeValue CodeBuilder::add(const CodeValue& a, const CodeValue& b) {
  using K = CodeValue::Kind;
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  if (a.kind == K::Number && b.kind == K::Number) return num(a.number + b.number);
  // x - x is a structural zero (a wrist centre's offset from itself, say): fold it, so that the
  // products it would feed fold too.
  if (a.kind == K::Symbol && b.kind == K::Symbol && a.code == b.code && a.negated != b.negated)
    return num(0);
  const bool an = a.kind == K::Number ? a.number < 0 : a.negated;
  const bool bn = b.kind == K::Number ? b.number < 0 : b.negated;
  std::string x = operand(a), y = operand(b);
  const bool scalar = a.scalar && b.scalar;
  ++adds_;
  if (an == bn) {  // x + y or -(x + y)
    if (y < x) std::swap(x, y);
    return temp(x + " + " + y, scalar, an);
  }
  // one negated: keep the positive first; x - y
  const std::string& pos = an ? y : x;
  const std::string& ng = an ? x : y;
  return temp(pos + " - " + ng, scalar, false);
}

std::string CodeBuilder::as_output(const CodeValue& v) {
  if (v.kind == CodeValue::Kind::Number) {
    uses_zero_ = true;
    return v.number == 0 ? "kg_zero" : "kg_zero + " + literal(v.number);
  }
  std::string s = (v.negated ? "-" : "") + v.code;
  if (v.scalar) {
    uses_zero_ = true;
    return "kg_zero + " + (v.negated ? "(-" + v.code + ")" : v.code);
  }
  return s;
}

std::vector<std::string> CodeBuilder::live_lines(const std::vector<std::string>& outputs) const {
  auto is_temp = [&](std::string_view v) {
    return v.size() > prefix_.size() && v.substr(0, prefix_.size()) == prefix_ &&
           std::all_of(v.begin() + static_cast<long>(prefix_.size()), v.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  };
  std::set<std::string, std::less<>> needed;
  auto mark = [&](const std::string& text) {
    for_each_word(text, [&](std::string_view v) {
      if (is_temp(v)) needed.emplace(v);
    });
  };
  for (const auto& l : outputs) mark(l);
  std::vector<bool> keep(lines_.size(), false);
  for (size_t i = lines_.size(); i-- > 0;) {
    const std::string& l = lines_[i];
    const size_t eq = l.find(" = ");
    const size_t name_start = l.rfind(' ', eq - 1) + 1;
    if (!needed.count(std::string_view(l).substr(name_start, eq - name_start))) continue;
    keep[i] = true;
    mark(l.substr(eq));
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < lines_.size(); ++i)
    if (keep[i]) out.push_back(lines_[i]);
  return out;
}

}  // namespace kinegen
