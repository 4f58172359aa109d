// Numeric IK (kinegen/runtime/ik.hpp) on every committed generated robot: convergence from random
// starts to random reachable targets, joint limits, position-only mode, targets at and near
// singular configurations, unreachable targets, and inputs that must never produce NaN.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <kinegen/runtime/ik.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ik_robots.hpp"

namespace {

namespace rt = kinegen::runtime;
using namespace kinegen::test::ik;

template <class R>
Eigen::Matrix4d fk(const std::vector<double>& q) {
  Eigen::Matrix4d t;
  R{}.forward(q.data(), t.data());
  return t;
}

template <class R>
bool within_limits(const std::vector<double>& q) {
  const rt::JointLimits lim = R::limits();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] < lim[i].first || q[i] > lim[i].second) return false;
  }
  return true;
}

bool all_finite(const rt::IkResult& r) {
  for (double v : r.q) {
    if (!std::isfinite(v)) return false;
  }
  return std::isfinite(r.position_error) && std::isfinite(r.orientation_error) &&
         std::isfinite(r.singularity.sigma_min);
}

struct Tally {
  int trials = 0, converged = 0, singular = 0, not_converged = 0;
  int first_attempt = 0, restarts = 0, max_restarts = 0;
  long iterations = 0;
  double worst_position = 0.0, worst_orientation = 0.0;  // over reached solves
  int outside_limits = 0, non_finite = 0;
  double reached_fraction() const { return double(converged + singular) / trials; }
};

// Targets by FK of random configurations within the limits, starts random within the limits;
// both the same on every run (fixed seed).
template <class R>
Tally run_trials(int trials, const rt::IkOptions& options = {}) {
  const rt::IkSolver<R> ik(R{}, options);
  const rt::JointLimits ranges = rt::sampling_ranges(R::table(), R::limits());
  std::mt19937_64 rng(20260101);
  Tally t;
  for (int k = 0; k < trials; ++k) {
    const std::vector<double> q_target = rt::random_configuration(R::table(), rng, ranges);
    const std::vector<double> q_start = rt::random_configuration(R::table(), rng, ranges);
    const rt::IkResult r = ik.solve(fk<R>(q_target), q_start.data());
    ++t.trials;
    t.iterations += r.iterations;
    t.restarts += r.restarts;
    t.max_restarts = std::max(t.max_restarts, r.restarts);
    if (!all_finite(r)) ++t.non_finite;
    if (!within_limits<R>(r.q)) ++t.outside_limits;
    switch (r.status) {
      case rt::IkStatus::converged:
        ++t.converged;
        break;
      case rt::IkStatus::singular:
        ++t.singular;
        break;
      case rt::IkStatus::not_converged:
        ++t.not_converged;
        break;
    }
    if (r.reached()) {
      if (r.restarts == 0) ++t.first_attempt;
      t.worst_position = std::max(t.worst_position, r.position_error);
      t.worst_orientation = std::max(t.worst_orientation, r.orientation_error);
    }
  }
  std::printf(
      "%s: %d trials, reached %.2f%% (converged %d, singular %d, not converged %d), first "
      "attempt %.2f%%, restarts %d (max %d in one solve), %.1f iterations/solve, worst residual "
      "%.2e m / %.2e rad\n",
      std::string(R::name).c_str(), t.trials, 100.0 * t.reached_fraction(), t.converged, t.singular,
      t.not_converged, 100.0 * t.first_attempt / t.trials, t.restarts, t.max_restarts,
      double(t.iterations) / t.trials, t.worst_position, t.worst_orientation);
  return t;
}

template <class R>
void expect_converges(int trials, double min_reached) {
  const Tally t = run_trials<R>(trials);
  EXPECT_EQ(t.trials, trials);
  EXPECT_GE(t.reached_fraction(), min_reached);
  EXPECT_LT(t.worst_position, 1e-10);
  EXPECT_LT(t.worst_orientation, 1e-10);
  EXPECT_EQ(t.non_finite, 0);
  EXPECT_EQ(t.outside_limits, 0);
  ::testing::Test::RecordProperty("reached_percent", std::to_string(100.0 * t.reached_fraction()));
  ::testing::Test::RecordProperty("restarts", t.restarts);
}

// The figure: >= 99% of 10,000 trials for the 6-DOF arms, residual < 1e-10 m / rad.
constexpr int kTrials = 10000;

