#include "symbolic/irreducible.hpp"

#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include <flint/fmpz_vec.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace kinegen {

namespace {

// The proofs rest on two facts. (1) If G divides P, lc_y(G) divides lc_y(P), so at a point where
// lc_y(P) does not vanish, G(y, point) keeps its degree in y. (2) If f = u * v and f's degree in
// x is kept by a specialisation, so are u's and v's.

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

bool coprime(const FlintPoly& a, const FlintPoly& b, Points& points) {
  if (a.is_zero() || b.is_zero()) return false;
  const auto da = degrees(a), db = degrees(b);
  const size_t n = da.size();
  UniPoly ua, ub, g;
  // A non-constant common divisor G has positive degree in some y in both a and b; at a point
  // keeping a's degree in y, G(y, point) divides both specialisations with that degree (fact 1).
  for (size_t y = 0; y < n; ++y) {
    if (da[y] <= 0 || db[y] <= 0) continue;
    bool shown = false;
    for (int attempt = 0; attempt < 3 && !shown; ++attempt) {
      const auto point = points.next(n);
      specialise(ua, a, static_cast<int>(y), point);
      if (ua.degree() != da[y]) continue;
      specialise(ub, b, static_cast<int>(y), point);
      if (ub.degree() < 0) continue;
      fmpz_poly_gcd(g.get(), ua.get(), ub.get());
      shown = g.degree() == 0;
    }
    if (!shown) return false;
  }
  return true;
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

bool proved_coprime(const FlintPoly& a, const FlintPoly& b) {
  Points points;
  return coprime(a, b, points);
}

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
  UniPoly g;
  const size_t tries = std::min<size_t>(vars.size(), 4);
  for (size_t k = 0; k < tries; ++k) {
    const int x = vars[k];
    const long d = deg[x];
    // With q's degree in x kept and q(x, point) irreducible, one factor of any q = u * v has
    // degree 0 in x (fact 2), so it divides every coefficient of q in x. Degree 1 needs no point.
    bool one_sided = d == 1;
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
    if (!coprime(coeffs[0], coeffs[1], points)) continue;
    out.factors.push_back({std::move(q), 1});
    return out;
  }
  return std::nullopt;
}

}  // namespace kinegen
