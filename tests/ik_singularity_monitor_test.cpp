// The distance-to-singularity monitor (kinegen/runtime/singularity_monitor.hpp) and the sigma_min
// it and the solvers rely on (kinegen/runtime/dls.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <kinegen/runtime/dls.hpp>
#include <kinegen/runtime/singularity_monitor.hpp>
#include <random>
#include <string_view>
#include <vector>

#include "ik_robots.hpp"

namespace {

namespace rt = kinegen::runtime;
using namespace kinegen::test::ik;

template <class R>
rt::TaskJacobian task_jacobian(const std::vector<double>& q) {
  double j[6 * rt::kMaxDof];
  R{}.jacobian(q.data(), j);
  return rt::select_rows(j, R::dof, R::task_rows());
}

template <class R>
void expect_normalised(int samples) {
  const rt::SingularityMonitor<R> monitor;
  std::mt19937_64 rng(17);
  const rt::JointLimits ranges = rt::sampling_ranges(R::table(), R::limits());
  for (int k = 0; k < samples; ++k) {
    const std::vector<double> q = rt::random_configuration(R::table(), rng, ranges);
    double raw[R::num_singular_factors], normalised[R::num_singular_factors];
    R{}.singular_factors(q.data(), raw);
    monitor.normalised_factors(q.data(), normalised);
    for (int i = 0; i < R::num_singular_factors; ++i) {
      EXPECT_DOUBLE_EQ(normalised[i], raw[i] / monitor.scale(i));
      // The scale is the largest |f| seen on other samples: new samples stay about within it.
      EXPECT_LE(std::abs(normalised[i]), 1.05) << R::name << " factor " << i;
    }
    const rt::SingularityReading reading = monitor.read(q.data());
    EXPECT_GE(reading.nearest_factor, 0);
    EXPECT_EQ(reading.nearest_name, R::singular_factor_name(reading.nearest_factor));
    EXPECT_DOUBLE_EQ(reading.nearest_distance, std::abs(normalised[reading.nearest_factor]));
  }
}

TEST(SingularityMonitor, FactorsAreNormalisedToAboutOne) {
  expect_normalised<Ur5>(2000);
  expect_normalised<Puma560>(2000);
  expect_normalised<Rx90>(2000);
  expect_normalised<Stanford>(2000);
  expect_normalised<Planar3r>(2000);
  expect_normalised<Scara>(2000);
}

TEST(SingularityMonitor, ScalesAreLinkLengthScales) {
  const rt::SingularityMonitor<Ur5> m;
  const kinegen::robots::ur5::Params p;
  // Parameter factors normalise to exactly +-1: never mistaken for a nearby singularity.
  EXPECT_DOUBLE_EQ(m.scale(0), std::abs(p.a2));
  EXPECT_DOUBLE_EQ(m.scale(1), std::abs(p.a3));
  EXPECT_NEAR(m.scale(2), 1.0, 1e-3);  // s3
  EXPECT_NEAR(m.scale(3), 1.0, 1e-3);  // s5
  // a2*c2 + a3*c23 + d5*s234: at most |a2| + |a3| + d5, and close to it.
  const double reach = std::abs(p.a2) + std::abs(p.a3) + p.d5;
  EXPECT_LE(m.scale(4), reach);
  EXPECT_GT(m.scale(4), 0.95 * reach);
}

TEST(SingularityMonitor, NamesEachUr5Singularity) {
  const rt::SingularityMonitor<Ur5> m;
  // Wrist: q5 = 0.
  std::vector<double> q{0.3, -1.0, 1.2, -0.5, 0.0, 0.4};
  rt::SingularityReading r = m.read(q.data());
  EXPECT_EQ(r.nearest_factor, 3);
  EXPECT_EQ(r.nearest_name, "s5");
  EXPECT_LT(r.nearest_distance, 1e-15);
  EXPECT_LT(r.sigma_min, 1e-7);
  // Elbow: q3 = 0.
  q = {0.3, -1.0, 0.0, -0.5, 1.0, 0.4};
  r = m.read(q.data());
  EXPECT_EQ(r.nearest_name, "s3");
  EXPECT_LT(r.sigma_min, 1e-7);
  // Shoulder: a2*c2 + a3*c23 + d5*s234 = 0, by bisection on q2 with q3, q4 fixed.
  const kinegen::robots::ur5::Params p;
  const auto shoulder = [&](double q2) {
    return p.a2 * std::cos(q2) + p.a3 * std::cos(q2 + 1.0) + p.d5 * std::sin(q2 + 1.0 + 0.3);
  };
  double lo = 0.0, hi = 3.0;
  ASSERT_LT(shoulder(lo) * shoulder(hi), 0.0);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (shoulder(lo) * shoulder(mid) <= 0.0 ? hi : lo) = mid;
  }
  q = {0.3, lo, 1.0, 0.3, 1.0, 0.4};
  r = m.read(q.data());
  EXPECT_EQ(r.nearest_name, "a2*c2 + a3*c23 + d5*s234");
  EXPECT_LT(r.nearest_distance, 1e-12);
  EXPECT_LT(r.sigma_min, 1e-7);
  // Far from all of them.
  q = {0.3, -1.0, 1.2, -0.5, 1.3, 0.4};
  r = m.read(q.data());
  EXPECT_GT(r.nearest_distance, 0.3);
  EXPECT_GT(r.sigma_min, 0.05);
}

