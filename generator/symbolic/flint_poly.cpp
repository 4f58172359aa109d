#include "symbolic/flint_poly.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kinegen {

using namespace GiNaC;

namespace {

// Exact in both directions; the decimal string only for numbers past a machine word.
void to_fmpz(fmpz_t out, const numeric& n) {
  if (n.is_integer() && abs(n) < numeric(1L << 62)) {
    fmpz_set_si(out, n.to_long());
    return;
  }
  std::ostringstream s;
  s << n;
  if (fmpz_set_str(out, s.str().c_str(), 10) != 0)
    throw std::invalid_argument("to_flint: not an integer: " + s.str());
}

struct Fmpz {
  fmpz_t v;
  Fmpz() { fmpz_init(v); }
  ~Fmpz() { fmpz_clear(v); }
  Fmpz(const Fmpz&) = delete;
  Fmpz& operator=(const Fmpz&) = delete;
};

}  // namespace

numeric to_numeric(const fmpz_t z) {
  if (fmpz_fits_si(z)) return numeric(static_cast<long>(fmpz_get_si(z)));
  char* str = fmpz_get_str(nullptr, 10, z);
  numeric n(str);
  flint_free(str);
  return n;
}

FlintRing::FlintRing(std::vector<symbol> vars) : vars_(std::move(vars)) {
  for (size_t i = 0; i < vars_.size(); ++i)
    if (!index_.emplace(vars_[i], static_cast<int>(i)).second)
      throw std::invalid_argument("FlintRing: symbol " + vars_[i].get_name() + " given twice");
  // FLINT needs at least one variable; an unused one costs nothing.
  fmpz_mpoly_ctx_init(ctx_, std::max<slong>(1, static_cast<slong>(vars_.size())), ORD_LEX);
  fmpq_mpoly_ctx_init(qctx_, std::max<slong>(1, static_cast<slong>(vars_.size())), ORD_LEX);
}

FlintRing::~FlintRing() {
  fmpq_mpoly_ctx_clear(qctx_);
  fmpz_mpoly_ctx_clear(ctx_);
}

int FlintRing::index_of(const ex& sym) const {
  auto it = index_.find(sym);
  return it == index_.end() ? -1 : it->second;
}

FlintPoly::FlintPoly(const FlintRing& ring) : ring_(&ring) { fmpz_mpoly_init(p_, ring.ctx()); }
FlintPoly::~FlintPoly() { fmpz_mpoly_clear(p_, ring_->ctx()); }
FlintPoly::FlintPoly(const FlintPoly& other) : ring_(other.ring_) {
  fmpz_mpoly_init(p_, ring_->ctx());
  fmpz_mpoly_set(p_, other.p_, ring_->ctx());
}
FlintPoly::FlintPoly(FlintPoly&& other) noexcept : ring_(other.ring_) {
  fmpz_mpoly_init(p_, ring_->ctx());
  fmpz_mpoly_swap(p_, other.p_, ring_->ctx());
}
FlintPoly& FlintPoly::operator=(FlintPoly other) noexcept {
  std::swap(ring_, other.ring_);
  fmpz_mpoly_swap(p_, other.p_, ring_->ctx());
  return *this;
}

long FlintPoly::terms() const { return fmpz_mpoly_length(p_, ring_->ctx()); }
bool FlintPoly::is_zero() const { return fmpz_mpoly_is_zero(p_, ring_->ctx()); }
bool FlintPoly::is_constant() const { return fmpz_mpoly_is_fmpz(p_, ring_->ctx()); }
long FlintPoly::degree(int var) const { return fmpz_mpoly_degree_si(p_, var, ring_->ctx()); }

FlintQPoly::FlintQPoly(const FlintRing& ring) : ring_(&ring) { fmpq_mpoly_init(p_, ring.qctx()); }
FlintQPoly::~FlintQPoly() { fmpq_mpoly_clear(p_, ring_->qctx()); }
FlintQPoly::FlintQPoly(const FlintQPoly& other) : ring_(other.ring_) {
  fmpq_mpoly_init(p_, ring_->qctx());
  fmpq_mpoly_set(p_, other.p_, ring_->qctx());
}
FlintQPoly::FlintQPoly(FlintQPoly&& other) noexcept : ring_(other.ring_) {
  fmpq_mpoly_init(p_, ring_->qctx());
  fmpq_mpoly_swap(p_, other.p_, ring_->qctx());
}
FlintQPoly& FlintQPoly::operator=(FlintQPoly other) noexcept {
  std::swap(ring_, other.ring_);
  fmpq_mpoly_swap(p_, other.p_, ring_->qctx());
  return *this;
}

