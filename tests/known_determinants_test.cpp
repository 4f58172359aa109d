// Published determinants (the list; each was also checked numerically against an
// independent DH implementation when the specs were written) are reproduced exactly, factor by
// factor, up to sign and order.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "analysis/analysis.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"
#include "symbolic/flint_poly.hpp"

namespace kinegen::test {
namespace {

using namespace GiNaC;

// c23 -> cos(q2 + q3) in the ring's c/s symbols, by the angle-addition formulas.
symtab table_for(const Ring& ring) {
  symtab t;
  for (const auto& [s, v] : ring.parameters()) t[s.get_name()] = s;
  const auto& js = ring.joints();
  for (size_t i = 0; i < js.size(); ++i)
    if (js[i].type == JointType::Prismatic) t[js[i].name] = js[i].q;
  std::function<void(std::string, ex, ex, size_t)> sums = [&](std::string idx, ex c, ex s,
                                                              size_t next) {
    if (!idx.empty()) {
      t["c" + idx] = expand(c);
      t["s" + idx] = expand(s);
    }
    for (size_t j = next; j < js.size() && j < 9; ++j) {
      if (js[j].type != JointType::Revolute) continue;
      ex cj = js[j].c, sj = js[j].s;
      if (idx.empty())
        sums(std::to_string(j + 1), cj, sj, j + 1);
      else
        sums(idx + std::to_string(j + 1), c * cj - s * sj, s * cj + c * sj, j + 1);
    }
  };
  sums("", 1, 0, 0);
  return t;
}

struct Known {
  std::string robot;
  std::vector<std::string> factors;
};

class KnownDeterminant : public ::testing::TestWithParam<Known> {};

TEST_P(KnownDeterminant, FactorsMatch) {
  const Known& k = GetParam();
  Analysis a = analyze(parse_robot_spec_file(robot_path(k.robot)), {true});
  ASSERT_TRUE(a.square);
  ASSERT_FALSE(a.identically_singular);
  parser read(table_for(*a.ring), true);
  std::vector<ex> expected;
  ex product = 1;
  for (const auto& f : k.factors) {
    expected.push_back(read(f));
    product *= expected.back();
  }
  const Ring& ring = *a.ring;
  const bool same = ring.reduce(a.det - product).is_zero();
  const bool opposite = ring.reduce(a.det + product).is_zero();
  EXPECT_TRUE(same || opposite) << "det J differs from the published form";

  // Factor by factor (powers expanded), up to sign.
  std::vector<ex> got;
  for (const auto& f : a.factorization.factors)
    for (int p = 0; p < f.power; ++p)
      if (!is_a<numeric>(f.expr)) got.push_back(f.expr);
  ASSERT_EQ(got.size(), expected.size()) << "number of factors";
  for (const auto& e : expected) {
    auto it = std::find_if(got.begin(), got.end(), [&](const ex& g) {
      return ring.reduce(g - e).is_zero() || ring.reduce(g + e).is_zero();
    });
    ASSERT_NE(it, got.end()) << "missing factor " << e;
    got.erase(it);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Published, KnownDeterminant,
    ::testing::Values(Known{"stanford", {"q3", "q3", "s2", "s5"}},
                      Known{"puma560", {"a2", "s5", "d4*c3 + a3*s3", "a2*c2 + a3*c23 - d4*s23"}},
                      Known{"ur5", {"a2", "a3", "s3", "s5", "a2*c2 + a3*c23 + d5*s234"}},
                      Known{"rx90", {"D3", "RL4", "c3", "s5", "D3*c2 + RL4*s23"}},
                      Known{"scara", {"L1", "L2", "s2"}}, Known{"planar3r", {"L1", "L2", "s2"}}),
    [](const auto& info) { return info.param.robot; });

// The FLINT boundary (symbolic/flint_poly): random polynomials with rational coefficients, some
// past a machine word, in five symbols (one of them unused, so that the variable list is not the
// support of the polynomial).
struct RandomPolys {
  std::mt19937_64 rng;
  std::vector<symbol> vars{symbol("x"), symbol("y"), symbol("z"), symbol("w"), symbol("unused")};
  explicit RandomPolys(uint64_t seed) : rng(seed) {}
  int pick(int n) { return static_cast<int>(rng() % static_cast<uint64_t>(n)); }
  numeric coeff() {
    numeric c = pick(2001) - 1000;
    if (pick(4) == 0) c *= numeric(10).power(25);  // past 2^64
    if (c.is_zero()) c = 7;
    return c / (1 + pick(pick(2) ? 1 : 12));
  }
  ex poly(int terms, int max_degree) {
    ex p = 0;
    for (int t = 0; t < terms; ++t) {
      ex m = coeff();
      for (int v = 0; v < 4; ++v) m *= pow(vars[v], pick(max_degree + 1));
      p += m;
    }
    return expand(p);
  }
};

// fmpz_mpoly evaluated by FLINT at an integer point: a computation independent of GiNaC's.
numeric flint_value(const FlintPoly& p, const std::vector<long>& at) {
  std::vector<fmpz> vals(at.size());
  std::vector<fmpz*> ptrs;
  for (size_t i = 0; i < at.size(); ++i) {
    fmpz_init_set_si(&vals[i], at[i]);
    ptrs.push_back(&vals[i]);
  }
  fmpz_t r;
  fmpz_init(r);
  fmpz_mpoly_evaluate_all_fmpz(r, p.get(), ptrs.data(), p.ring().ctx());
  char* str = fmpz_get_str(nullptr, 10, r);
  numeric n(str);
  flint_free(str);
  fmpz_clear(r);
  for (auto& v : vals) fmpz_clear(&v);
  return n;
}

TEST(FlintPoly, RoundTripIsExactAndValuesAgree) {
  RandomPolys R(11);
  const FlintRing ring(R.vars);
  for (int k = 0; k < 60; ++k) {
    const ex p = k == 0 ? ex(0) : (k == 1 ? ex(numeric(-3, 4)) : R.poly(1 + R.pick(40), 6));
    numeric den;
    const FlintPoly f = to_flint(ring, p, den);
    EXPECT_GT(den, 0);
    EXPECT_TRUE(expand(from_flint(f) - den * p).is_zero()) << p;
    std::vector<long> at;
    exmap point;
    for (int v = 0; v < 5; ++v) {
      at.push_back(R.pick(19) - 9);
      point[R.vars[v]] = at.back();
    }
    EXPECT_EQ(flint_value(f, at), ex_to<numeric>(expand(den * p.subs(point)))) << p;
  }
  numeric den;
  EXPECT_THROW(to_flint(ring, R.vars[0] * symbol("other"), den), std::invalid_argument);
  EXPECT_THROW(to_flint(ring, pow(R.vars[0], -1), den), std::invalid_argument);
}

TEST(FlintPoly, FactorProductIsTheInputExactly) {
  RandomPolys R(12);
  const FlintRing ring(R.vars);
  for (int k = 0; k < 25; ++k) {
    // A product of random factors, one of them squared: FLINT must find at least as many
    // irreducible factors (counted with power) as were multiplied.
    const int n = 1 + R.pick(3);
    ex input = R.coeff();
    int made = 0;
    for (int i = 0; i < n; ++i) {
      ex g = R.poly(1 + R.pick(6), 3);
      if (is_a<numeric>(g)) continue;
      const int power = i == 0 ? 2 : 1;
      input *= pow(g, power);
      made += power;
    }
    input = expand(input);
    numeric den;
    const FlintFactorization fac = factor(to_flint(ring, input, den));
    ex product = fac.constant / den;
    int found = 0;
    for (const auto& f : fac.factors) {
      EXPECT_FALSE(f.poly.is_constant());
      product *= pow(from_flint(f.poly), f.power);
      found += f.power;
    }
    EXPECT_TRUE(expand(product - input).is_zero()) << input;
    EXPECT_GE(found, made) << input;
  }
}

TEST(FlintPoly, GcdAndDivisibility) {
  RandomPolys R(13);
  const FlintRing ring(R.vars);
  for (int k = 0; k < 20; ++k) {
    // Integer coefficients (divisibility is over Z): the rational ones times their denominator.
    numeric d1, d2, d3;
    auto integral = [&] { return from_flint(to_flint(ring, R.poly(2 + R.pick(5), 3), d1)); };
    const ex a = integral(), b = integral(), c = integral();
    const FlintPoly ab = to_flint(ring, a * b, d1), ac = to_flint(ring, a * c, d2);
    const FlintPoly fa = to_flint(ring, a, d3);
    const FlintPoly g = gcd(ab, ac);
    // a divides the gcd, and the gcd divides both products.
    EXPECT_TRUE(divides(g, fa).has_value()) << a;
    EXPECT_TRUE(divides(ab, g).has_value());
    EXPECT_TRUE(divides(ac, g).has_value());
    const auto q = divides(ab, fa);
    ASSERT_TRUE(q.has_value());
    EXPECT_TRUE(expand(from_flint(*q) * from_flint(fa) - from_flint(ab)).is_zero());
  }
  numeric d;
  const ex x = R.vars[0], y = R.vars[1];
  EXPECT_FALSE(divides(to_flint(ring, x * y + 1, d), to_flint(ring, x, d)).has_value());
  EXPECT_FALSE(divides(to_flint(ring, x * x + y * y, d), to_flint(ring, x + y, d)).has_value());
  EXPECT_THROW(divides(to_flint(ring, R.vars[0], d), FlintPoly(ring)), std::invalid_argument);
}

}  // namespace
}  // namespace kinegen::test
