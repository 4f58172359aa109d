// Rank-deficient, non-square and block-decoupled analyses against the numeric reference.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <kinegen/runtime/measures.hpp>
#include <kinegen/runtime/reference.hpp>
#include <optional>
#include <random>
#include <tuple>

#include "analysis/analysis.hpp"
#include "report/solution_text.hpp"
#include "support/analyze_spec.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"
#include "symbolic/determinant.hpp"
#include "symbolic/factorization.hpp"
#include "symbolic/numeric_eval.hpp"

namespace kinegen::test {
namespace {

int rank_of(const Eigen::MatrixXd& J) { return runtime::numeric_rank(J, 1e-9); }

double product(const NumericEvaluator& ev, const RingFactorization& f,
               const std::vector<double>& q) {
  auto slots = ev.slots(q);
  double x = f.sign;
  for (const auto& g : f.factors)
    x *= std::pow(NumericEvaluator::eval(ev.compile(g.expr), slots), g.power);
  return x;
}

// The seed arms: on a grid with 0, +-pi/2, pi for every revolute joint, the reported rank-drop
// conditions hold exactly where the numeric rank is below the generic rank.
class SeedArmGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(SeedArmGrid, RankDropConditionsHoldExactlyWhereNumericRankDrops) {
  NumericRobot robot = numeric_robot(GetParam());
  Analysis a = analyze(robot.spec, {true});
  ASSERT_TRUE(a.identically_singular);
  ASSERT_TRUE(a.rank_drop.has_value());
  const int r = a.generic_rank;
  NumericEvaluator ev(*a.ring);
  std::vector<NumericEvaluator::Compiled> common;
  for (const auto& c : a.rank_drop->common_factors) common.push_back(ev.compile(c.factor.expr));
  const int n = robot.spec.dof();
  std::vector<std::vector<double>> values(n);
  for (int j = 0; j < n; ++j)
    values[j] = robot.spec.joints[j].type == JointType::Revolute
                    ? std::vector<double>{0, M_PI / 2, M_PI, -M_PI / 2, 0.7311, -2.0417}
                    : std::vector<double>{0, 0.137};
  auto predicted = [&](const std::vector<double>& q) {
    auto slots = ev.slots(q);
    for (const auto& c : common)
      if (std::fabs(NumericEvaluator::eval(c, slots)) < 1e-9) return true;
    for (const auto& d : a.rank_drop->drops) {
      if (d.source != "joint-value search") continue;
      bool all = true;
      for (size_t i = 0; i < d.values.size(); ++i) {
        const int j = d.values[i].joint;
        bool any = false;
        for (auto k : d.value_sets[i]) {
          double v = k == JointValue::Kind::Zero || k == JointValue::Kind::ZeroExtension ? 0
                     : k == JointValue::Kind::Pi                                         ? M_PI
                     : k == JointValue::Kind::HalfPi                                     ? M_PI / 2
                                                     : -M_PI / 2;
          any |= std::fabs(std::remainder(q[j] - v, 2 * M_PI)) < 1e-12;
        }
        all &= any;
      }
      if (all) return true;
    }
    return false;
  };
  std::vector<double> q(n);
  std::vector<size_t> idx(n, 0);
  int points = 0, drops = 0, mismatches = 0;
  for (;;) {
    for (int j = 0; j < n; ++j) q[j] = values[j][idx[j]];
    const bool numeric_drop =
        rank_of(runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows)) < r;
    const bool pred = predicted(q);
    ++points;
    drops += numeric_drop;
    if (numeric_drop != pred && mismatches++ < 5)
      ADD_FAILURE() << "numeric rank drop " << numeric_drop << " but predicted " << pred
                    << " at q = [" << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " "
                    << q[4] << " " << q[5] << "]";
    int j = 0;
    while (j < n && ++idx[j] == values[j].size()) idx[j++] = 0;
    if (j == n) break;
  }
  EXPECT_EQ(mismatches, 0) << "of " << points << " grid points (" << drops << " rank drops)";
  EXPECT_GT(drops, 0);
}

INSTANTIATE_TEST_SUITE_P(Seed, SeedArmGrid, ::testing::Values("seed_rrrrrr", "seed_rrrrrp"));

// The seed arms end in a planar sub-arm (joints 3 to 5 parallel), not a wrist: their rank drops at
// q4 in {0, pi} (links L1 and L2 in line) are elbow singularities (the paper calls joint 4 an
// elbow joint too).
TEST(SeedArmClasses, PlanarSubArmRankDropsAreElbow) {
  for (std::string name : {"seed_rrrrrp", "seed_rrrrrr"}) {
    Analysis a = analyze(numeric_robot(name).spec, {true});
    EXPECT_TRUE(a.roles.wrist.empty()) << name;
    ASSERT_TRUE(a.rank_drop.has_value()) << name;
    ASSERT_FALSE(a.rank_drop->drops.empty()) << name;
    for (const auto& d : a.rank_drop->drops)
      EXPECT_EQ(d.cls, "elbow") << name << ": " << d.plain[0];
  }
}

class RankAnalysisAll : public ::testing::TestWithParam<std::string> {};

TEST_P(RankAnalysisAll, EveryRankDropSampleLosesRankAndWitnessIsNonzero) {
  NumericRobot robot = numeric_robot(GetParam());
  Analysis a = analyze(robot.spec, {true});
  if (!a.rank_drop) GTEST_SKIP() << "square and generically full rank: see the det factor tests";
  const auto& w = a.rank_drop->witness;
  EXPECT_EQ(w.rank, a.generic_rank);
  int checked = 0;
  for (const auto& d : a.rank_drop->drops) {
    ASSERT_FALSE(d.sample.empty());
    Eigen::MatrixXd J =
        runtime::task_jacobian(robot.table(), d.sample.data(), robot.spec.task_rows);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    EXPECT_LT(svd.singularValues()[a.generic_rank - 1], 1e-9) << d.plain[0];
    EXPECT_LT(rank_of(J), a.generic_rank);
    EXPECT_EQ(rank_of(J), d.rank) << d.plain[0];
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_P(RankAnalysisAll, EveryBranchOfARankDropRowHasItsRank) {
  // A condition solved for one joint is a union of branches (q in {0, pi}, or two atan2 values):
  // the rank the row states must hold on each branch, at several points of it.
  NumericRobot robot = numeric_robot(GetParam());
  Analysis a = analyze(robot.spec, {true});
  if (!a.rank_drop) GTEST_SKIP() << "square and generically full rank";
  std::mt19937_64 rng(404);
  int checked = 0;
  for (const auto& d : a.rank_drop->drops) {
    if (d.branch_joint < 0) continue;
    for (double v : d.branch_values) {
      int best = 0;
      for (int k = 0; k < 4; ++k) {
        auto q = robot.random_q(rng);
        q[d.branch_joint] = v;
        best = std::max(
            best, rank_of(runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows)));
      }
      EXPECT_EQ(best, d.rank) << drop_conditions(*a.ring, d).front().text << " at " << v;
      ++checked;
    }
  }
  if (checked == 0) GTEST_SKIP() << "no rank-drop row solved for one joint";
}

TEST_P(RankAnalysisAll, BlocksMultiplyToDetWhereTheWristIsSpherical) {
  NumericRobot robot = numeric_robot(GetParam());
  Analysis a = analyze(robot.spec, {true});
  if (!a.blocks) GTEST_SKIP() << "not a 6x6 arm";
  NumericEvaluator ev(*a.ring);
  std::mt19937_64 rng(21);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    auto q = robot.random_q(rng);
    const double ref = runtime::determinant(runtime::jacobian(robot.table(), q.data()));
    const double prod = product(ev, a.blocks->det_J11, q) * product(ev, a.blocks->det_J22, q);
    worst = std::max(worst, std::fabs(prod - ref) / (1 + std::fabs(ref)));
  }
  // The claim printed either way is checked numerically.
  if (a.blocks->product_equals_det) {
    EXPECT_LT(worst, 1e-10);
  } else {
    EXPECT_GT(worst, 1e-6);
  }
}

// The wrist the classification names is the last three joints exactly where the reference's
// joint axes (the angular columns of J) are revolute and pairwise not parallel.
TEST_P(RankAnalysisAll, WristIsTheLastThreeRevoluteJointsWithNoTwoAxesParallel) {
  NumericRobot robot = numeric_robot(GetParam());
  Analysis a = analyze(robot.spec, {true});
  const int n = robot.spec.dof();
  bool expect_wrist = n >= 6;
  for (int j = n - 3; expect_wrist && j < n; ++j)
    expect_wrist = robot.spec.joints[j].type == JointType::Revolute;
  std::mt19937_64 rng(5);
  std::vector<Eigen::MatrixXd> Js;
  for (int k = 0; k < 3; ++k)
    Js.push_back(runtime::jacobian(robot.table(), robot.random_q(rng).data()));
  for (int i = n - 3; expect_wrist && i < n; ++i)
    for (int j = i + 1; expect_wrist && j < n; ++j) {
      bool parallel = true;
      for (const auto& J : Js)
        parallel = parallel && Eigen::Vector3d(J.block<3, 1>(3, i))
                                       .cross(Eigen::Vector3d(J.block<3, 1>(3, j)))
                                       .norm() < 1e-9;
      expect_wrist = !parallel;
    }
  if (expect_wrist) {
    EXPECT_EQ(a.roles.wrist, (std::vector<int>{n - 3, n - 2, n - 1}));
  } else {
    EXPECT_TRUE(a.roles.wrist.empty());
    EXPECT_FALSE(a.roles.no_wrist_reason.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, RankAnalysisAll, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

TEST(BlockDecoupling, SphericalWristsAreRecognisedAndUr5IsNot) {
  for (std::string r : {"puma560", "rx90", "stanford"}) {
    Analysis a = analyze(parse_robot_spec_file(robot_path(r)), {true});
    ASSERT_TRUE(a.blocks) << r;
    EXPECT_TRUE(a.blocks->spherical_wrist) << r;
    EXPECT_TRUE(a.blocks->product_equals_det) << r;
  }
  Analysis ur5 = analyze(parse_robot_spec_file(robot_path("ur5")), {true});
  ASSERT_TRUE(ur5.blocks);
  EXPECT_FALSE(ur5.blocks->spherical_wrist);
}

TEST(RedundantArm, LockedJointDeterminantsEqualTheNumericMinors) {
  NumericRobot robot = numeric_robot("iiwa7");
  Analysis a = analyze(robot.spec, {true});
  ASSERT_TRUE(a.rank_drop);
  ASSERT_EQ(a.rank_drop->locked.size(), 7u);
  NumericEvaluator ev(*a.ring);
  std::mt19937_64 rng(4);
  for (int k = 0; k < 200; ++k) {
    auto q = robot.random_q(rng);
    Eigen::MatrixXd J = runtime::jacobian(robot.table(), q.data());
    for (const auto& lj : a.rank_drop->locked) {
      Eigen::MatrixXd M(6, 6);
      for (int c = 0, m = 0; c < 7; ++c)
        if (c != lj.joint) M.col(m++) = J.col(c);
      const double ref = M.determinant();
      ASSERT_NEAR(product(ev, lj.det, q), ref, 1e-10 * (1 + std::fabs(ref)))
          << "lock " << lj.joint + 1;
    }
  }
}

// Random 7- and 8-joint arms, the rank-drop search included (through FLINT it no longer depends on
// memory layout, so it runs under the sanitizers too): the generic rank is the numeric one, every
// reported rank drop has its rank at its sample (SVD), and with 7 joints every locked-joint
// determinant equals the numeric 6x6 minor.
// compare_shared_factors (8 joints): factor every minor as well, slow on large arms.
void expect_analysis_matches_reference(const std::string& text, bool compare_shared_factors) {
  SCOPED_TRACE("the arm:\n" + text);
  NumericRobot robot = numeric_robot_of(parse_robot_spec_text(text, "random_redundant.yaml"));
  Analysis a = analyze(robot.spec, {true});
  const int n = robot.spec.dof();
  std::mt19937_64 rng(5);
  int rank = 0;
  for (int k = 0; k < 50; ++k) {
    auto q = robot.random_q(rng);
    rank = std::max(rank,
                    rank_of(runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows)));
  }
  EXPECT_EQ(a.generic_rank, rank);
  if (a.square && !a.identically_singular) {  // the factored det is the numeric one
    NumericEvaluator ev(*a.ring);
    for (int k = 0; k < 20; ++k) {
      auto q = robot.random_q(rng);
      const double ref =
          runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows).determinant();
      ASSERT_NEAR(product(ev, a.factorization, q), ref, 1e-10 * (1 + std::fabs(ref)));
    }
  }
  if (!a.rank_drop) return;
  for (const auto& d : a.rank_drop->drops) {
    ASSERT_FALSE(d.sample.empty()) << d.plain[0];
    const Eigen::MatrixXd J =
        runtime::task_jacobian(robot.table(), d.sample.data(), robot.spec.task_rows);
    EXPECT_LT(rank_of(J), a.generic_rank) << d.plain[0];
    EXPECT_EQ(rank_of(J), d.rank) << d.plain[0];
  }
  if (compare_shared_factors && n == 8 && a.generic_rank == 6) {
    // The factors shared by the 28 minors, found by exact division, are those that factoring
    // every minor gives (the joint factors common to all, as for 7 joints).
    EXPECT_TRUE(a.rank_drop->locked.empty());
    EXPECT_FALSE(a.rank_drop->locked_note.empty());
    const Ring& ring = *a.ring;
    std::optional<std::vector<ex>> common;
    std::vector<int> cols(6);
    for (int skip1 = 0; skip1 < 8; ++skip1)
      for (int skip2 = skip1 + 1; skip2 < 8; ++skip2) {
        cols.clear();
        for (int c = 0; c < 8; ++c)
          if (c != skip1 && c != skip2) cols.push_back(c);
        const ex minor = determinant_of_columns(ring, a.jacobian, cols);
        if (minor.is_zero()) continue;
        std::vector<ex> joint_factors;
        for (const auto& f : factor_in_ring(ring, minor).factors)
          if (ring.has_joint_symbols(f.expr)) joint_factors.push_back(f.expr);
        if (!common) {
          common = joint_factors;
          continue;
        }
        std::erase_if(*common, [&](const ex& f) {
          return std::none_of(joint_factors.begin(), joint_factors.end(),
                              [&](const ex& g) { return g.is_equal(f); });
        });
      }
    ASSERT_TRUE(common);
    ASSERT_EQ(a.rank_drop->common_factors.size(), common->size());
    for (const auto& sc : a.rank_drop->common_factors)
      EXPECT_TRUE(std::any_of(common->begin(), common->end(), [&](const ex& f) {
        return f.is_equal(sc.factor.expr);
      })) << sc.factor.expr;
  }
  if (n != 7 || a.generic_rank != 6) return;
  ASSERT_EQ(a.rank_drop->locked.size(), 7u);
  NumericEvaluator ev(*a.ring);
  for (int k = 0; k < 100; ++k) {
    auto q = robot.random_q(rng);
    const Eigen::MatrixXd J = runtime::jacobian(robot.table(), q.data());
    for (const auto& lj : a.rank_drop->locked) {
      Eigen::MatrixXd M(6, 6);
      for (int c = 0, m = 0; c < 7; ++c)
        if (c != lj.joint) M.col(m++) = J.col(c);
      const double ref = M.determinant();
      ASSERT_NEAR(product(ev, lj.det, q), ref, 1e-10 * (1 + std::fabs(ref)))
          << "lock " << lj.joint + 1;
    }
  }
}

class RandomRedundantArm : public ::testing::TestWithParam<int> {};

TEST_P(RandomRedundantArm, RankDropsAndLockedDeterminantsMatchTheReference) {
  expect_analysis_matches_reference(random_redundant_arm_spec(GetParam()), true);
}

#ifdef KINEGEN_SANITIZED
// Seed 3 (3.4 s in Release) is left to the Release stage: the CI budget.
INSTANTIATE_TEST_SUITE_P(Seeds, RandomRedundantArm, ::testing::Values(1, 2, 4, 5, 6, 7, 8));
#else
INSTANTIATE_TEST_SUITE_P(Seeds, RandomRedundantArm, ::testing::Range(1, 9));
#endif

// The kinds of arm of the scaling table (bench/analysis_scaling.sh), with 6, 7 and 8 joints: the
// factored det against the numeric one, the generic rank and every rank drop against SVD, the
// locked-joint determinants against the numeric minors (the random redundant arms above compare
// the shared factors with factoring every minor, which takes minutes on these). The largest take
// 1 to 2 s in Release.
class ScalingArm : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ScalingArm, AnalysisMatchesTheReference) {
  const auto& [style, n] = GetParam();
  expect_analysis_matches_reference(scaling_arm_spec(style, n, 1), false);
}

#ifdef KINEGEN_SANITIZED
// The CI budget: the largest (symbolic 6R, odd twists) in the Release stage.
INSTANTIATE_TEST_SUITE_P(Arms, ScalingArm,
                         ::testing::Combine(::testing::Values("right", "offset"),
                                            ::testing::Values(6, 7, 8)));
#else
INSTANTIATE_TEST_SUITE_P(Arms, ScalingArm,
                         ::testing::Combine(::testing::Values("right", "offset", "odd"),
                                            ::testing::Values(6, 7, 8)));
INSTANTIATE_TEST_SUITE_P(Symbolic, ScalingArm,
                         ::testing::Combine(::testing::Values("symbolic"), ::testing::Values(6)));
#endif

}  // namespace
}  // namespace kinegen::test