FlintQPoly to_flint_q(const FlintRing& ring, const ex& e) {
  numeric denominator;
  const FlintPoly z = to_flint(ring, e, denominator);
  FlintQPoly out(ring);
  std::vector<ulong> exp(std::max<size_t>(1, ring.vars().size()));
  Fmpz den, c;
  to_fmpz(den.v, denominator);
  fmpq_t q;
  fmpq_init(q);
  for (long i = 0; i < z.terms(); ++i) {
    fmpz_mpoly_get_term_coeff_fmpz(c.v, z.get(), i, ring.ctx());
    fmpz_mpoly_get_term_exp_ui(exp.data(), z.get(), i, ring.ctx());
    fmpq_set_fmpz_frac(q, c.v, den.v);
    fmpq_mpoly_push_term_fmpq_ui(out.get(), q, exp.data(), ring.qctx());
  }
  fmpq_clear(q);
  fmpq_mpoly_sort_terms(out.get(), ring.qctx());
  fmpq_mpoly_combine_like_terms(out.get(), ring.qctx());
  return out;
}

std::vector<symbol> sorted_symbols(const std::vector<symbol>& symbols) {
  std::set<ex, ex_is_less> seen(symbols.begin(), symbols.end());
  std::vector<symbol> out;
  for (const auto& s : seen) out.push_back(ex_to<symbol>(s));
  std::stable_sort(out.begin(), out.end(),
                   [](const symbol& a, const symbol& b) { return a.get_name() < b.get_name(); });
  return out;
}

std::vector<symbol> symbols_of(const ex& e) {
  std::vector<symbol> found;
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<symbol>(*it)) found.push_back(ex_to<symbol>(*it));
  return sorted_symbols(found);
}

std::vector<symbol> symbols_of(const FlintPoly& p) {
  std::vector<symbol> found;
  for (size_t v = 0; v < p.ring().vars().size(); ++v)
    if (p.degree(static_cast<int>(v)) > 0) found.push_back(p.ring().vars()[v]);
  return sorted_symbols(found);
}

namespace {

// Where each of `from`'s variables is in `to`; throws if one p depends on is missing.
template <typename Poly>
std::vector<slong> variable_map(const Poly& p, const FlintRing& to) {
  const FlintRing& from = p.ring();
  std::vector<slong> map(std::max<size_t>(1, from.vars().size()), -1);
  for (size_t v = 0; v < from.vars().size(); ++v) {
    map[v] = to.index_of(from.vars()[v]);
    if (map[v] < 0 && p.degree(static_cast<int>(v)) > 0)
      throw std::invalid_argument("in_ring: " + from.vars()[v].get_name() +
                                  " is not a variable of the target ring");
  }
  return map;
}

}  // namespace

FlintPoly in_ring(const FlintPoly& p, const FlintRing& target) {
  const auto to = variable_map(p, target);
  FlintPoly out(target);
  fmpz_mpoly_compose_fmpz_mpoly_gen(out.get(), p.get(), to.data(), p.ring().ctx(), target.ctx());
  return out;
}

FlintQPoly in_ring(const FlintQPoly& p, const FlintRing& target) {
  const auto to = variable_map(p, target);
  FlintQPoly out(target);
  fmpq_mpoly_compose_fmpq_mpoly_gen(out.get(), p.get(), to.data(), p.ring().qctx(), target.qctx());
  return out;
}

FlintPoly to_flint(const FlintRing& ring, const ex& input, numeric& denominator) {
  const ex e = expand(input);
  const size_t nvars = std::max<size_t>(1, ring.vars().size());
  struct Term {
    numeric coeff;
    std::vector<ulong> exp;
  };
  std::vector<Term> terms;
  auto bad = [&](const ex& what, const char* why) {
    std::ostringstream s;
    s << "to_flint: " << why << ": " << what;
    throw std::invalid_argument(s.str());
  };
  auto add_factor = [&](const ex& f, Term& t) {
    if (is_a<numeric>(f)) {
      const numeric& n = ex_to<numeric>(f);
      if (!n.is_rational()) bad(f, "not a rational coefficient");
      t.coeff *= n;
      return;
    }
    ex base = f;
    long k = 1;
    if (is_a<power>(f)) {
      base = f.op(0);
      if (!f.op(1).info(info_flags::posint)) bad(f, "not a positive integer power");
      k = ex_to<numeric>(f.op(1)).to_long();
    }
    const int i = is_a<symbol>(base) ? ring.index_of(base) : -1;
    if (i < 0) bad(f, "not a variable of the ring");
    t.exp[i] += static_cast<ulong>(k);
  };
  auto one = [&](const ex& term) {
    Term t{1, std::vector<ulong>(nvars, 0)};
    if (is_a<mul>(term))
      for (size_t i = 0; i < term.nops(); ++i) add_factor(term.op(i), t);
    else
      add_factor(term, t);
    terms.push_back(std::move(t));
  };
  if (is_a<add>(e))
    for (size_t i = 0; i < e.nops(); ++i) one(e.op(i));
  else if (!e.is_zero())
    one(e);

  denominator = 1;
  for (const auto& t : terms) denominator = lcm(denominator, t.coeff.denom());
  FlintPoly out(ring);
  Fmpz c;
  for (const auto& t : terms) {
    to_fmpz(c.v, t.coeff * denominator);
    fmpz_mpoly_push_term_fmpz_ui(out.get(), c.v, t.exp.data(), ring.ctx());
  }
  fmpz_mpoly_sort_terms(out.get(), ring.ctx());
  fmpz_mpoly_combine_like_terms(out.get(), ring.ctx());
  return out;
}

