// Resolved-rate line motion (kinegen/runtime/resolved_rate.hpp): on the line at nominal speed
// when far from singularities, slowed and with bounded joint rates near one, speed limits per
// joint, joint limits, and never NaN.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/resolved_rate.hpp>
#include <vector>

#include "ik_robots.hpp"

namespace {

namespace rt = kinegen::runtime;
using namespace kinegen::test::ik;

struct Trace {
  bool done = false;
  int cycles = 0;
  double max_deviation = 0.0, min_speed_fraction = 1.0, max_ratio = 0.0;
  std::vector<double> peak_rate;  // per joint
  bool finite = true, within_limits = true;
  std::vector<double> q;
};

template <class R>
Trace run(std::vector<double> q, const Eigen::Matrix4d& target, const rt::ResolvedRateOptions& o,
          int max_cycles = 100000) {
  rt::ResolvedRateController<R> c(R{}, o);
  c.start(q.data(), target);
  Trace t;
  t.peak_rate.assign(q.size(), 0.0);
  std::vector<double> qd(q.size());
  const rt::JointLimits lim = rt::joint_limits_of(R{});
  for (; t.cycles < max_cycles && !c.done(); ++t.cycles) {
    const rt::ResolvedRateStep s = c.step(q.data(), qd.data());
    for (std::size_t i = 0; i < q.size(); ++i) {
      t.peak_rate[i] = std::max(t.peak_rate[i], std::abs(qd[i]));
      t.finite = t.finite && std::isfinite(q[i]) && std::isfinite(qd[i]);
      t.within_limits = t.within_limits && q[i] >= lim[i].first && q[i] <= lim[i].second;
    }
    t.max_deviation = std::max(t.max_deviation, s.line_deviation);
    t.max_ratio = std::max(t.max_ratio, s.joint_speed_ratio);
    if (s.s < 1.0) t.min_speed_fraction = std::min(t.min_speed_fraction, s.speed_fraction);
  }
  t.done = c.done();
  t.q = q;
  return t;
}

template <class R>
Eigen::Matrix4d fk(const std::vector<double>& q) {
  Eigen::Matrix4d t;
  R{}.forward(q.data(), t.data());
  return t;
}

TEST(ResolvedRate, FarFromSingularitiesFollowsTheLineAtNominalSpeed) {
  const std::vector<double> q{0.3, -1.2, 1.4, -0.8, 1.2, 0.4};
  Eigen::Matrix4d target = fk<Ur5>(q);
  target.block<3, 1>(0, 3) += Eigen::Vector3d(0.06, -0.05, 0.08);  // 0.112 m
  rt::ResolvedRateOptions o;
  o.linear_speed = 0.1;
  const Trace t = run<Ur5>(q, target, o);
  ASSERT_TRUE(t.done);
  EXPECT_TRUE(t.finite);
  const double nominal = Eigen::Vector3d(0.06, -0.05, 0.08).norm() / o.linear_speed;
  EXPECT_NEAR(t.cycles * o.dt, nominal, 0.05 * nominal);
  EXPECT_GT(t.min_speed_fraction, 0.99);
  EXPECT_LT(t.max_deviation, 1e-5);
  // Arrived: the final pose is the target.
  const rt::Twist e = rt::pose_error(target, fk<Ur5>(t.q));
  EXPECT_LT(e.head<3>().norm(), o.position_tolerance);
  EXPECT_LT(e.tail<3>().norm(), o.orientation_tolerance);
}

// The line of examples/ur5_resolved_rate: tool orientation held 0.01 rad from the wrist
// singularity while q1 crosses 0.
struct WristLine {
  std::vector<double> start;
  Eigen::Matrix4d target;
};

WristLine wrist_line() {
  const std::vector<double> zero(6, 0.0);
  const Eigen::Matrix3d orientation =
      Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      fk<Ur5>(zero).block<3, 3>(0, 0);
  const std::vector<double> ga{-0.4, -1.3, 1.6, -1.9, 0.4, 0.0};
  Eigen::Matrix4d a = fk<Ur5>(ga);
  Eigen::Matrix4d b = fk<Ur5>({0.4, -1.3, 1.6, -1.9, -0.4, 0.0});
  a.block<3, 3>(0, 0) = orientation;
  b.block<3, 3>(0, 0) = orientation;
  const rt::IkResult start = rt::IkSolver<Ur5>().solve(a, ga.data());
  EXPECT_TRUE(start.reached());
  return {start.q, b};
}

TEST(ResolvedRate, NearTheWristSingularityItSlowsAndBoundsJointRates) {
  const WristLine line = wrist_line();
  rt::ResolvedRateOptions o;
  o.linear_speed = 0.5;
  o.max_joint_speed = 1.0;
  o.orientation_weight = 0.3;
  const Trace t = run<Ur5>(line.start, line.target, o);
  ASSERT_TRUE(t.done);
  EXPECT_TRUE(t.finite);
  for (double peak : t.peak_rate) EXPECT_LE(peak, 1.0 + 1e-12);
  EXPECT_LE(t.max_ratio, 1.0 + 1e-12);
  EXPECT_GT(t.max_ratio, 0.999);  // the cap was what bounded them at some point
  EXPECT_LT(t.min_speed_fraction, 0.1);
  EXPECT_LT(t.max_deviation, 1e-3);

  // Undamped, unslowed, uncapped: the same line needs joint rates two orders of magnitude higher.
  rt::ResolvedRateOptions plain = o;
  plain.damping.max_damping = 0.0;
  plain.min_speed_fraction = 1.0;
  plain.max_joint_speed = 1e9;
  const Trace p = run<Ur5>(line.start, line.target, plain);
  EXPECT_GT(*std::max_element(p.peak_rate.begin(), p.peak_rate.end()), 20.0);
}

TEST(ResolvedRate, PerJointSpeedLimitsHold) {
  const std::vector<double> q{0.3, -1.2, 1.4, -0.8, 1.2, 0.4};
  Eigen::Matrix4d target = fk<Ur5>(q);
  target.block<3, 1>(0, 3) += Eigen::Vector3d(-0.1, 0.1, 0.05);
  target.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                             target.block<3, 3>(0, 0);
  rt::ResolvedRateOptions o;
  o.joint_speed_limits = {0.05, 0.1, 0.1, 0.2, 0.2, 0.3};
  const Trace t = run<Ur5>(q, target, o);
  ASSERT_TRUE(t.done);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_LE(t.peak_rate[i], o.joint_speed_limits[i] + 1e-12);
  EXPECT_LT(t.min_speed_fraction, 1.0);  // had to slow down for them
}

TEST(ResolvedRate, JointLimitsHold) {
  // iiwa7 with joint 4 starting 0.05 rad from its limit and a line that pulls it further.
  const rt::JointLimits lim = Iiwa7::limits();
  const std::vector<double> q{0.2, 0.6, 0.0, lim[3].first + 0.05, 0.1, 0.5, 0.0};
  Eigen::Matrix4d target = fk<Iiwa7>(q);
  target.block<3, 1>(0, 3) *= 1.3;  // out towards the edge of the workspace
  const Trace t = run<Iiwa7>(q, target, rt::ResolvedRateOptions{}, 20000);
  EXPECT_TRUE(t.finite);
  EXPECT_TRUE(t.within_limits);
}

TEST(ResolvedRate, StartingOnASingularityDoesNotProduceNaN) {
  // q5 = 0 exactly, and a target that asks for a rotation the wrist cannot make there.
  const std::vector<double> q{0.3, -1.2, 1.4, -0.8, 0.0, 0.4};
  Eigen::Matrix4d target = fk<Ur5>(q);
  target.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                             target.block<3, 3>(0, 0);
  const Trace t = run<Ur5>(q, target, rt::ResolvedRateOptions{}, 20000);
  EXPECT_TRUE(t.finite);
  EXPECT_TRUE(t.done);
  for (double peak : t.peak_rate) EXPECT_LE(peak, 1.0 + 1e-12);
}

TEST(ResolvedRate, RejectsBadOptions) {
  rt::ResolvedRateOptions o;
  o.dt = 0.0;
  EXPECT_THROW((rt::ResolvedRateController<Ur5>(Ur5{}, o)), std::invalid_argument);
  o = {};
  o.joint_speed_limits = {1.0, 1.0};
  EXPECT_THROW((rt::ResolvedRateController<Ur5>(Ur5{}, o)), std::invalid_argument);
}

}  // namespace
