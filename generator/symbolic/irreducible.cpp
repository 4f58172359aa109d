#include "symbolic/irreducible.hpp"

#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include <flint/fmpz_vec.h>
#include <flint/nmod_poly.h>
#include <flint/nmod_poly_factor.h>
#include <flint/ulong_extras.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace kinegen {

namespace {

// The proofs rest on two facts. (1) If G divides P, lc_y(G) divides lc_y(P), so at a point where
// lc_y(P) does not vanish, G(y, point) keeps its degree in y. (2) If f = u * v and f's degree in
// x is kept by a specialisation, so are u's and v's. Both hold as well for a point modulo a prime
// p (the specialisation's coefficients in Z/p): a non-vanishing leading coefficient mod p keeps
// the degrees of every divisor's image, so a gcd of degree 0 or an irreducible image mod p is a
// proof too, in word arithmetic instead of integers of hundreds of bits.

class UniPoly {  // fmpz_poly_t, RAII
 public:
  UniPoly() { fmpz_poly_init(p_); }
  ~UniPoly() { fmpz_poly_clear(p_); }
  UniPoly(const UniPoly&) = delete;
  UniPoly& operator=(const UniPoly&) = delete;
  fmpz_poly_struct* get() { return p_; }
  long degree() const { return fmpz_poly_degree(p_); }  // -1 for zero

 private:
  fmpz_poly_t p_;
};

// A fixed sequence of points: the proof found, and so its cost, is the same on every run.
class Points {
 public:
  std::vector<long> next(size_t n) {
    std::vector<long> v(n);
    for (auto& x : v) x = static_cast<long>(rng_() % 2001) - 1000;
    return v;
  }

 private:
  std::mt19937_64 rng_{0x6b696e6567656eULL};
};

class ModPoly {  // nmod_poly_t, RAII
 public:
  explicit ModPoly(ulong prime) { nmod_poly_init(p_, prime); }
  ~ModPoly() { nmod_poly_clear(p_); }
  ModPoly(const ModPoly&) = delete;
  ModPoly& operator=(const ModPoly&) = delete;
  nmod_poly_struct* get() { return p_; }
  long degree() const { return nmod_poly_degree(p_); }  // -1 for zero

 private:
  nmod_poly_t p_;
};

// P's images mod a prime with every variable but one at a point: one pass over the terms gives
// each term's value at the whole point, and the image in y divides y's share back out.
class ModularImages {
 public:
  // point: one non-zero residue per variable.
  ModularImages(const FlintPoly& p, ulong prime, const std::vector<ulong>& point)
      : prime_(prime), ninv_(n_preinvert_limb(prime)), vars_(p.ring().vars().size()) {
    const auto* ctx = p.ring().ctx();
    const size_t n = static_cast<size_t>(p.terms());
    std::vector<ulong> deg(vars_, 0);
    exps_.resize(n * vars_);
    for (size_t i = 0; i < n; ++i) {
      fmpz_mpoly_get_term_exp_ui(exps_.data() + i * vars_, p.get(), static_cast<slong>(i), ctx);
      for (size_t v = 0; v < vars_; ++v) deg[v] = std::max(deg[v], exps_[i * vars_ + v]);
    }
    inverse_powers_.resize(vars_);
    std::vector<std::vector<ulong>> powers(vars_);
    for (size_t v = 0; v < vars_; ++v) {
      const ulong inv = n_invmod(point[v], prime);
      powers[v] = power_table(point[v], deg[v]);
      inverse_powers_[v] = power_table(inv, deg[v]);
    }
    values_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      ulong value = fmpz_fdiv_ui(p.get()->coeffs + i, prime);
      for (size_t v = 0; v < vars_; ++v)
        if (const ulong e = exps_[i * vars_ + v]; e != 0)
          value = n_mulmod2_preinv(value, powers[v][e], prime, ninv_);
      values_[i] = value;
    }
  }

