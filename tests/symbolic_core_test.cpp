// The symbolic core against the runtime's independent numeric reference, for every robot in
// robots/ and for random arms (tests/support/random_arm.hpp).
#include <gtest/gtest.h>

#include <kinegen/runtime/measures.hpp>
#include <kinegen/runtime/reference.hpp>
#include <random>

#include "analysis/analysis.hpp"
#include "report/solution_text.hpp"
#include "support/analyze_spec.hpp"
#include "support/random_arm.hpp"
#include "support/robots.hpp"
#include "symbolic/numeric_eval.hpp"

namespace kinegen::test {
namespace {

class SymbolicCore : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string& name = GetParam();
    if (name.rfind("random_odd_", 0) == 0) {
      spec_text = random_arm_spec(std::stoull(name.substr(11)), true);
      robot = numeric_robot_of(parse_robot_spec_text(spec_text, name + ".yaml"));
    } else if (name.rfind("random_", 0) == 0) {
      spec_text = random_arm_spec(std::stoull(name.substr(7)));
      robot = numeric_robot_of(parse_robot_spec_text(spec_text, name + ".yaml"));
    } else {
      robot = numeric_robot(name);
    }
    AnalysisOptions options;
    options.quiet = true;
    // The rank-drop phase runs on the random arms too (its factoring is FLINT's: no longer
    // dependent on memory layout); its claims are checked in rank_analysis_test.
    options.rank_drop = true;
    analysis = analyze(robot.spec, options);
  }
  Eigen::MatrixXd ref_task_jacobian(const std::vector<double>& q) const {
    return runtime::task_jacobian(robot.table(), q.data(), robot.spec.task_rows);
  }
  void check_forward_and_jacobian() {
    NumericEvaluator ev(*analysis.ring);
    const int n = robot.spec.dof();
    std::vector<std::vector<NumericEvaluator::Compiled>> T(n), J(6);
    for (int i = 0; i < n; ++i)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
          T[i].push_back(ev.compile(c < 3 ? analysis.frames[i].R[r][c] : analysis.frames[i].p[r]));
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < n; ++c) J[r].push_back(ev.compile(analysis.jacobian[r][c]));
    std::mt19937_64 rng(2024);
    double eT = 0, eJ = 0;
    for (int k = 0; k < 1000; ++k) {
      auto q = robot.random_q(rng);
      auto slots = ev.slots(q);
      auto frames = runtime::frames(robot.table(), q.data());
      for (int i = 0; i < n; ++i)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 4; ++c)
            eT = std::max(
                eT, std::fabs(NumericEvaluator::eval(T[i][4 * r + c], slots) - frames[i](r, c)));
      auto Jr = runtime::jacobian(robot.table(), q.data());
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < n; ++c)
          eJ = std::max(eJ, std::fabs(NumericEvaluator::eval(J[r][c], slots) - Jr(r, c)));
    }
    EXPECT_LE(eT, 1e-12) << "every T_0^i";
    EXPECT_LE(eJ, 1e-12);
  }

  void check_finite_differences() {
    NumericEvaluator ev(*analysis.ring);
    const int n = robot.spec.dof();
    std::vector<NumericEvaluator::Compiled> p;
    for (int r = 0; r < 3; ++r) p.push_back(ev.compile(analysis.frames.back().p[r]));
    std::vector<std::vector<NumericEvaluator::Compiled>> J(3);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < n; ++c) J[r].push_back(ev.compile(analysis.jacobian[r][c]));
    std::mt19937_64 rng(77);
    const double h = 1e-6;
    double err = 0;
    for (int k = 0; k < 200; ++k) {
      auto q = robot.random_q(rng);
      auto s0 = ev.slots(q);
      for (int c = 0; c < n; ++c) {
        auto qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        auto sp = ev.slots(qp), sm = ev.slots(qm);
        for (int r = 0; r < 3; ++r) {
          double fd =
              (NumericEvaluator::eval(p[r], sp) - NumericEvaluator::eval(p[r], sm)) / (2 * h);
          err = std::max(err, std::fabs(fd - NumericEvaluator::eval(J[r][c], s0)));
        }
      }
    }
    EXPECT_LE(err, 1e-8);
  }

  void check_factored_determinant() {
    ASSERT_TRUE(analysis.factorization.verified);
    EXPECT_FALSE(analysis.factorization.fell_back) << "half-angle factoring failed";
    NumericEvaluator ev(*analysis.ring);
    std::vector<NumericEvaluator::Compiled> fs;
    for (auto& f : analysis.factorization.factors) fs.push_back(ev.compile(f.expr));
    std::mt19937_64 rng(99);
    std::vector<std::pair<double, double>> pairs;
    double scale = 0;
    for (int k = 0; k < 1000; ++k) {
      auto q = robot.random_q(rng);
      auto slots = ev.slots(q);
      double got = analysis.factorization.sign;
      for (size_t i = 0; i < fs.size(); ++i)
        got *=
            std::pow(NumericEvaluator::eval(fs[i], slots), analysis.factorization.factors[i].power);
      double ref = runtime::determinant(ref_task_jacobian(q));
      pairs.emplace_back(got, ref);
      scale = std::max(scale, std::fabs(ref));
    }
    for (auto [got, ref] : pairs)
      ASSERT_NEAR(got, ref, 1e-10 * std::max(std::fabs(ref), 1e-3 * scale));
  }

  void check_solution_sets() {
    std::mt19937_64 rng(5);
    int checked = 0;
    for (const auto& c : analysis.conditions) {
      if (c.solution.kind == SolutionSet::Kind::JointValues) {
        for (double v : c.solution.values)
          for (int k = 0; k < 5; ++k) {
            auto q = robot.random_q(rng);
            q[c.solution.joint] = v;
            EXPECT_LT(runtime::sigma_min(ref_task_jacobian(q)), 1e-9)
                << solution_statement(*analysis.ring, c.solution).text << " at value " << v;
            ++checked;
          }
      }
      if (c.solution.kind == SolutionSet::Kind::Implicit) {
        ASSERT_FALSE(c.sample.empty())
            << "no sample on " << solution_statement(*analysis.ring, c.solution).text;
      }
      if (!c.sample.empty()) {
        EXPECT_LT(runtime::sigma_min(ref_task_jacobian(c.sample)), 1e-9)
            << solution_statement(*analysis.ring, c.solution).text;
        ++checked;
      }
    }
    EXPECT_GT(checked, 0);
  }

  void check_generic_rank() {
    std::mt19937_64 rng(11);
    int rank = 0;
    double max_sigma_min = 0;
    for (int k = 0; k < 50; ++k) {
      auto q = robot.random_q(rng);
      auto J = ref_task_jacobian(q);
      rank = std::max(rank, runtime::numeric_rank(J));
      max_sigma_min = std::max(max_sigma_min, runtime::sigma_min(J));
    }
    EXPECT_EQ(analysis.generic_rank, rank);
    if (analysis.square) {
      EXPECT_EQ(analysis.identically_singular, max_sigma_min < 1e-9);
      if (analysis.identically_singular) {
        EXPECT_FALSE(analysis.structure.empty());
      }
    }
  }

  bool has_determinant() const { return analysis.square && !analysis.identically_singular; }
  std::string spec_text;  // random arms only
  NumericRobot robot;
  Analysis analysis;
};