TEST(SingularityMonitor, SigmaMinAgreesWithSvd) {
  std::mt19937_64 rng(23);
  const rt::JointLimits ranges = rt::sampling_ranges(Iiwa7::table(), Iiwa7::limits());
  const rt::SingularityMonitor<Iiwa7> iiwa;
  for (int k = 0; k < 500; ++k) {
    std::vector<double> q = rt::random_configuration(Iiwa7::table(), rng, ranges);
    if (k % 5 == 0) q[3] = 0.0;  // stretched elbow: singular
    const rt::TaskJacobian j = task_jacobian<Iiwa7>(q);
    const double svd = Eigen::JacobiSVD<rt::TaskJacobian>(j).singularValues().minCoeff();
    EXPECT_NEAR(rt::sigma_min(j), svd, 1e-7);
    const rt::SingularityReading r = iiwa.read(q.data());
    EXPECT_NEAR(r.sigma_min, svd, 1e-7);
    EXPECT_EQ(r.nearest_factor, -1);  // iiwa7's task is not square: no factors

    // The warm-started inverse iteration the solvers use: a Rayleigh quotient, so never below
    // sigma_min, and converged within 3 steps from a cold start wherever sigma_min is well below
    // the next singular value, which is the case that matters for damping.
    const auto values = Eigen::JacobiSVD<rt::TaskJacobian>(j).singularValues();
    const double second = values(values.size() - 2);
    rt::DampedLeastSquares dls;
    dls.compute(j);
    const double estimate = dls.sigma_min_estimate(3);
    EXPECT_GE(estimate, svd - 1e-9);
    EXPECT_LE(estimate, values(0) + 1e-9);
    if (svd < 0.1 * second) {
      EXPECT_NEAR(estimate, svd, 1e-3 * second);
    }
  }
}

TEST(SingularityMonitor, UsesTheRobotsOwnScalesWhenItHasThem) {
  struct ScaledUr5 : Ur5 {
    static double singular_factor_scale(int i) { return i + 1.0; }
  };
  const rt::SingularityMonitor<ScaledUr5> m;
  for (int i = 0; i < ScaledUr5::num_singular_factors; ++i) EXPECT_EQ(m.scale(i), i + 1.0);
}

// Central differences of singular_factors(): the independent gradient the tests below use.
template <class R>
std::vector<double> differenced_gradient(const std::vector<double>& q, int factor) {
  const double h = 1e-6;
  std::vector<double> g(q.size());
  double fp[R::num_singular_factors], fm[R::num_singular_factors];
  for (std::size_t j = 0; j < q.size(); ++j) {
    std::vector<double> a = q, b = q;
    a[j] += h;
    b[j] -= h;
    R{}.singular_factors(a.data(), fp);
    R{}.singular_factors(b.data(), fm);
    g[j] = (fp[factor] - fm[factor]) / (2 * h);
  }
  return g;
}

template <class R>
double factor_value(const std::vector<double>& q, int factor) {
  double f[R::num_singular_factors];
  R{}.singular_factors(q.data(), f);
  return f[factor];
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// The point of {f = 0} nearest to q (locally), by projecting q onto the tangent plane of the set
// at the current estimate until it stops moving: at the fixed point f = 0 and q - x is along
// grad f. Differenced gradients only, nothing of the monitor's.
template <class R>
std::vector<double> nearest_on_set(const std::vector<double>& q, int factor) {
  std::vector<double> x = q;
  for (int it = 0; it < 100; ++it) {
    const std::vector<double> g = differenced_gradient<R>(x, factor);
    std::vector<double> d(q.size());
    for (std::size_t j = 0; j < q.size(); ++j) d[j] = q[j] - x[j];
    const double a = (factor_value<R>(x, factor) + dot(g, d)) / dot(g, g);
    double moved = 0;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double next = q[j] - a * g[j];
      moved = std::max(moved, std::abs(next - x[j]));
      x[j] = next;
    }
    if (moved < 1e-15) break;
  }
  return x;
}