TEST(IkConvergence, Ur5) { expect_converges<Ur5>(kTrials, 0.99); }
TEST(IkConvergence, Puma560) { expect_converges<Puma560>(kTrials, 0.99); }
TEST(IkConvergence, Rx90) { expect_converges<Rx90>(kTrials, 0.99); }
TEST(IkConvergence, Stanford) { expect_converges<Stanford>(kTrials, 0.99); }
// Singular everywhere (generic rank 5 and 4): every solution is a singular one, and still reached.
TEST(IkConvergence, SeedRrrrrp) { expect_converges<SeedRrrrrp>(kTrials, 0.99); }
TEST(IkConvergence, SeedRrrrrr) { expect_converges<SeedRrrrrr>(kTrials, 0.99); }
// Redundant, and with joint limits on every joint.
TEST(IkConvergence, Iiwa7) { expect_converges<Iiwa7>(kTrials, 0.99); }
// Planar tasks: the task rows (vx vy wz, vx vy vz wz) are the whole error.
TEST(IkConvergence, Planar3r) { expect_converges<Planar3r>(2000, 0.99); }
TEST(IkConvergence, Scara) { expect_converges<Scara>(2000, 0.99); }

TEST(IkSolver, SeedArmsReportTheirEverywhereSingularity) {
  const rt::IkSolver<SeedRrrrrr> ik;
  const std::vector<double> target{0.3, -0.4, 0.9, 0.2, -1.1, 0.5};
  const std::vector<double> start{0.0, 0.1, 0.5, 0.4, -0.8, 0.2};
  const rt::IkResult r = ik.solve(fk<SeedRrrrrr>(target), start.data());
  EXPECT_EQ(r.status, rt::IkStatus::singular);
  EXPECT_TRUE(r.reached());
  EXPECT_LT(r.singularity.sigma_min, 1e-6);
  EXPECT_EQ(r.singularity.nearest_factor, -1);  // det J == 0 identically: no factor to blame
}

TEST(IkSolver, RestartsAreCountedAndDeterministic) {
  rt::IkOptions one_shot;
  one_shot.max_restarts = 0;
  const Tally without = run_trials<Ur5>(300, one_shot);
  const Tally with = run_trials<Ur5>(300);
  EXPECT_EQ(without.restarts, 0);
  EXPECT_GT(with.restarts, 0);
  EXPECT_GT(with.reached_fraction(), without.reached_fraction());

  const rt::IkSolver<Ur5> ik;
  const std::vector<double> target{0.1, -1.0, 1.2, 0.3, 0.8, -0.4};
  const std::vector<double> start{2.5, 1.0, -2.0, 2.0, -2.5, 3.0};
  const rt::IkResult a = ik.solve(fk<Ur5>(target), start.data());
  const rt::IkResult b = ik.solve(fk<Ur5>(target), start.data());
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.restarts, b.restarts);
}

TEST(IkSolver, PositionOnlyIgnoresOrientation) {
  rt::IkOptions options;
  options.mode = rt::IkMode::position;
  const rt::IkSolver<Ur5> ik(Ur5{}, options);
  EXPECT_EQ(ik.rows(), (std::vector<int>{0, 1, 2}));
  std::mt19937_64 rng(5);
  const rt::JointLimits ranges = rt::sampling_ranges(Ur5::table(), Ur5::limits());
  int reached = 0;
  for (int k = 0; k < 500; ++k) {
    Eigen::Matrix4d target = fk<Ur5>(rt::random_configuration(Ur5::table(), rng, ranges));
    // An orientation no configuration with this position need have: must not matter.
    target.block<3, 3>(0, 0) =
        Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const std::vector<double> start = rt::random_configuration(Ur5::table(), rng, ranges);
    const rt::IkResult r = ik.solve(target, start.data());
    if (!r.reached()) continue;
    ++reached;
    EXPECT_LT(r.position_error, 1e-10);
    EXPECT_EQ(r.orientation_error, 0.0);  // not part of the task
    Eigen::Matrix4d t;
    Ur5{}.forward(r.q.data(), t.data());
    EXPECT_LT((t.block<3, 1>(0, 3) - target.block<3, 1>(0, 3)).norm(), 1e-10);
  }
  EXPECT_GE(reached, 495);
}

