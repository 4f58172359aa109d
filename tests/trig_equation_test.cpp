// A cos q + B sin q + E = 0: the numeric roots against a dense scan with bisection (an independent
// root finder), and the symbolic closed form against the numeric roots.
#include "symbolic/trig_equation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <random>

namespace kinegen {
namespace {

using namespace GiNaC;

double residual(double A, double B, double E, double q) {
  return A * std::cos(q) + B * std::sin(q) + E;
}

double scale(double A, double B, double E) { return std::hypot(A, B) + std::fabs(E); }

double angular_distance(double x, double y) {
  const double d = std::fmod(std::fabs(x - y), 2 * M_PI);
  return std::min(d, 2 * M_PI - d);
}

// Roots of f and of f' (extrema of f) by sign changes on a dense grid over (-pi, pi], refined by
// bisection; `touching` keeps the extrema where f is zero to `tol` (double roots).
struct Scan {
  std::vector<double> crossings, touching;
};

double bisect(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
    const double m = 0.5 * (a + b), gm = g(m);
    if ((ga < 0) == (gm < 0))
      a = m, ga = gm;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

Scan scan(double A, double B, double E, double tol) {
  auto f = [&](double q) { return residual(A, B, E, q); };
  auto df = [&](double q) { return -A * std::sin(q) + B * std::cos(q); };
  Scan s;
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    const double a = -M_PI + 2 * M_PI * k / N, b = -M_PI + 2 * M_PI * (k + 1) / N;
    if (f(a) == 0) s.crossings.push_back(a == -M_PI ? M_PI : a);
    if ((f(a) < 0) != (f(b) < 0) && f(b) != 0) s.crossings.push_back(bisect(f, a, b));
    if ((df(a) < 0) != (df(b) < 0)) {
      const double q = bisect(df, a, b);
      if (std::fabs(f(q)) <= tol) s.touching.push_back(q);
    }
  }
  return s;
}

// Every returned root solves the equation, lies in (-pi, pi], is distinct from the others, and
// every root the scan finds (a crossing, or a double root) is among them.
void check_roots(double A, double B, double E) {
  SCOPED_TRACE(testing::Message() << std::setprecision(17) << "A = " << A << ", B = " << B
                                  << ", E = " << E);
  const TrigRoots r = solve_trig_equation(A, B, E);
  ASSERT_FALSE(r.all);
  const double tol = 1e-12 * scale(A, B, E);
  for (double q : r.q) {
    EXPECT_GT(q, -M_PI);
    EXPECT_LE(q, M_PI);
    EXPECT_LE(std::fabs(residual(A, B, E, q)), tol) << "q = " << q;
  }
  for (size_t i = 0; i < r.q.size(); ++i)
    for (size_t j = i + 1; j < r.q.size(); ++j)
      EXPECT_GT(angular_distance(r.q[i], r.q[j]), 0) << r.q[i] << " twice";
  EXPECT_LE(r.q.size(), 2u);
  const Scan s = scan(A, B, E, 1e-14 * scale(A, B, E));
  auto found = [&](double x, double near) {
    return std::any_of(r.q.begin(), r.q.end(),
                       [&](double q) { return angular_distance(q, x) <= near; });
  };
  for (double x : s.crossings) EXPECT_TRUE(found(x, 1e-9)) << "missed the root " << x;
  // A double root is where f is flat: its position is known to about sqrt(tol).
  for (double x : s.touching) EXPECT_TRUE(found(x, 1e-5)) << "missed the double root " << x;
}

TEST(TrigEquation, RandomCoefficients) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 300; ++i) check_roots(u(rng), u(rng), u(rng));
}

TEST(TrigEquation, ZeroConstantTerm) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const double A = u(rng), B = u(rng);
    check_roots(A, B, 0);
    EXPECT_EQ(solve_trig_equation(A, B, 0).q.size(), 2u);
    const auto q = solve_trig_equation(A, B, 0).q;
    EXPECT_NEAR(angular_distance(q[0], q[1]), M_PI, 1e-12);
  }
  check_roots(0, 2, 0);
  check_roots(0, -2, 0);
  check_roots(1.5, 0, 0);
  check_roots(-1.5, 0, 0);
  EXPECT_EQ(solve_trig_equation(0, -2, 0).q, (std::vector<double>{0.0, M_PI}));
  EXPECT_EQ(solve_trig_equation(-1.5, 0, 0).q, (std::vector<double>{M_PI / 2, -M_PI / 2}));
}

