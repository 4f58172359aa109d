#include "symbolic/factorization.hpp"

#include <algorithm>

#include "symbolic/budget.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/flint_poly.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

struct HalfAnglePair {
  symbol c, s, t;
  int D = 0;     // degree of the input in (c, s)
  int pool = 0;  // roots at t = infinity (q = pi) not seen by the t-polynomial
};

// c^a s^b (1+t^2)^(D-a-b) -> (1-t^2)^a (2t)^b (1+t^2)^(D-a-b), one pair at a time, D the
// degree in (c, s). In FLINT: GiNaC's expand of these products took most of the factoring time.
FlintPoly to_half_angle(const FlintPoly& p, int c, int s, int t, int& D) {
  const auto* ctx = p.ring().ctx();
  const long dc = p.degree(c), ds = p.degree(s);
  std::vector<std::pair<std::pair<long, long>, FlintPoly>> parts;
  D = 0;
  const slong vars[2] = {s, c};
  for (long b = 0; b <= ds; ++b)
    for (long a = 0; a <= dc; ++a) {
      FlintPoly coeff(p.ring());
      const ulong exps[2] = {static_cast<ulong>(b), static_cast<ulong>(a)};
      fmpz_mpoly_get_coeff_vars_ui(coeff.get(), p.get(), vars, exps, 2, ctx);
      if (coeff.is_zero()) continue;
      parts.push_back({{a, b}, std::move(coeff)});
      D = std::max(D, static_cast<int>(a + b));
    }
  FlintPoly out(p.ring()), one_minus_t2(p.ring()), one_plus_t2(p.ring()), two_t(p.ring()),
      power(p.ring());
  fmpz_mpoly_gen(two_t.get(), t, ctx);
  fmpz_mpoly_mul(one_plus_t2.get(), two_t.get(), two_t.get(), ctx);
  fmpz_mpoly_neg(one_minus_t2.get(), one_plus_t2.get(), ctx);
  fmpz_mpoly_add_si(one_plus_t2.get(), one_plus_t2.get(), 1, ctx);
  fmpz_mpoly_add_si(one_minus_t2.get(), one_minus_t2.get(), 1, ctx);
  fmpz_mpoly_scalar_mul_si(two_t.get(), two_t.get(), 2, ctx);
  for (auto& [ab, coeff] : parts) {
    const auto [a, b] = ab;
    fmpz_mpoly_pow_ui(power.get(), one_minus_t2.get(), static_cast<ulong>(a), ctx);
    fmpz_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
    fmpz_mpoly_pow_ui(power.get(), two_t.get(), static_cast<ulong>(b), ctx);
    fmpz_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
    fmpz_mpoly_pow_ui(power.get(), one_plus_t2.get(), static_cast<ulong>(D - a - b), ctx);
    fmpz_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
    fmpz_mpoly_add(out.get(), out.get(), coeff.get(), ctx);
  }
  return out;
}

// g(t) / (1+t^2)^d in terms of c, s, times 2^d: t^k -> s^k (1+c)^(d-k) for k <= d,
// s^(2d-k) (1-c)^(k-d) for k >= d (valid for deg g <= 2d), with s^2 written 1 - c^2 at once so
// that the result is in normal form in this pair. In FLINT: the mapping of a large factor through
// GiNaC's expand cost more than the factoring itself.
FlintPoly from_half_angle(const FlintPoly& g, int t, int c, int s, int d) {
  const auto* ctx = g.ring().ctx();
  FlintPoly out(g.ring()), coeff(g.ring()), power(g.ring()), sv(g.ring());
  FlintPoly one_plus_c(g.ring()), one_minus_c(g.ring()), one_minus_c2(g.ring());
  fmpz_mpoly_gen(one_plus_c.get(), c, ctx);
  fmpz_mpoly_neg(one_minus_c.get(), one_plus_c.get(), ctx);
  fmpz_mpoly_add_si(one_plus_c.get(), one_plus_c.get(), 1, ctx);
  fmpz_mpoly_add_si(one_minus_c.get(), one_minus_c.get(), 1, ctx);
  fmpz_mpoly_mul(one_minus_c2.get(), one_plus_c.get(), one_minus_c.get(), ctx);
  fmpz_mpoly_gen(sv.get(), s, ctx);
  const long deg = g.degree(t);
  const slong var = t;
  for (long k = 0; k <= deg; ++k) {
    const ulong kk = static_cast<ulong>(k);
    fmpz_mpoly_get_coeff_vars_ui(coeff.get(), g.get(), &var, &kk, 1, ctx);
    if (coeff.is_zero()) continue;
    const long sp = k <= d ? k : 2 * d - k;
    if (sp % 2) fmpz_mpoly_mul(coeff.get(), coeff.get(), sv.get(), ctx);
    fmpz_mpoly_pow_ui(power.get(), one_minus_c2.get(), static_cast<ulong>(sp / 2), ctx);
    fmpz_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
    fmpz_mpoly_pow_ui(power.get(), (k <= d ? one_plus_c : one_minus_c).get(),
                      static_cast<ulong>(k <= d ? d - k : k - d), ctx);
    fmpz_mpoly_mul(coeff.get(), coeff.get(), power.get(), ctx);
    fmpz_mpoly_add(out.get(), out.get(), coeff.get(), ctx);
  }
  return out;
}

