// Published determinants (the issue's list; each was also checked numerically against an
// independent DH implementation when the specs were written) are reproduced exactly, factor by
// factor, up to sign and order.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "analysis/analysis.hpp"
#include "spec/spec_parser.hpp"
#include "support/analyze_spec.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"
#include "symbolic/factorization.hpp"
#include "symbolic/flint_poly.hpp"
#include "symbolic/irreducible.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/ring_divisor.hpp"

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

// The Jacobian and det J are computed over FLINT (symbolic/flint_form); the GiNaC chain algorithm
// and GiNaC's own matrix determinant must give the same polynomials exactly, on every robot and
// on arms with unusual constants (45 and 150 degree twists, a 1e-7 rad twist, named lengths).
TEST(FlintForm, JacobianAndDeterminantEqualGinacs) {
  std::vector<RobotSpec> specs;
  for (const auto& name : robot_names()) specs.push_back(parse_robot_spec_file(robot_path(name)));
  specs.push_back(parse_robot_spec_text(R"(name: odd
convention: standard
parameters: {a1: 0.3, d2: 0.2, a3: 0.25, d4: 0.4}
joints:
  - {type: revolute, a: a1, alpha: 45deg, d: 0.1, theta: 0}
  - {type: revolute, a: 0.2, alpha: 150deg, d: d2, theta: 0}
  - {type: prismatic, a: a3, alpha: 1e-7, d: 0.3, theta: 30deg}
  - {type: revolute, a: 0, alpha: 0.7, d: d4, theta: 0}
  - {type: revolute, a: 0.1, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: 0.05, theta: 0}
)",
                                        "odd.yaml"));
  for (const auto& spec : specs) {
    SCOPED_TRACE(spec.name);
    const Analysis a = analyze(spec, {true});
    const Ring& ring = *a.ring;
    const SymMatrix ginac =
        jacobian_about(ring, a.chain, poses_relative_to(ring, a.chain, 0), a.chain.tool_pose());
    for (size_t r = 0; r < 6; ++r)
      for (size_t c = 0; c < ginac[r].size(); ++c)
        EXPECT_TRUE(ring.reduce(a.jacobian[r][c] - ginac[r][c]).is_zero()) << r << "," << c;
    if (!a.square) continue;
    const size_t n = a.det_frame.J.size();
    matrix m(n, n);
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < n; ++c) m(r, c) = a.det_frame.J[r][c];
    const ex det = ring.reduce(m.determinant(determinant_algo::laplace));
    int inversions = 0;  // det J of the task rows in the spec's order: the permutation's sign
    const auto& rows = spec.task_rows;
    for (size_t i = 0; i < rows.size(); ++i)
      for (size_t j = i + 1; j < rows.size(); ++j) inversions += rows[i] > rows[j];
    const int sign = rows.size() == 6 && inversions % 2 ? -1 : 1;
    EXPECT_TRUE(ring.reduce(a.det - sign * det).is_zero());
  }
}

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

// The irreducibility proof by specialisation (symbolic/irreducible) against FLINT's factoring:
// it must never call a reducible polynomial irreducible, and must find the proof for most
// irreducible ones (random polynomials are irreducible with high probability).
TEST(FlintPoly, IrreducibilityProofAgreesWithFactoring) {
  RandomPolys R(14);
  const FlintRing ring(R.vars);
  int proved = 0, irreducible = 0, reducible = 0;
  for (int k = 0; k < 150; ++k) {
    numeric den;
    // Integer coefficients; every third input a product (one of them with a squared factor or a
    // factor free of x, the cases the content argument must catch).
    ex input = from_flint(to_flint(ring, R.poly(2 + R.pick(12), 1 + R.pick(3)), den));
    if (k % 3 == 1)
      input = expand(input * from_flint(to_flint(ring, R.poly(1 + R.pick(4), 2), den)));
    if (k % 3 == 2 && k % 2) input = expand(input * pow(R.vars[1] * R.vars[2] + 3, 2));
    if (k % 3 == 2 && !(k % 2)) input = expand(input * (R.vars[3] - 5));
    if (is_a<numeric>(input)) continue;
    const FlintPoly p = to_flint(ring, input, den);
    const FlintFactorization fac = factor(p);  // FLINT's own answer (these are small: no proof)
    int count = 0;
    for (const auto& f : fac.factors) count += f.power;
    const auto proof = factor_if_irreducible(p);
    (count == 1 ? irreducible : reducible) += 1;
    if (!proof) continue;
    ++proved;
    EXPECT_EQ(count, 1) << "called irreducible: " << input;
    ASSERT_EQ(proof->factors.size(), 1u);
    EXPECT_TRUE(expand(proof->constant * from_flint(proof->factors[0].poly) - input).is_zero());
  }
  SCOPED_TRACE(testing::Message() << proved << " proved of " << irreducible << " irreducible, "
                                  << reducible << " reducible");
  EXPECT_GT(reducible, 40);
  EXPECT_GT(irreducible, 30);
  EXPECT_GE(proved, irreducible * 8 / 10);  // the proof is found for most irreducible inputs
  // Coprimality: a shared factor is never missed; random pairs are coprime.
  numeric d;
  const ex a = R.poly(6, 2), b = R.poly(5, 2), h = R.vars[0] * R.vars[1] - R.vars[2] + 2;
  EXPECT_FALSE(proved_coprime(to_flint(ring, expand(a * h), d), to_flint(ring, expand(b * h), d)));
  EXPECT_TRUE(proved_coprime(to_flint(ring, a, d), to_flint(ring, b, d)));
}