  void image(ModPoly& out, int y) const {
    nmod_poly_zero(out.get());
    const auto& inv = inverse_powers_[static_cast<size_t>(y)];
    for (size_t i = 0; i < values_.size(); ++i) {
      const ulong e = exps_[i * vars_ + static_cast<size_t>(y)];
      const ulong term = n_mulmod2_preinv(values_[i], inv[e], prime_, ninv_);
      const slong k = static_cast<slong>(e);
      nmod_poly_set_coeff_ui(out.get(), k,
                             n_addmod(nmod_poly_get_coeff_ui(out.get(), k), term, prime_));
    }
  }

 private:
  std::vector<ulong> power_table(ulong r, ulong d) const {
    std::vector<ulong> t(d + 1, 1);
    for (ulong k = 1; k <= d; ++k) t[k] = n_mulmod2_preinv(t[k - 1], r, prime_, ninv_);
    return t;
  }

  ulong prime_, ninv_;
  size_t vars_;
  std::vector<ulong> exps_;    // terms x variables
  std::vector<ulong> values_;  // each term at the whole point
  std::vector<std::vector<ulong>> inverse_powers_;
};

// A fixed sequence of primes above 2^62 - 2^40 and of points modulo them: the proof found, and
// so its cost, is the same on every run.
class ModularPoints {
 public:
  ulong prime() const { return prime_; }
  std::vector<ulong> next(size_t n) {
    prime_ = n_nextprime(prime_, 1);
    std::vector<ulong> v(n);
    for (auto& r : v) r = 1 + rng_() % (prime_ - 1);
    return v;
  }

 private:
  ulong prime_ = (1UL << 62) - (1UL << 40);
  std::mt19937_64 rng_{0x6d6f64756c6172ULL};
};

// P with every variable but `var` replaced by point[v]: a polynomial in var.
void specialise(UniPoly& out, const FlintPoly& p, int var, const std::vector<long>& point) {
  const size_t n = p.ring().vars().size();
  std::vector<UniPoly> subs(n);
  std::vector<fmpz_poly_struct*> ptrs(n);
  for (size_t v = 0; v < n; ++v) {
    if (static_cast<int>(v) == var)
      fmpz_poly_set_coeff_si(subs[v].get(), 1, 1);
    else
      fmpz_poly_set_si(subs[v].get(), point[v]);
    ptrs[v] = subs[v].get();
  }
  fmpz_poly_zero(out.get());
  if (!p.is_zero()) fmpz_mpoly_compose_fmpz_poly(out.get(), p.get(), ptrs.data(), p.ring().ctx());
}

std::vector<long> degrees(const FlintPoly& p) {
  std::vector<long> d(p.ring().vars().size(), -1);
  if (!p.is_zero()) fmpz_mpoly_degrees_si(d.data(), p.get(), p.ring().ctx());
  return d;
}

bool coprime(const FlintPoly& a, const FlintPoly& b) {
  if (a.is_zero() || b.is_zero()) return false;
  const auto da = degrees(a), db = degrees(b);
  const size_t n = da.size();
  // A non-constant common divisor G has positive degree in some y in both a and b; at a point
  // keeping a's degree in y, G(y, point) divides both images with that degree (fact 1).
  std::vector<int> open;
  for (size_t y = 0; y < n; ++y)
    if (da[y] > 0 && db[y] > 0) open.push_back(static_cast<int>(y));
  ModularPoints points;
  for (int attempt = 0; attempt < 3 && !open.empty(); ++attempt) {
    const auto point = points.next(n);
    const ulong prime = points.prime();
    const ModularImages ia(a, prime, point), ib(b, prime, point);
    ModPoly ua(prime), ub(prime), g(prime);
    std::erase_if(open, [&](int y) {
      ia.image(ua, y);
      if (ua.degree() != da[static_cast<size_t>(y)]) return false;
      ib.image(ub, y);
      if (ub.degree() < 0) return false;
      nmod_poly_gcd(g.get(), ua.get(), ub.get());
      return g.degree() == 0;
    });
  }
  return open.empty();
}