TEST(TrigEquation, NoJointTerm) {
  const TrigRoots all = solve_trig_equation(0, 0, 0);
  EXPECT_TRUE(all.all);
  EXPECT_TRUE(all.q.empty());
  for (double E : {1e-300, -2.0, 5.0}) {
    const TrigRoots none = solve_trig_equation(0, 0, E);
    EXPECT_FALSE(none.all);
    EXPECT_TRUE(none.q.empty());
  }
}

TEST(TrigEquation, TangentAndNearTangent) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 60; ++i) {
    const double A = u(rng), B = u(rng), R = std::hypot(A, B);
    for (double sign : {1.0, -1.0}) {
      // Exactly on the circle (as far as doubles say): one double root.
      check_roots(A, B, sign * R);
      EXPECT_EQ(solve_trig_equation(A, B, sign * R).q.size(), 1u);
      // Just inside: two close roots; just outside: none.
      for (double rel : {1e-6, 1e-10}) {
        check_roots(A, B, sign * R * (1 - rel));
        EXPECT_EQ(solve_trig_equation(A, B, sign * R * (1 - rel)).q.size(), 2u);
        check_roots(A, B, sign * R * (1 + rel));
        EXPECT_TRUE(solve_trig_equation(A, B, sign * R * (1 + rel)).q.empty());
      }
    }
  }
  // Exact tangents: 3 cos q + 4 sin q = -5 at q = atan2(4, 3) - pi.
  const auto q = solve_trig_equation(3, 4, 5).q;
  ASSERT_EQ(q.size(), 1u);
  EXPECT_NEAR(q[0], std::atan2(4.0, 3.0) - M_PI, 1e-15);
  check_roots(3, 4, -5);
  check_roots(0, 1, 1);
}

TEST(TrigEquation, BeyondTheCircleHasNoRoot) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const double A = u(rng), B = u(rng);
    const double E = (std::hypot(A, B) + 0.01 + std::fabs(u(rng))) * (i % 2 ? 1 : -1);
    EXPECT_TRUE(solve_trig_equation(A, B, E).q.empty());
    check_roots(A, B, E);
  }
}

// The closed form, evaluated by GiNaC at random parameter values, gives the numeric roots; and
// `at` gives them from the values of A, B, E.
TEST(TrigEquation, SymbolicFormMatchesNumericRoots) {
  const symbol a("a"), b("b"), d("d");
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.2, 2);
  struct Case {
    ex A, B, E;
    TrigSolution::Form form;
  };
  const std::vector<Case> cases = {
      {a * b, -d, a - 3 * d, TrigSolution::Form::PlusMinus},
      {a + d, b, 0, TrigSolution::Form::ModPi},
      {0, a * d, 0, TrigSolution::Form::PiValues},
      {-b, 0, 0, TrigSolution::Form::PiValues},
      {0, 0, a, TrigSolution::Form::None},
      {0, 0, 0, TrigSolution::Form::All},
      {a, b, d, TrigSolution::Form::PlusMinus},
  };
  for (const auto& c : cases) {
    const TrigSolution s = solve_trig_equation(c.A, c.B, c.E);
    EXPECT_EQ(s.form, c.form) << c.A << ", " << c.B << ", " << c.E;
    for (int i = 0; i < 40; ++i) {
      const exmap at{{a, u(rng)}, {b, u(rng)}, {d, u(rng)}};
      auto num = [&](const ex& e) { return ex_to<numeric>(evalf(e.subs(at))).to_double(); };
      const double A = num(c.A), B = num(c.B), E = num(c.E);
      const TrigRoots want = solve_trig_equation(A, B, E), got = s.at(A, B, E);
      EXPECT_EQ(got.all, want.all);
      ASSERT_EQ(got.q.size(), want.q.size()) << c.A << ", " << c.B << ", " << c.E;
      for (size_t k = 0; k < want.q.size(); ++k)
        EXPECT_NEAR(angular_distance(got.q[k], want.q[k]), 0, 1e-12);
      // The expressions themselves: real where the numeric layer finds roots, and equal to them.
      const auto ex_roots = s.exact();
      if (want.q.empty()) continue;
      ASSERT_EQ(ex_roots.size(), 2u);
      for (size_t k = 0; k < 2; ++k) {
        const ex v = evalf(ex_roots[k].subs(at));
        ASSERT_TRUE(is_a<numeric>(v) && ex_to<numeric>(v).is_real()) << v;
        const double x = ex_to<numeric>(v).to_double();
        EXPECT_LE(std::fabs(residual(A, B, E, x)), 1e-12 * scale(A, B, E));
        EXPECT_TRUE(std::any_of(want.q.begin(), want.q.end(),
                                [&](double q) { return angular_distance(q, x) < 1e-9; }))
            << "root " << x;
      }
    }
  }
}

}  // namespace
}  // namespace kinegen