TEST_P(SymbolicCore, ForwardKinematicsAndJacobianMatchReference) { check_forward_and_jacobian(); }

TEST_P(SymbolicCore, JacobianLinearPartMatchesFiniteDifferencesOfSymbolicForwardKinematics) {
  check_finite_differences();
}

TEST_P(SymbolicCore, ProductOfFactorsEqualsNumericDeterminant) {
  if (!has_determinant()) GTEST_SKIP() << "no determinant to factor";
  check_factored_determinant();
}

TEST_P(SymbolicCore, EverySolutionSetIsSingular) {
  if (!has_determinant()) GTEST_SKIP() << "no determinant, no solution sets";
  check_solution_sets();
}

TEST_P(SymbolicCore, GenericRankMatchesSvdAndSingularArmsAreRecognised) { check_generic_rank(); }

INSTANTIATE_TEST_SUITE_P(Robots, SymbolicCore, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

std::vector<std::string> random_arm_names() {
  std::vector<std::string> names;
  for (int seed = 1; seed <= 60; ++seed) names.push_back("random_" + std::to_string(seed));
  for (int seed = 1; seed <= 20; ++seed) names.push_back("random_odd_" + std::to_string(seed));
  return names;
}

// Random arms: every check in one test, so that each arm is analysed once.
class RandomArm : public SymbolicCore {};

TEST_P(RandomArm, EveryClaimMatchesTheReference) {
  SCOPED_TRACE("the arm:\n" + spec_text);
  check_forward_and_jacobian();
  check_finite_differences();
  if (has_determinant()) {
    check_factored_determinant();
    check_solution_sets();
  }
  check_generic_rank();
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomArm, ::testing::ValuesIn(random_arm_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace kinegen::test