struct Item {
  FlintPoly g;
  int m;
};

FlintPoly product(const FlintPoly& a, const FlintPoly& b) {
  FlintPoly r(a.ring());
  fmpz_mpoly_mul(r.get(), a.get(), b.get(), a.ring().ctx());
  return r;
}

}  // namespace

ex primitive_part(const Ring& ring, const ex& e, numeric& content) {
  auto terms = canonical_terms(ring, e);
  if (terms.empty()) {
    content = 0;
    return 0;
  }
  numeric num_gcd = 0, den_lcm = 1;
  for (auto& t : terms) {
    num_gcd = gcd(num_gcd, t.coeff.numer());
    den_lcm = lcm(den_lcm, t.coeff.denom());
  }
  content = num_gcd / den_lcm;
  if (terms.front().coeff < 0) content = -content;
  return expand(e / content);
}

RingFactorization factor_in_ring(const Ring& ring, const ex& input) {
  RingFactorization out;
  const ex poly = ring.reduce(input);
  if (poly.is_zero()) {  // identically zero: one factor 0, so that sign * product is still right
    out.factors = {{0, 1}};
    out.verified = true;
    return out;
  }

  std::vector<HalfAnglePair> pairs;
  for (const auto& tp : ring.trig_pairs()) {
    if (!poly.has(tp.c) && !poly.has(tp.s)) continue;
    pairs.push_back({tp.c, tp.s, symbol("t_" + tp.c.get_name()), 0, 0});
  }
  // Everything up to the mapped factors stays in FLINT: GiNaC's expand of the large half-angle
  // polynomial and its conversions cost more than the factoring itself.
  std::vector<symbol> vars = symbols_of(poly);
  auto absent = [&](const symbol& x) {
    return std::none_of(vars.begin(), vars.end(), [&](const symbol& v) { return v.is_equal(x); });
  };
  for (const auto& h : pairs)
    for (const symbol& x : {h.c, h.s, h.t})
      if (absent(x)) vars.push_back(x);
  const FlintRing hr(vars);
  numeric denominator;
  FlintPoly p = to_flint(hr, poly, denominator);
  for (auto& h : pairs) {
    const int t = hr.index_of(h.t);
    p = to_half_angle(p, hr.index_of(h.c), hr.index_of(h.s), t, h.D);
    h.pool = 2 * h.D - static_cast<int>(p.degree(t));
  }

  numeric constant = 1;
  std::vector<Item> items;
  // The factoring ring: the half-angle polynomial's variables sorted by name. FLINT's order of
  // factors follows only the input in that ring, never memory layout.
  const FlintRing fr(symbols_of(p));
  // The factoring cannot be interrupted: check its input first.
  budget_check_terms("factoring", static_cast<size_t>(p.terms()));
  {
    const FlintFactorization fac = factor(in_ring(p, fr));
    constant = fac.constant / denominator;
    for (const auto& f : fac.factors) items.push_back({f.poly, f.power});
  }
  budget_check("factoring");

  auto degs = [&](const FlintPoly& g) {
    std::vector<int> d;
    for (auto& h : pairs) {
      const int t = fr.index_of(h.t);
      d.push_back(t < 0 ? 0 : static_cast<int>(std::max(0L, g.degree(t))));
    }
    return d;
  };
  auto odd = [](const std::vector<int>& d) {
    return std::any_of(d.begin(), d.end(), [](int x) { return x % 2 != 0; });
  };
  std::vector<ex> mapped;  // c/s factors, each to the power in mapped_pow
  std::vector<int> mapped_pow;
  bool ok = true;
  // Map group g to (c, s) taking d_i = ceil(deg_i / 2); an odd degree takes a root at infinity.
  // The mapping's ring: the half-angle polynomial's symbols and every pair's c and s.
  std::vector<symbol> map_vars = fr.vars();
  for (const auto& h : pairs) map_vars.insert(map_vars.end(), {h.c, h.s});
  const FlintRing map_ring(map_vars);
  auto map_group = [&](const FlintPoly& g, int m) {
    FlintPoly e = in_ring(g, map_ring);
    numeric den = 1;
    auto d = degs(g);
    for (size_t i = 0; i < pairs.size(); ++i) {
      int di = (d[i] + 1) / 2;
      pairs[i].pool -= m * (2 * di - d[i]);
      if (pairs[i].pool < 0) ok = false;
      e = from_half_angle(e, map_ring.index_of(pairs[i].t), map_ring.index_of(pairs[i].c),
                          map_ring.index_of(pairs[i].s), di);
      den *= numeric(2).power(di);
    }
    mapped.push_back(ring.reduce(from_flint(e) / den));
    mapped_pow.push_back(m);
  };

  // t_i alone, with the root at infinity, is s_i: zero at q = 0 and at q = pi.
  std::vector<Item> rest;
  for (auto& it : items) {
    bool taken = false;
    for (auto& h : pairs) {
      const int t = fr.index_of(h.t);
      if (t < 0 || it.g.terms() != 1 || it.g.degree(t) != 1) continue;
      FlintPoly minus(fr);
      fmpz_mpoly_neg(minus.get(), it.g.get(), fr.ctx());
      const int sgn = fmpz_mpoly_is_gen(it.g.get(), t, fr.ctx())
                          ? 1
                          : (fmpz_mpoly_is_gen(minus.get(), t, fr.ctx()) ? -1 : 0);
      if (sgn != 0 && h.pool >= it.m) {
        if (sgn < 0 && it.m % 2) constant = -constant;
        FlintPoly gen(fr);
        fmpz_mpoly_gen(gen.get(), t, fr.ctx());
        map_group(gen, it.m);
        taken = true;
        break;
      }
    }
    if (!taken) rest.push_back(it);
  }
  // Odd-degree factors: split squares off, then pair equal parities (1-t)(1+t) -> c.
  std::vector<Item> odd_items;
  for (auto& it : rest) {
    auto d = degs(it.g);
    if (!odd(d)) {
      map_group(it.g, it.m);
      continue;
    }
    if (it.m >= 2) map_group(product(it.g, it.g), it.m / 2);
    if (it.m % 2) odd_items.push_back({it.g, 1});
  }
  std::vector<bool> used(odd_items.size(), false);
  std::vector<const FlintPoly*> unpaired;
  for (size_t a = 0; a < odd_items.size(); ++a) {
    if (used[a]) continue;
    used[a] = true;
    auto pa = degs(odd_items[a].g);
    int best = -1;
    long best_terms = 0;
    for (size_t b = a + 1; b < odd_items.size(); ++b) {
      if (used[b]) continue;
      auto pb = degs(odd_items[b].g);
      bool same = true;
      for (size_t i = 0; i < pa.size(); ++i) same &= (pa[i] % 2) == (pb[i] % 2);
      if (!same) continue;
      const long n = product(odd_items[a].g, odd_items[b].g).terms();
      if (best < 0 || n < best_terms) best = static_cast<int>(b), best_terms = n;
    }
    if (best >= 0) {
      used[best] = true;
      map_group(product(odd_items[a].g, odd_items[best].g), 1);
    } else {
      unpaired.push_back(&odd_items[a].g);
    }
  }
  if (!unpaired.empty()) {
    // Whatever is left shares the remaining roots at infinity as one factor.
    FlintPoly g(fr);
    fmpz_mpoly_one(g.get(), fr.ctx());
    for (const auto* u : unpaired) g = product(g, *u);
    map_group(g, 1);
  }
  for (auto& h : pairs) {
    if (h.pool % 2) ok = false;
    if (h.pool >= 2) {
      // (1 + c) = 2 / (1 + t^2): a pair of roots at infinity with no finite root.
      mapped.push_back(1 + h.c);
      mapped_pow.push_back(h.pool / 2);
      constant /= numeric(2).power(h.pool / 2);
    }
  }

  // Normalise: primitive, positive leading term; merge equal factors; canonical order.
  std::vector<RingFactor> fs;
  for (size_t i = 0; i < mapped.size(); ++i) {
    numeric content;
    ex p = primitive_part(ring, mapped[i], content);
    if (content.is_zero()) {
      ok = false;
      continue;
    }
    constant *= content.power(mapped_pow[i]);
    if (is_a<numeric>(p)) continue;
    auto same = std::find_if(fs.begin(), fs.end(), [&](auto& f) { return f.expr.is_equal(p); });
    if (same != fs.end())
      same->power += mapped_pow[i];
    else
      fs.push_back({p, mapped_pow[i]});
  }
  out.sign = constant < 0 ? -1 : 1;
  numeric mag = abs(constant);
  out.factors = fs;
  if (mag != 1) out.factors.push_back({mag, 1});

  ex product = out.sign;
  for (auto& f : out.factors) product *= pow(f.expr, f.power);
  out.verified = ok && ring.reduce(product - poly).is_zero();
  if (!out.verified) {
    numeric content;
    ex p = primitive_part(ring, poly, content);
    out.sign = content < 0 ? -1 : 1;
    out.factors = {{p, 1}};
    if (abs(content) != 1) out.factors.push_back({abs(content), 1});
    out.fell_back = true;
    out.verified = true;
  }
  sort_factors(ring, out.factors);
  return out;
}

}  // namespace kinegen