TEST(IkSolver, KeepsJointLimitsWhenTheNearestSolutionViolatesThem) {
  // iiwa7 target from a configuration with joints 2 and 4 right at their limits, start from just
  // inside: the unconstrained Newton step would leave the box.
  const rt::JointLimits lim = Iiwa7::limits();
  const std::vector<double> target{0.4, lim[1].second, -0.3, lim[3].first, 0.5, 1.0, -0.2};
  const std::vector<double> start{0.2, lim[1].second - 0.05, 0.0, lim[3].first + 0.05, 0.3, 0.8,
                                  0.0};
  const rt::IkSolver<Iiwa7> ik;
  const rt::IkResult r = ik.solve(fk<Iiwa7>(target), start.data());
  EXPECT_TRUE(r.reached()) << r.position_error << " " << r.orientation_error;
  EXPECT_TRUE(within_limits<Iiwa7>(r.q));

  // Stanford's prismatic joint: the wrist centre is sqrt(d2^2 + d3^2) >= 0.18 m from the base
  // since d3 >= 0.1, so a target that puts it at the base cannot be reached; the best answer keeps
  // d3 within its stroke.
  const std::vector<double> inside{0.3, 0.6, 0.1, 0.2, 0.7, -0.4};
  Eigen::Matrix4d t = fk<Stanford>(inside);
  t.block<3, 1>(0, 3) = kinegen::robots::stanford::Params{}.d6 * t.block<3, 1>(0, 2);
  const rt::IkSolver<Stanford> stanford;
  const rt::IkResult s = stanford.solve(t, inside.data());
  EXPECT_EQ(s.status, rt::IkStatus::not_converged);
  EXPECT_TRUE(within_limits<Stanford>(s.q));
  EXPECT_TRUE(all_finite(s));
}

TEST(IkSolver, TargetAtWristSingularityIsReachedAndReportedWithItsFactor) {
  // UR5 with q5 = 0: joints 4 and 6 aligned, det J = 0 through the factor s5 (index 3).
  const std::vector<double> target{0.4, -1.1, 1.3, -0.6, 0.0, 0.7};
  std::vector<double> start = target;
  for (double& v : start) v += 0.05;
  const rt::IkSolver<Ur5> ik;
  const rt::IkResult r = ik.solve(fk<Ur5>(target), start.data());
  ASSERT_TRUE(all_finite(r));
  EXPECT_EQ(r.status, rt::IkStatus::singular);
  EXPECT_LT(r.position_error, 1e-10);
  EXPECT_LT(r.orientation_error, 1e-10);
  EXPECT_EQ(r.singularity.nearest_factor, 3);
  EXPECT_EQ(r.singularity.nearest_name, "s5");
  EXPECT_LT(r.singularity.nearest_distance, 1e-3);
  EXPECT_LT(r.singularity.sigma_min, ik.options().singular_sigma);
  // Bounded: the damped steps did not fling the joints about (q4 + q6 is what the pose fixes).
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(std::abs(r.q[i] - target[i]), 0.2) << i;
}

TEST(IkSolver, TargetAtElbowSingularityNamesTheElbow) {
  // Arm stretched (q3 = 0): factor s3 (index 2); the target is on the workspace boundary.
  const std::vector<double> target{-0.7, -0.9, 0.0, 1.1, 0.9, 0.3};
  std::vector<double> start = target;
  start[2] = 0.3;
  start[1] += 0.1;
  const rt::IkSolver<Ur5> ik;
  const rt::IkResult r = ik.solve(fk<Ur5>(target), start.data());
  ASSERT_TRUE(all_finite(r));
  EXPECT_TRUE(r.reached()) << r.position_error;
  EXPECT_EQ(r.status, rt::IkStatus::singular);
  EXPECT_EQ(r.singularity.nearest_name, "s3");
}

TEST(IkSolver, NearSingularTargetsStayBounded) {
  // Targets within 1e-4 .. 1e-2 rad of the wrist singularity, from random starts.
  const rt::IkSolver<Ur5> ik;
  std::mt19937_64 rng(11);
  const rt::JointLimits ranges = rt::sampling_ranges(Ur5::table(), Ur5::limits());
  int reached = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<double> target = rt::random_configuration(Ur5::table(), rng, ranges);
    target[4] = std::pow(10.0, -4.0 + 2.0 * (k % 10) / 9.0) * (k % 2 ? 1 : -1);
    const std::vector<double> start = rt::random_configuration(Ur5::table(), rng, ranges);
    const rt::IkResult r = ik.solve(fk<Ur5>(target), start.data());
    ASSERT_TRUE(all_finite(r)) << k;
    for (double v : r.q) EXPECT_LE(std::abs(v), std::numbers::pi + 1e-12);
    if (r.reached()) ++reached;
    if (r.status == rt::IkStatus::singular) {
      EXPECT_LT(r.singularity.nearest_distance, 0.1);
    }
  }
  EXPECT_GE(reached, 196);  // 198 today; the others end not_converged, finite
}

