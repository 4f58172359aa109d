// The numeric Jacobian helper against finite differences of the runtime's DH reference, which
// shares nothing with the symbolic core; and the one random-configuration draw.
#include "symbolic/numeric_jacobian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <kinegen/runtime/reference.hpp>
#include <random>

#include "analysis/analysis.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

AnalysisOptions quick() {
  AnalysisOptions o;
  o.quiet = true;
  o.rank_drop = false;
  return o;
}

class EveryRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRobot, JacobianMatchesFiniteDifferencesOfTheReference) {
  const NumericRobot robot = numeric_robot(GetParam());
  const Analysis a = analyze(robot.spec, quick());
  const NumericJacobian J(*a.ring, a.jacobian);
  ASSERT_EQ(J.rows(), 6);
  ASSERT_EQ(J.cols(), robot.spec.dof());
  std::mt19937_64 rng(99);
  for (int k = 0; k < 5; ++k) {
    const std::vector<double> q = robot.random_q(rng);
    Eigen::MatrixXd fd(6, robot.spec.dof());
    fd << runtime::finite_difference_linear_jacobian(robot.table(), q.data(), 1e-6),
        runtime::finite_difference_angular_jacobian(robot.table(), q.data(), 1e-6);
    EXPECT_LT((J.at(q) - fd).cwiseAbs().maxCoeff(), 1e-6) << "configuration " << k;
  }
}

TEST_P(EveryRobot, SingularValuesAndRankMatchTheReference) {
  const NumericRobot robot = numeric_robot(GetParam());
  const Analysis a = analyze(robot.spec, quick());
  const NumericJacobian& J = *a.numeric_task;  // the task rows, as the reports use them
  std::vector<int> rows(robot.spec.task_rows.begin(), robot.spec.task_rows.end());
  std::mt19937_64 rng(5);
  for (int k = 0; k < 5; ++k) {
    std::vector<double> q = robot.random_q(rng);
    const Eigen::MatrixXd ref = runtime::task_jacobian(robot.table(), q.data(), rows);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(ref).singularValues();
    EXPECT_LT((J.singular_values(q) - s).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(J.rank_at(q), runtime::numeric_rank(ref));
    EXPECT_EQ(J.rank_at(q), a.generic_rank);  // a random point is generic
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, EveryRobot, ::testing::ValuesIn(robot_names()));

TEST(NumericJacobian, RankDropsAtAKnownSingularity) {
  // PUMA 560 with the wrist straight (q5 = 0): joints 4 and 6 turn about one axis.
  const NumericRobot robot = numeric_robot("puma560");
  const Analysis a = analyze(robot.spec, quick());
  std::vector<double> q = {0.3, -0.7, 0.4, 1.1, 0.0, -0.5};
  EXPECT_EQ(a.numeric_task->rank_at(q), 5);
  q[4] = 0.4;
  EXPECT_EQ(a.numeric_task->rank_at(q), 6);
}

TEST(NumericRank, CountsSingularValuesAboveTheRelativeTolerance) {
  Eigen::VectorXd s(4);
  s << 10, 1, 2e-8, 5e-9;  // the tolerance is 1e-9 * 10
  EXPECT_EQ(numeric_rank(s), 3);
  s << 0.5, 2e-9, 5e-10, 0;  // below sigma_1 = 1 the tolerance is 1e-9 itself
  EXPECT_EQ(numeric_rank(s), 2);
}

TEST(RandomConfiguration, DrawsEachJointInItsRangeInJointOrder) {
  const Analysis a = analyze(numeric_robot("stanford").spec, quick());  // RRPRRR
  const Ring& ring = *a.ring;
  ASSERT_EQ(ring.joints()[2].type, JointType::Prismatic);
  std::mt19937_64 rng(1), same(1);
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> q = random_configuration(ring, rng);
    ASSERT_EQ(q.size(), 6u);
    for (int j = 0; j < 6; ++j) {
      // One draw per joint, in order, from the documented ranges.
      const bool prismatic = j == 2;
      const double lo = prismatic ? kPrismaticDrawLo : -M_PI,
                   hi = prismatic ? kPrismaticDrawHi : M_PI;
      EXPECT_DOUBLE_EQ(q[j], std::uniform_real_distribution<double>(lo, hi)(same));
      EXPECT_GE(q[j], lo);
      EXPECT_LT(q[j], hi);
    }
  }
}

TEST(RandomConfiguration, StaysInsideTheJointBox) {
  const Analysis a = analyze(numeric_robot("stanford").spec, quick());
  JointBox box(6);
  box[1] = std::make_pair(0.5, 0.6);
  box[2] = std::make_pair(0.1, 1.0);
  std::mt19937_64 rng(2);
  bool wide = false;
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> q = random_configuration(*a.ring, rng, box);
    EXPECT_GE(q[1], 0.5);
    EXPECT_LE(q[1], 0.6);
    EXPECT_GE(q[2], 0.1);
    EXPECT_LE(q[2], 1.0);
    wide |= q[2] > kPrismaticDrawHi;  // the box, not the default range, bounds the draw
    EXPECT_GE(q[0], -M_PI);
    EXPECT_LT(q[0], M_PI);
  }
  EXPECT_TRUE(wide);
}

}  // namespace
}  // namespace kinegen::test
