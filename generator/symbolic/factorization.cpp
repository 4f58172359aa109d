#include "symbolic/factorization.hpp"

#include <flint/fmpz_vec.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "symbolic/budget.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/flint_poly.hpp"
#include "symbolic/half_angle.hpp"
#include "symbolic/irreducible.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

struct HalfAnglePair {
  symbol c, s, t;
  int D = 0;     // degree of the input in (c, s)
  int pool = 0;  // roots at t = infinity (q = pi) not seen by the t-polynomial
};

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

namespace {

// poly as one factor: sign * |content| * primitive part.
RingFactorization whole(const Ring& ring, const ex& poly) {
  RingFactorization out;
  numeric content;
  ex p = primitive_part(ring, poly, content);
  out.sign = content < 0 ? -1 : 1;
  out.factors = {{p, 1}};
  if (abs(content) != 1) out.factors.push_back({abs(content), 1});
  out.verified = true;
  sort_factors(ring, out.factors);
  return out;
}

}  // namespace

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

  // The factoring cannot be interrupted: check its input first.
  budget_check_terms("factoring", static_cast<size_t>(p.terms()));
  // Below a few hundred terms FLINT is as fast as the proof; above, the proof saves seconds.
  std::optional<FlintFactorization> proved;
  if (p.terms() >= 256) proved = factor_if_irreducible(p);
  // Irreducible with no roots at infinity: mapped back, the one factor is poly up to a constant
  // (1 + c, whose image is a constant, would have left a root at infinity).
  if (proved && std::all_of(pairs.begin(), pairs.end(), [](auto& h) { return h.pool == 0; })) {
    budget_check("factoring");
    return whole(ring, poly);
  }
  numeric constant = 1;
  std::vector<Item> items;
  // The factoring ring: the half-angle polynomial's variables sorted by name. FLINT's order of
  // factors follows only the input in that ring, never memory layout.
  const FlintRing fr(symbols_of(p));
  {
    FlintFactorization fac = proved ? std::move(*proved) : factor(in_ring(p, fr));
    constant = fac.constant / denominator;
    // The proof's factor is in p's ring, FLINT's already in fr.
    for (auto& f : fac.factors)
      items.push_back({proved ? in_ring(f.poly, fr) : std::move(f.poly), f.power});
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
    out = whole(ring, poly);
    out.fell_back = true;
  }
  sort_factors(ring, out.factors);
  return out;
}

}  // namespace kinegen
