#include "symbolic/canonical.hpp"

#include <algorithm>
#include <stdexcept>

namespace kinegen {

using namespace GiNaC;

namespace {

void add_factor(const Ring& ring, const ex& f, CanonicalTerm& t) {
  if (is_a<numeric>(f)) {
    t.coeff *= ex_to<numeric>(f);
  } else if (is_a<symbol>(f)) {
    t.symbols.emplace_back(f, 1);
  } else if (is_a<power>(f) && is_a<symbol>(f.op(0)) && is_a<numeric>(f.op(1)) &&
             ex_to<numeric>(f.op(1)).is_pos_integer()) {
    t.symbols.emplace_back(f.op(0), ex_to<numeric>(f.op(1)).to_int());
  } else {
    throw std::logic_error("not a polynomial term: " + to_string(f));
  }
  (void)ring;
}

std::string coeff_text(const numeric& c, Notation n) {
  if (n == Notation::Latex && !c.is_integer())
    return "\\frac{" + to_string(ex(c.numer())) + "}{" + to_string(ex(c.denom())) + "}";
  return to_string(ex(c));
}

std::string term_text(const Ring& ring, const CanonicalTerm& t, bool first, Notation n) {
  numeric c = t.coeff;
  std::string sign;
  if (c < 0) {
    sign = first ? "-" : " - ";
    c = -c;
  } else if (!first) {
    sign = " + ";
  }
  std::vector<std::string> parts;
  if (c != 1 || t.symbols.empty()) parts.push_back(coeff_text(c, n));
  for (auto& [s, e] : t.symbols) {
    const SymbolNames& nm = ring.names(s);
    const std::string& base = n == Notation::Text    ? nm.text
                              : n == Notation::Plain ? nm.plain
                                                     : nm.latex;
    if (e == 1)
      parts.push_back(base);
    else if (n == Notation::Latex)
      parts.push_back(base + "^{" + std::to_string(e) + "}");
    else
      parts.push_back(base + "^" + std::to_string(e));
  }
  std::string body;
  const std::string sep = n == Notation::Latex ? " " : "*";
  for (size_t i = 0; i < parts.size(); ++i) body += (i ? sep : "") + parts[i];
  return sign + body;
}

}  // namespace

std::vector<CanonicalTerm> canonical_terms(const Ring& ring, const ex& polynomial) {
  ex e = expand(polynomial);
  std::vector<CanonicalTerm> out;
  if (e.is_zero()) return out;
  auto one = [&](const ex& term) {
    CanonicalTerm t{1, {}, {}, {}};
    if (is_a<mul>(term))
      for (size_t i = 0; i < term.nops(); ++i) add_factor(ring, term.op(i), t);
    else
      add_factor(ring, term, t);
    std::sort(t.symbols.begin(), t.symbols.end(), [&](auto& a, auto& b) {
      return ring.names(a.first).rank < ring.names(b.first).rank;
    });
    for (auto& [s, k] : t.symbols) {
      auto& key = ring.is_joint_symbol(s) ? t.joint_key : t.param_key;
      key.emplace_back(ring.names(s).rank, -k);
    }
    out.push_back(std::move(t));
  };
  if (is_a<add>(e))
    for (size_t i = 0; i < e.nops(); ++i) one(e.op(i));
  else
    one(e);
  std::sort(out.begin(), out.end(), canonical_less);
  return out;
}

bool canonical_less(const CanonicalTerm& a, const CanonicalTerm& b) {
  if (a.joint_key.empty() != b.joint_key.empty()) return b.joint_key.empty();
  if (a.joint_key != b.joint_key) return a.joint_key < b.joint_key;
  if (a.param_key != b.param_key) return a.param_key < b.param_key;
  return a.coeff < b.coeff;
}

std::string print_polynomial(const Ring& ring, const ex& polynomial, Notation n) {
  auto terms = canonical_terms(ring, polynomial);
  if (terms.empty()) return "0";
  std::string s;
  for (size_t i = 0; i < terms.size(); ++i) s += term_text(ring, terms[i], i == 0, n);
  return s;
}

std::string print_factor(const Ring& ring, const ex& factor, int power, Notation n) {
  auto terms = canonical_terms(ring, factor);
  std::string s = print_polynomial(ring, factor, n);
  if (terms.empty()) return s;
  bool atom = terms.size() == 1 && terms[0].coeff == 1 && terms[0].symbols.size() == 1 &&
              terms[0].symbols[0].second == 1;
  bool number = terms.size() == 1 && terms[0].symbols.empty() && terms[0].coeff.is_integer();
  if (!(atom || number) || (power != 1 && !atom && !number))
    s = (n == Notation::Latex ? "\\left(" : "(") + s + (n == Notation::Latex ? "\\right)" : ")");
  if (power != 1)
    s += n == Notation::Latex ? "^{" + std::to_string(power) + "}" : "^" + std::to_string(power);
  return s;
}

std::string print_product(const Ring& ring, int sign, const std::vector<RingFactor>& fs,
                          Notation n) {
  std::string s = sign < 0 ? "-" : "";
  const std::string sep = n == Notation::Latex ? " \\, " : "*";
  for (size_t i = 0; i < fs.size(); ++i)
    s += (i ? sep : "") + print_factor(ring, fs[i].expr, fs[i].power, n);
  if (fs.empty()) s += "1";
  return s;
}

void sort_factors(const Ring& ring, std::vector<RingFactor>& fs) {
  auto key = [&](const RingFactor& f) {
    auto js = ring.joints_in(f.expr);
    auto terms = canonical_terms(ring, f.expr);
    int kind = ring.is_number(f.expr) ? 0 : (js.empty() ? 1 : 2);
    return std::make_tuple(kind, js.size(), js, terms.size(),
                           print_polynomial(ring, f.expr, Notation::Text));
  };
  std::stable_sort(fs.begin(), fs.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
}

}  // namespace kinegen