ex from_flint(const FlintPoly& p) {
  const FlintRing& ring = p.ring();
  const long n = p.terms();
  std::vector<ulong> exp(std::max<size_t>(1, ring.vars().size()));
  Fmpz c;
  exvector terms;
  terms.reserve(n);
  for (long i = 0; i < n; ++i) {
    fmpz_mpoly_get_term_coeff_fmpz(c.v, p.get(), i, ring.ctx());
    fmpz_mpoly_get_term_exp_ui(exp.data(), p.get(), i, ring.ctx());
    exvector factors{to_numeric(c.v)};
    for (size_t v = 0; v < ring.vars().size(); ++v)
      if (exp[v] != 0) factors.push_back(pow(ring.vars()[v], static_cast<long>(exp[v])));
    terms.push_back(mul(factors));
  }
  return add(terms);
}

ex from_flint(const FlintQPoly& p) {
  const FlintRing& ring = p.ring();
  const long n = p.terms();
  std::vector<ulong> exp(std::max<size_t>(1, ring.vars().size()));
  fmpq_t c;
  fmpq_init(c);
  exvector terms;
  terms.reserve(n);
  for (long i = 0; i < n; ++i) {
    fmpq_mpoly_get_term_coeff_fmpq(c, p.get(), i, ring.qctx());
    fmpq_mpoly_get_term_exp_ui(exp.data(), p.get(), i, ring.qctx());
    exvector factors{to_numeric(fmpq_numref(c)) / to_numeric(fmpq_denref(c))};
    for (size_t v = 0; v < ring.vars().size(); ++v)
      if (exp[v] != 0) factors.push_back(pow(ring.vars()[v], static_cast<long>(exp[v])));
    terms.push_back(mul(factors));
  }
  fmpq_clear(c);
  return add(terms);
}

FlintFactorization factor(const FlintPoly& p) {
  const FlintRing& ring = p.ring();
  fmpz_mpoly_factor_t f;
  fmpz_mpoly_factor_init(f, ring.ctx());
  FlintFactorization out;
  const int ok = fmpz_mpoly_factor(f, p.get(), ring.ctx());
  if (ok) {
    out.constant = to_numeric(f->constant);
    for (slong i = 0; i < f->num; ++i) {
      FlintPoly g(ring);
      fmpz_mpoly_swap(g.get(), f->poly + i, ring.ctx());
      out.factors.push_back({std::move(g), static_cast<int>(fmpz_get_si(f->exp + i))});
    }
  }
  fmpz_mpoly_factor_clear(f, ring.ctx());
  // FLINT fails only when exponents overflow a word, far beyond anything the budget lets through.
  if (!ok) throw std::runtime_error("fmpz_mpoly_factor failed");
  return out;
}

FlintPoly gcd(const FlintPoly& a, const FlintPoly& b) {
  FlintPoly g(a.ring());
  if (!fmpz_mpoly_gcd(g.get(), a.get(), b.get(), a.ring().ctx()))
    throw std::runtime_error("fmpz_mpoly_gcd failed");
  return g;
}

std::optional<FlintPoly> divides(const FlintPoly& a, const FlintPoly& b) {
  // FLINT aborts the process on a division by zero.
  if (b.is_zero()) throw std::invalid_argument("divides: division by the zero polynomial");
  FlintPoly q(a.ring());
  if (!fmpz_mpoly_divides(q.get(), a.get(), b.get(), a.ring().ctx())) return std::nullopt;
  return q;
}

}  // namespace kinegen