// Exact divisibility in the ring (what the rank-drop search of arms with 8 and more joints uses
// instead of factoring every minor), against the factorisations: every factor of det J divides
// it exactly to its power, and the ring's traps (s divides 1 - c^2 twice over but not 1 - c,
// although 2t divides its half-angle image 2t^2). On every robot and on seeded random arms (odd
// twists such as 30 and 150 degrees, twists as parameters).
// False where the arm has no determinant to check.
bool expect_multiplicities_of_factorisation(const RobotSpec& spec) {
  Analysis a = analyze(spec, {true});
  if (!a.square || a.identically_singular) return false;
  const Ring& ring = *a.ring;
  std::vector<RingFactor> fs;
  for (const auto& f : a.factorization.factors)
    if (!ring.is_number(f.expr)) fs.push_back(f);
  for (size_t i = 0; i < fs.size(); ++i) {
    SCOPED_TRACE(to_string(fs[i].expr));
    EXPECT_EQ(multiplicity_in_ring(ring, fs[i].expr, a.det, fs[i].power + 2), fs[i].power);
    EXPECT_EQ(multiplicity_in_ring(ring, fs[i].expr, a.det, 1), 1);
    // The det with this factor taken out once, and its square.
    ex rest = a.factorization.sign;
    for (size_t j = 0; j < fs.size(); ++j) rest *= pow(fs[j].expr, fs[j].power - (i == j ? 1 : 0));
    EXPECT_EQ(multiplicity_in_ring(ring, fs[i].expr, rest, 9), fs[i].power - 1);
    EXPECT_EQ(multiplicity_in_ring(ring, fs[i].expr, ring.reduce(rest * rest), 9),
              2 * (fs[i].power - 1));
  }
  const auto& j = ring.joints();
  for (size_t k = 0; k < j.size(); ++k) {
    if (j[k].type != JointType::Revolute) continue;
    const ex c = j[k].c, s = j[k].s;
    EXPECT_EQ(multiplicity_in_ring(ring, s, 1 - c, 3), 0);
    EXPECT_EQ(multiplicity_in_ring(ring, s, 1 - c * c, 3), 2);
    EXPECT_EQ(multiplicity_in_ring(ring, 1 + c, 1 - c * c, 3), 1);
    EXPECT_EQ(multiplicity_in_ring(ring, 1 - c, s * s * s, 3), 1);
    EXPECT_EQ(multiplicity_in_ring(ring, c, s, 3), 0);
  }
  return true;
}

class RingMultiplicity : public ::testing::TestWithParam<std::string> {};

TEST_P(RingMultiplicity, EqualsThePowersOfTheFactorisation) {
  if (!expect_multiplicities_of_factorisation(parse_robot_spec_file(robot_path(GetParam()))))
    GTEST_SKIP() << "no determinant";
}

INSTANTIATE_TEST_SUITE_P(Robots, RingMultiplicity, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

TEST(RingMultiplicity, RandomArmsEqualThePowersOfTheFactorisation) {
  int checked = 0;
  for (uint64_t seed = 1; seed <= 28; ++seed) {
    const std::string text = seed % 3 == 0   ? random_angle_param_arm_spec(seed)
                             : seed % 3 == 1 ? random_arm_spec(seed, true)
                                             : random_arm_spec(seed);
    SCOPED_TRACE("the arm:\n" + text);
    checked += expect_multiplicities_of_factorisation(parse_robot_spec_text(text, "random.yaml"));
  }
  EXPECT_GE(checked, 12);
}

}  // namespace
}  // namespace kinegen::test
