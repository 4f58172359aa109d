#include "symbolic/half_angle.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace kinegen {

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

}  // namespace kinegen
