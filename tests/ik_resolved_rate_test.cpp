// Resolved-rate line motion (kinegen/runtime/resolved_rate.hpp): on the line at nominal speed
// when far from singularities, slowed and with bounded joint rates near one, speed limits per
// joint, joint limits, and never NaN.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/manipulability.hpp>
#include <kinegen/runtime/measures.hpp>
#include <kinegen/runtime/resolved_rate.hpp>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "ik_robots.hpp"

namespace {

namespace rt = kinegen::runtime;
using namespace kinegen::test::ik;

struct Trace {
  bool done = false;
  int cycles = 0;
  double max_deviation = 0.0, min_speed_fraction = 1.0, max_ratio = 0.0;
  double min_sigma = std::numeric_limits<double>::infinity();  // of the task Jacobian, by SVD
  std::vector<double> peak_rate;                               // per joint
  bool finite = true, within_limits = true;
  std::vector<double> q;
};

template <class R>
rt::TaskJacobian task_jacobian_of(const std::vector<double>& q) {
  double j[6 * rt::kMaxDof];
  R{}.jacobian(q.data(), j);
  return rt::select_rows(j, R::dof, R::task_rows());
}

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
    t.min_sigma = std::min(t.min_sigma, rt::sigma_min(Eigen::MatrixXd(task_jacobian_of<R>(q))));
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

// sqrt(det(J J^T)) as the product of J's singular values: no determinant, no gradient formula.
template <class R>
double manipulability_by_svd(const std::vector<double>& q) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(task_jacobian_of<R>(q)));
  return svd.singularValues().prod();
}

// The manipulability gradient (from jacobian() and jacobian_hessian()) against central
// differences of the SVD's w; on a square arm also against the generated, factored
// det_jacobian_gradient(): w = |det J|.
TEST(Manipulability, GradientAgainstDifferencesAndTheFactoredDetGradient) {
  std::mt19937_64 rng(43);
  double e_iiwa = 0, e_ur5_fd = 0, e_ur5_det = 0;
  auto fd = [](auto robot, std::vector<double> q, int j) {
    using R = decltype(robot);
    const double h = 1e-6;
    q[j] += h;
    const double p = manipulability_by_svd<R>(q);
    q[j] -= 2 * h;
    return (p - manipulability_by_svd<R>(q)) / (2 * h);
  };
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> qi = rt::random_configuration(Iiwa7::table(), rng, Iiwa7::limits());
    double g[7];
    const double w = rt::manipulability_gradient(Iiwa7{}, qi.data(), g);
    EXPECT_NEAR(w, manipulability_by_svd<Iiwa7>(qi), 1e-12);
    for (int j = 0; j < 7; ++j) e_iiwa = std::max(e_iiwa, std::abs(g[j] - fd(Iiwa7{}, qi, j)));

    const std::vector<double> qu = rt::random_configuration(Ur5::table(), rng);
    double gu[6], gd[6];
    rt::manipulability_gradient(Ur5{}, qu.data(), gu);
    namespace u = kinegen::robots::ur5;
    u::det_jacobian_gradient(qu.data(), u::Params{}, gd);
    const double sign = u::det_jacobian(qu.data(), u::Params{}) < 0 ? -1 : 1;
    for (int j = 0; j < 6; ++j) {
      e_ur5_fd = std::max(e_ur5_fd, std::abs(gu[j] - fd(Ur5{}, qu, j)));
      e_ur5_det = std::max(e_ur5_det, std::abs(gu[j] - sign * gd[j]) / (1 + std::abs(gd[j])));
    }
  }
  std::printf(
      "manipulability gradient, worst: iiwa7 vs FD %.2g, ur5 vs FD %.2g, ur5 vs det %.2g "
      "(relative)\n",
      e_iiwa, e_ur5_fd, e_ur5_det);
  EXPECT_LE(e_iiwa, 1e-8);
  EXPECT_LE(e_ur5_fd, 1e-8);
  EXPECT_LE(e_ur5_det, 1e-10);  // w through J J^T: its condition squared
}

