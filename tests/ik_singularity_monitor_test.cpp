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