TEST(IkSolver, UnreachableTargetIsNotConvergedWithTheNearestPoseError) {
  const rt::IkSolver<Ur5> ik;
  // 3 m away along a fixed direction: UR5 reaches < 1 m from its shoulder.
  Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.5, 0.3).normalized();
  target.block<3, 1>(0, 3) = 3.0 * direction;
  const std::vector<double> start{0.0, -1.0, 1.0, 0.0, 1.0, 0.0};
  const rt::IkResult r = ik.solve(target, start.data());
  ASSERT_TRUE(all_finite(r));
  EXPECT_EQ(r.status, rt::IkStatus::not_converged);
  EXPECT_FALSE(r.reached());
  // The best found is the arm stretched towards the target: its error is the distance past the
  // reach, and no random configuration does better.
  Eigen::Matrix4d t;
  Ur5{}.forward(r.q.data(), t.data());
  EXPECT_NEAR((t.block<3, 1>(0, 3) - target.block<3, 1>(0, 3)).norm(), r.position_error, 1e-12);
  std::mt19937_64 rng(3);
  double best_sampled = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20000; ++k) {
    const std::vector<double> q = rt::random_configuration(Ur5::table(), rng);
    Ur5{}.forward(q.data(), t.data());
    const rt::Twist e = rt::pose_error(target, t);
    best_sampled = std::min(best_sampled, e.norm());
  }
  EXPECT_LE(std::hypot(r.position_error, r.orientation_error), best_sampled);
  EXPECT_GT(r.position_error, 1.9);
  // Stretched: the elbow is the nearest singularity.
  EXPECT_EQ(r.singularity.nearest_name, "s3");
}

TEST(IkSolver, NeverReturnsNaN) {
  const rt::IkSolver<Ur5> ik;
  const std::vector<double> start{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  Eigen::Matrix4d target = fk<Ur5>(start);
  target(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ik.solve(target, start.data()), std::invalid_argument);
  target(0, 3) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ik.solve(target, start.data()), std::invalid_argument);
  std::vector<double> bad_start = start;
  bad_start[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ik.solve(fk<Ur5>(start), bad_start.data()), std::invalid_argument);

  // Absurd but finite inputs come back finite.
  target = fk<Ur5>(start);
  target.block<3, 1>(0, 3) << 1e300, -1e300, 1e300;
  EXPECT_TRUE(all_finite(ik.solve(target, start.data())));
  const std::vector<double> wound{1e6, -1e6, 3e5, 7e4, -2e5, 1e6};
  const rt::IkResult r = ik.solve(fk<Ur5>(start), wound.data());
  EXPECT_TRUE(all_finite(r));
  EXPECT_TRUE(r.reached());
  // A rotation part that is not orthonormal is still only a target to get near.
  target = fk<Ur5>(start);
  target.block<3, 3>(0, 0) *= 3.0;
  EXPECT_TRUE(all_finite(ik.solve(target, start.data())));
}

TEST(IkSolver, RejectsBadOptions) {
  rt::IkOptions o;
  o.max_iterations = 0;
  EXPECT_THROW((rt::IkSolver<Ur5>(Ur5{}, o)), std::invalid_argument);
  o = {};
  o.max_step = 0.0;
  EXPECT_THROW((rt::IkSolver<Ur5>(Ur5{}, o)), std::invalid_argument);
}

TEST(IkSolver, RobotWithoutFactorsReportsSigmaOnly) {
  const rt::IkSolver<Iiwa7> ik;
  const std::vector<double> q{0.1, 0.5, -0.2, -1.0, 0.3, 0.7, 0.0};
  const rt::IkResult r = ik.solve(fk<Iiwa7>(q), q.data());
  EXPECT_EQ(r.status, rt::IkStatus::converged);
  EXPECT_EQ(r.iterations, 0);  // already there
  EXPECT_EQ(r.singularity.nearest_factor, -1);
  EXPECT_GT(r.singularity.sigma_min, 0.0);
}

}  // namespace