// The redundant-arm demo: a line of iiwa7's tool whose plain resolved-rate path passes near the
// rank-5 set {q2 = 0 and q3 = pi/2} that `kinegen analyze` reports (axes 1 and 3 in line, and
// axis 4 then in their plane). Same line, same gains, with the null-space term climbing the
// manipulability: the elbow turns out of the way while the tool stays on the line.
// (Its other rank drop, q4 = 0 with the arm stretched out, no null-space motion can avoid: the
// shoulder-to-wrist distance, and with it q4, is fixed by the tool pose.)
TEST(ResolvedRate, NullSpaceTermKeepsIiwaAwayFromRankLoss) {
  const std::vector<double> start{1.133, 0.223, 1.717, 0.922, -1.036, 1.100, -1.063};
  const std::vector<double> end{1.152, -0.223, 1.425, 1.639, -1.024, 0.511, -0.296};
  constexpr double threshold = 0.02;  // sigma_min of J, in its mixed units (m/rad and 1/rad rows)
  rt::ResolvedRateOptions o;
  const Trace plain = run<Iiwa7>(start, fk<Iiwa7>(end), o);
  rt::ResolvedRateOptions climbing = o;
  climbing.manipulability_gain = 100.0;
  const Trace steered = run<Iiwa7>(start, fk<Iiwa7>(end), climbing);
  std::printf(
      "iiwa7 line: min sigma %.4g without the null-space term, %.4g with it; line deviation "
      "%.2g, %.2g m\n",
      plain.min_sigma, steered.min_sigma, plain.max_deviation, steered.max_deviation);
  ASSERT_TRUE(plain.done && steered.done);
  EXPECT_TRUE(plain.finite && steered.finite && steered.within_limits);
  EXPECT_LT(plain.min_sigma, threshold);
  EXPECT_GT(steered.min_sigma, threshold);
  EXPECT_LT(steered.max_deviation, 1e-3);  // the null-space motion does not take the tool off it
  EXPECT_LT(steered.max_deviation, 2 * plain.max_deviation + 1e-4);
}

// Why the demo avoids {q2 = 0, q3 = pi/2} and not q4 = 0: iiwa7's self-motion (the null space of
// J, one direction wherever J has rank 6) never moves joint 4, so no null-space term can take the
// arm away from its stretched-out elbow singularity.
TEST(ResolvedRate, Iiwa7SelfMotionNeverMovesJoint4) {
  std::mt19937_64 rng(47);
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> q = rt::random_configuration(Iiwa7::table(), rng, Iiwa7::limits());
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(task_jacobian_of<Iiwa7>(q)),
                                                Eigen::ComputeFullV);
    ASSERT_GT(svd.singularValues()(5), 1e-6);
    EXPECT_LT(std::abs(svd.matrixV()(3, 6)), 1e-10);
  }
}

// A robot with forward() and jacobian() only.
struct Iiwa7WithoutHessian {
  static rt::DhTable table() { return Iiwa7::table(); }
  static void forward(const double* q, double* t) { Iiwa7{}.forward(q, t); }
  static void jacobian(const double* q, double* j) { Iiwa7{}.jacobian(q, j); }
};

TEST(ResolvedRate, NullSpaceTermNeedsTheHessianAndAPositiveGain) {
  rt::ResolvedRateOptions o;
  o.manipulability_gain = -1.0;
  EXPECT_THROW(rt::ResolvedRateController<Iiwa7>(Iiwa7{}, o), std::invalid_argument);
  o.manipulability_gain = 1.0;
  EXPECT_THROW(rt::ResolvedRateController<Iiwa7WithoutHessian>(Iiwa7WithoutHessian{}, o),
               std::invalid_argument);
  EXPECT_NO_THROW(rt::ResolvedRateController<Iiwa7>(Iiwa7{}, o));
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