// Univariate g of degree d irreducible over Q.
bool irreducible(UniPoly& g, long d) {
  if (d == 1) return true;
  fmpz_poly_factor_t fac;
  fmpz_poly_factor_init(fac);
  fmpz_poly_factor(fac, g.get());
  const bool one = fac->num == 1 && fac->exp[0] == 1 && fmpz_poly_degree(fac->p + 0) == d;
  fmpz_poly_factor_clear(fac);
  return one;
}

}  // namespace

bool proved_coprime(const FlintPoly& a, const FlintPoly& b) { return coprime(a, b); }

std::optional<FlintFactorization> factor_if_irreducible(const FlintPoly& p) {
  if (p.is_constant()) return std::nullopt;
  const auto* ctx = p.ring().ctx();
  FlintFactorization out;
  FlintPoly q(p.ring());
  {
    fmpz_t content;
    fmpz_init(content);
    _fmpz_vec_content(content, p.get()->coeffs, p.terms());
    if (fmpz_sgn(p.get()->coeffs + 0) < 0) fmpz_neg(content, content);
    fmpz_mpoly_scalar_divexact_fmpz(q.get(), p.get(), content, ctx);
    out.constant = to_numeric(content);
    fmpz_clear(content);
  }
  const auto deg = degrees(q);
  std::vector<int> vars;
  for (size_t v = 0; v < deg.size(); ++v)
    if (deg[v] > 0) vars.push_back(static_cast<int>(v));
  if (vars.size() < 2) return std::nullopt;  // univariate: FLINT is fast there
  std::stable_sort(vars.begin(), vars.end(), [&](int a, int b) { return deg[a] < deg[b]; });

  Points points;
  ModularPoints modular;
  UniPoly g;
  const size_t tries = std::min<size_t>(vars.size(), 4);
  for (size_t k = 0; k < tries; ++k) {
    const int x = vars[k];
    const long d = deg[x];
    // With q's degree in x kept and q(x, point) irreducible, one factor of any q = u * v has
    // degree 0 in x (fact 2), so it divides every coefficient of q in x. Degree 1 needs no point.
    // An image mod p may factor where q's does not (with probability about 1 - 1/d), so the
    // integer images come after a few primes.
    bool one_sided = d == 1;
    for (int attempt = 0; attempt < 4 && !one_sided; ++attempt) {
      const auto point = modular.next(deg.size());
      ModPoly image(modular.prime());
      ModularImages(q, modular.prime(), point).image(image, x);
      one_sided = image.degree() == d && nmod_poly_is_irreducible(image.get());
    }
    for (int attempt = 0; attempt < 2 && !one_sided; ++attempt) {
      specialise(g, q, x, points.next(deg.size()));
      one_sided = g.degree() == d && irreducible(g, d);
    }
    if (!one_sided) continue;
    // Two of those coefficients coprime: that factor is a constant, ±1 since q is primitive.
    std::vector<FlintPoly> coeffs;
    const slong var = x;
    for (long i = 0; i <= d; ++i) {
      FlintPoly c(q.ring());
      const ulong e = static_cast<ulong>(i);
      fmpz_mpoly_get_coeff_vars_ui(c.get(), q.get(), &var, &e, 1, ctx);
      if (!c.is_zero()) coeffs.push_back(std::move(c));
    }
    if (coeffs.size() < 2) continue;
    std::stable_sort(coeffs.begin(), coeffs.end(),
                     [](const FlintPoly& a, const FlintPoly& b) { return a.terms() < b.terms(); });
    if (!coprime(coeffs[0], coeffs[1])) continue;
    out.factors.push_back({std::move(q), 1});
    return out;
  }
  return std::nullopt;
}

}  // namespace kinegen