// The first-order distance |f| / |grad f| against the true joint-space distance to the set: from
// a point on the set, step h along a random direction; the ratio of reported to true distance
// tends to 1 as h shrinks (its error is O(h)).
template <class R>
void expect_first_order_distance_converges() {
  const rt::SingularityMonitor<R> monitor;
  std::mt19937_64 rng(23);
  const rt::JointLimits ranges = rt::sampling_ranges(R::table(), R::limits());
  std::normal_distribution<double> normal;
  int checked = 0;
  for (int trial = 0; trial < 1000 && checked < 20; ++trial) {
    const int i = static_cast<int>(rng() % R::num_singular_factors);
    const std::vector<double> start = rt::random_configuration(R::table(), rng, ranges);
    if (dot(differenced_gradient<R>(start, i), differenced_gradient<R>(start, i)) == 0) continue;
    const std::vector<double> on = nearest_on_set<R>(start, i);
    std::vector<double> n = differenced_gradient<R>(on, i), dir(on.size());
    if (!(std::abs(factor_value<R>(on, i)) < 1e-12) || dot(n, n) < 1e-6) continue;
    for (double& x : dir) x = normal(rng);
    const double nn = std::sqrt(dot(n, n)), dn = std::sqrt(dot(dir, dir));
    if (std::abs(dot(dir, n)) / (nn * dn) < 0.3) continue;  // nearly along the set
    double previous = 1;
    for (double h : {1e-2, 1e-3, 1e-4}) {
      std::vector<double> q = on;
      for (std::size_t j = 0; j < q.size(); ++j) q[j] += h * dir[j] / dn;
      const std::vector<double> foot = nearest_on_set<R>(q, i);
      std::vector<double> d(q.size());
      for (std::size_t j = 0; j < q.size(); ++j) d[j] = q[j] - foot[j];
      const double truth = std::sqrt(dot(d, d));
      double reported[R::num_singular_factors];
      monitor.first_order_distances(q.data(), reported);
      const double error = std::abs(reported[i] / truth - 1);
      EXPECT_LE(error, 30 * h) << R::name << " factor " << R::singular_factor_name(i) << " h " << h;
      if (h < 1e-2) {
        EXPECT_LE(error, previous * 0.3 + 1e-7) << "does not shrink with h";
      }
      previous = error;
    }
    const rt::SingularityReading reading = monitor.nearest(on.data());
    EXPECT_LE(reading.first_order_distance, 1e-10);
    ++checked;
  }
  EXPECT_GE(checked, 20) << R::name;
}

TEST(SingularityMonitor, FirstOrderDistanceTendsToTheTrueJointSpaceDistance) {
  expect_first_order_distance_converges<Ur5>();
  expect_first_order_distance_converges<Puma560>();
  expect_first_order_distance_converges<Stanford>();
  expect_first_order_distance_converges<Scara>();
  expect_first_order_distance_converges<Planar3r>();
}

TEST(SingularityMonitor, NearestFirstOrderFactorIsTheSmallestDistance) {
  const rt::SingularityMonitor<Ur5> monitor;
  std::mt19937_64 rng(29);
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> q = rt::random_configuration(Ur5::table(), rng);
    double d[Ur5::num_singular_factors];
    monitor.first_order_distances(q.data(), d);
    const rt::SingularityReading r = monitor.nearest(q.data());
    ASSERT_GE(r.first_order_factor, 0);
    for (double x : d) EXPECT_LE(r.first_order_distance, x);
    EXPECT_EQ(r.first_order_distance, d[r.first_order_factor]);
    // UR5's parameter factors (a2, a3) cannot vanish: infinitely far.
    EXPECT_TRUE(std::isinf(d[0]) && std::isinf(d[1]));
  }
}

TEST(DampedLeastSquares, DampingRampsFromTheThreshold) {
  const rt::DampingOptions o{0.05, 0.1};
  EXPECT_EQ(rt::damping_squared(0.05, o), 0.0);
  EXPECT_EQ(rt::damping_squared(1.0, o), 0.0);
  EXPECT_DOUBLE_EQ(rt::damping_squared(0.0, o), 0.01);
  EXPECT_DOUBLE_EQ(rt::damping_squared(0.025, o), 0.0075);
}

TEST(DampedLeastSquares, SolvesExactlyWhenUndampedAndStaysBoundedAtASingularity) {
  const std::vector<double> q{0.3, -1.0, 1.2, -0.5, 1.3, 0.4};
  const rt::TaskJacobian j = task_jacobian<Ur5>(q);
  rt::TaskVector e(6);
  e << 0.01, -0.02, 0.03, 0.1, -0.05, 0.02;
  rt::DampedLeastSquares dls;
  dls.compute(j);
  const rt::JointVector dq = dls.solve(e, 0.0);
  EXPECT_LT((j * dq - e).norm(), 1e-12);

  // At q5 = 0 the undamped inverse does not exist; the damped one is bounded by |e| / (2 lambda).
  const std::vector<double> qs{0.3, -1.0, 1.2, -0.5, 0.0, 0.4};
  dls.compute(task_jacobian<Ur5>(qs));
  const double lambda = 0.05;
  const rt::JointVector dqs = dls.solve(e, lambda * lambda);
  EXPECT_TRUE(dqs.allFinite());
  EXPECT_LE(dqs.norm(), e.norm() / (2 * lambda) + 1e-12);
  // And with no damping at all it still returns something finite rather than inf or NaN.
  EXPECT_TRUE(dls.solve(e, 0.0).allFinite());
}

}  // namespace
