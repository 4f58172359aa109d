// Exactness on arms with unusual constants (issue 18): 45deg twists whose cos and sin are equal,
// tiny calibrated twists, commensurable radian angles, task rows in any order. Every claim is
// checked against the Jacobian computed in quadruple precision straight from the DH numbers
// (tests/support/quad_reference.hpp), never against the symbolic core itself.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <thread>

#include "analysis/analysis.hpp"
#include "spec/spec_parser.hpp"
#include "support/analyze_spec.hpp"
#include "support/quad_reference.hpp"
#include "support/robots.hpp"
#include "support/unusual_arm.hpp"
#include "symbolic/budget.hpp"
#include "symbolic/numeric_eval.hpp"
#include "symbolic/ring.hpp"

namespace kinegen::test {
namespace {

Analysis analyze_text(const std::string& text, const std::string& name, bool rank_drop = false,
                      double max_seconds = 0) {
  AnalysisOptions o;
  o.quiet = true;
  o.rank_drop = rank_drop;
  o.max_seconds = max_seconds;
  return analyze(parse_robot_spec_text(text, name + ".yaml"), o);
}

// The rank of the task Jacobian at a random configuration is its generic rank with probability
// one; the largest of five is taken so that one unlucky point cannot lower it.
int quad_generic_rank(const RobotSpec& spec) {
  std::mt19937_64 rng(99);
  int rank = 0;
  for (int k = 0; k < 5; ++k)
    rank = std::max(rank, quad_rank(quad_task_jacobian(spec, quad_random_q(spec, rng))));
  return rank;
}

// The DH spec an analysis was made from, for the quad-precision reference (which reads DH rows).
RobotSpec spec_of(const Analysis& a) {
  return parse_robot_spec_text(a.model.source_text, a.model.file);
}

std::vector<double> to_double(const std::vector<quad>& q) {
  return std::vector<double>(q.begin(), q.end());
}

// sign * prod(factor^power), in double, against det of the task rows in quad precision.
void expect_factors_give_det(const Analysis& a) {
  ASSERT_TRUE(a.square);
  ASSERT_FALSE(a.identically_singular);
  NumericEvaluator ev(*a.ring);
  std::vector<NumericEvaluator::Compiled> fs;
  for (const auto& f : a.factorization.factors) fs.push_back(ev.compile(f.expr));
  std::mt19937_64 rng(5);
  std::vector<std::pair<double, double>> got_want;
  double scale = 1e-300;
  for (int k = 0; k < 50; ++k) {
    const auto q = quad_random_q(spec_of(a), rng);
    const auto slots = ev.slots(to_double(q));
    double got = a.factorization.sign;
    for (size_t i = 0; i < fs.size(); ++i)
      got *= std::pow(NumericEvaluator::eval(fs[i], slots), a.factorization.factors[i].power);
    const double want = static_cast<double>(quad_det(quad_task_jacobian(spec_of(a), q)));
    got_want.emplace_back(got, want);
    scale = std::max(scale, std::fabs(want));
  }
  for (auto [got, want] : got_want) EXPECT_NEAR(got, want, 1e-9 * scale) << a.model.name;
}

// No factor is zero as a polynomial, nor numerically at every configuration.
void expect_no_zero_factor(const Analysis& a) {
  NumericEvaluator ev(*a.ring);
  std::mt19937_64 rng(8);
  for (const auto& f : a.factorization.factors) {
    EXPECT_FALSE(a.ring->reduce(f.expr).is_zero()) << a.model.name;
    const auto c = ev.compile(f.expr);
    double largest = 0;
    for (int k = 0; k < 20; ++k)
      largest = std::max(largest, std::fabs(NumericEvaluator::eval(
                                      c, ev.slots(to_double(quad_random_q(spec_of(a), rng))))));
    EXPECT_GT(largest, 1e-9) << a.model.name << ": a factor vanishes everywhere";
  }
}

TEST(ExactAngles, FortyFiveDegreeTwistsMakeDetIdenticallyZero) {
  // cos(pi/4) - sin(pi/4) = 0: the arm is singular everywhere, generic rank 3, not 4.
  const std::string spec =
      "name: case45\njoints:\n"
      "  - {type: prismatic, alpha: 45deg, theta: 90deg}\n"
      "  - {type: prismatic, alpha: 45deg}\n"
      "  - {type: revolute, alpha: 60deg}\n"
      "  - {type: prismatic, a: 0.3, alpha: 60deg, theta: 45deg}\n"
      "task_rows: [vx, vy, vz, wz]\n";
  const Analysis a = analyze_text(spec, "case45", true);
  EXPECT_EQ(quad_generic_rank(spec_of(a)), 3);
  EXPECT_EQ(a.generic_rank, 3);
  EXPECT_TRUE(a.identically_singular);
  EXPECT_TRUE(a.factorization.factors.empty());
}

TEST(ExactAngles, RprWith45And135DegreeTwistsHasTheTrueRank) {
  const std::string spec =
      "name: rpr\njoints:\n"
      "  - {type: revolute, a: 0.2, alpha: 45deg}\n"
      "  - {type: prismatic, alpha: 135deg}\n"
      "  - {type: revolute, a: 0.1, alpha: 45deg, d: 0.3}\n"
      "task_rows: [vx, wy, wz]\n";
  const Analysis a = analyze_text(spec, "rpr", true);
  EXPECT_EQ(a.generic_rank, quad_generic_rank(spec_of(a)));
  EXPECT_EQ(a.identically_singular, a.generic_rank < 3);
  if (!a.identically_singular) expect_factors_give_det(a);
}

TEST(ExactAngles, TinyTwistOnTheSeedArmGivesFullRank) {
  // alpha_1 = 5e-7 rad: the axes of joints 1 and 2 no longer coincide, so J has rank 6.
  RobotSpec seed = parse_robot_spec_file(robot_path("seed_rrrrrp"));
  std::string text = seed.source_text;
  const std::string from = "{type: revolute, a: 0, alpha: 0, d: H";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "{type: revolute, a: 0, alpha: 5e-7, d: H");
  const Analysis a = analyze_text(text, "seed_tiny");
  EXPECT_EQ(quad_generic_rank(spec_of(a)), 6);
  EXPECT_EQ(a.generic_rank, 6);
  EXPECT_FALSE(a.identically_singular);
  expect_factors_give_det(a);
  expect_no_zero_factor(a);
}

TEST(ExactAngles, TinyTwistInAWristGivesFullRank) {
  const std::string spec =
      "name: wrist_tiny\njoints:\n"
      "  - {type: revolute, alpha: 3e-7}\n"
      "  - {type: revolute, alpha: 90deg}\n"
      "  - {type: revolute}\n"
      "task_rows: [wx, wy, wz]\n";
  const Analysis a = analyze_text(spec, "wrist_tiny");
  EXPECT_EQ(quad_generic_rank(spec_of(a)), 3);
  EXPECT_EQ(a.generic_rank, 3);
  expect_factors_give_det(a);
}

TEST(ExactAngles, CommensurableRadianTwistsKeepTheirIdentities) {
  // 0.3, 0.4 and -0.7 rad are 3, 4 and -7 times 0.1: one (c, s) pair carries all of them, so the
  // angle-addition identity cos(0.7) = cos(0.3) cos(0.4) - sin(0.3) sin(0.4) holds in the ring.
  const std::string spec =
      "name: commensurable\njoints:\n"
      "  - {type: revolute, alpha: 0.3}\n"
      "  - {type: revolute, alpha: 0.4}\n"
      "  - {type: revolute, alpha: -0.7}\n"
      "  - {type: revolute, alpha: 5e-7, theta: 1e-6}\n"
      "task_rows: [wx, wy, wz]\n";
  const RobotSpec parsed = parse_robot_spec_text(spec, "commensurable.yaml");
  Ring ring(dh_arm_model(parsed));
  auto [c3, s3] = ring.cos_sin(parsed.joints[0].alpha);
  auto [c4, s4] = ring.cos_sin(parsed.joints[1].alpha);
  auto [c7, s7] = ring.cos_sin(parsed.joints[2].alpha);
  EXPECT_TRUE(ring.reduce(c7 - (c3 * c4 - s3 * s4)).is_zero());
  EXPECT_TRUE(ring.reduce(s7 + (s3 * c4 + c3 * s4)).is_zero());  // -0.7: the sine changes sign
  // 1e-6 = 2 * 5e-7 (another group: 0.7 / 5e-7 is too large a multiple to share a pair)
  auto [ct, st] = ring.cos_sin(parsed.joints[3].alpha);
  auto [cd, sd] = ring.cos_sin(parsed.joints[3].theta);
  EXPECT_TRUE(ring.reduce(cd - (ct * ct - st * st)).is_zero());
  EXPECT_TRUE(ring.reduce(sd - 2 * st * ct).is_zero());
  // Numerically too, against std::cos and std::sin.
  const std::vector<double> q(4, 0.0);
  EXPECT_NEAR(ring.evaluate(c7, q), std::cos(0.7), 1e-13);  // degree 7 in cos(0.1)
  EXPECT_NEAR(ring.evaluate(s7, q), std::sin(-0.7), 1e-13);
  EXPECT_NEAR(ring.evaluate(sd, q), std::sin(1e-6), 1e-20);
  const Analysis a = analyze_text(spec, "commensurable", true);
  EXPECT_EQ(a.generic_rank, quad_generic_rank(spec_of(a)));

  // A parameter and its negation share one pair: Rx(tw) Rx(-tw) is the identity in the ring.
  const std::string param_spec =
      "name: param_twists\nparameters: {tw: 0.7}\njoints:\n"
      "  - {type: revolute, alpha: tw}\n"
      "  - {type: revolute, alpha: -tw}\n"
      "  - {type: revolute}\n"
      "task_rows: [wx, wy, wz]\n";
  const RobotSpec pp = parse_robot_spec_text(param_spec, "param_twists.yaml");
  Ring pring(dh_arm_model(pp));
  auto [cp, sp] = pring.cos_sin(pp.joints[0].alpha);
  auto [cm, sm] = pring.cos_sin(pp.joints[1].alpha);
  EXPECT_TRUE(pring.reduce(cp - cm).is_zero());
  EXPECT_TRUE(pring.reduce(sp + sm).is_zero());
  const Analysis b = analyze_text(param_spec, "param_twists", true);
  EXPECT_EQ(b.generic_rank, quad_generic_rank(spec_of(b)));
  EXPECT_EQ(b.identically_singular, b.generic_rank < 3);
}

TEST(ExactAngles, FifteenDegreeMultiplesAreExact) {
  // cos and sin of every multiple of 15deg, in sqrt(2) and sqrt(3), against std::cos / std::sin,
  // and c^2 + s^2 = 1 exactly in the ring.
  const RobotSpec parsed = parse_robot_spec_text(
      "name: m15\njoints:\n  - {type: revolute}\ntask_rows: [wz]\n", "m15.yaml");
  Ring ring(dh_arm_model(parsed));
  for (int m = -24; m <= 24; ++m) {
    auto [c, s] = ring.multiple_of_15deg(m);
    EXPECT_TRUE(ring.reduce(c * c + s * s - 1).is_zero()) << m;
    NumericEvaluator ev(ring);
    const auto slots = ev.slots({0.0});
    EXPECT_NEAR(NumericEvaluator::eval(ev.compile(c), slots), std::cos(m * M_PI / 12), 1e-15) << m;
    EXPECT_NEAR(NumericEvaluator::eval(ev.compile(s), slots), std::sin(m * M_PI / 12), 1e-15) << m;
  }
}

TEST(ExactAngles, TaskRowOrderGivesTheSignOfDet) {
  RobotSpec puma = parse_robot_spec_file(robot_path("puma560"));
  const std::vector<std::string> orders = {
      "[wz, wy, wx, vz, vy, vx]",  // odd
      "[vy, vx, vz, wx, wy, wz]",  // odd
      "[vy, vz, vx, wx, wy, wz]",  // even
      "[wx, wy, wz, vx, vy, vz]"   // odd (three transpositions)
  };
  for (const auto& order : orders) {
    std::string text = puma.source_text;
    const size_t at = text.find("task_rows:");
    ASSERT_NE(at, std::string::npos);
    text = text.substr(0, at) + "task_rows: " + order + "\n";
    const Analysis a = analyze_text(text, "puma_rows");
    SCOPED_TRACE(order);
    expect_factors_give_det(a);
  }
}

// What became of one arm, reported by the child process that analysed it.
enum ArmOutcome { kChecked = 0, kFailed = 1, kStopped = 2, kCheckedSquare = 3 };

// Runs `body` in a child process and returns its outcome; an arm still running `deadline`
// seconds later is killed and counts as stopped. The budget alone cannot bound an arm: one GiNaC
// factor() call does not check it, and took over 20 minutes once on a loaded machine.
ArmOutcome run_bounded(double deadline, const std::function<ArmOutcome()>& body) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const auto* result = ::testing::UnitTest::GetInstance()->current_test_info()->result();
    const int parts_before = result->total_part_count();
    ArmOutcome out = body();
    if (result->total_part_count() > parts_before) out = kFailed;  // an EXPECT failed here
    std::fflush(nullptr);
    std::_Exit(out);  // no destructors, no leak check of the parent's state
  }
  if (pid < 0) {
    ADD_FAILURE() << "fork failed";
    return kFailed;
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return kStopped;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? static_cast<ArmOutcome>(WEXITSTATUS(status)) : kFailed;
}

// Seeded random arms with unusual constants: the generic rank, identically_singular and
// sign * prod(factors) against the quad-precision reference. Arms whose analysis takes longer
// than the budget are counted, not silently passed; most must finish.
void check_unusual_arms(uint64_t first_seed, int count, UnusualArmOptions options, int min_done,
                        int min_square) {
  int done = 0, stopped = 0, square_checked = 0;
  // Arms too large for a unit test stop at the time limit and are counted; the thresholds below
  // leave room for a loaded machine (alone, 29 of 30 and 11 of 12 finish).
#ifdef KINEGEN_SANITIZED
  const double budget = 10;  // the sanitized build runs the analysis about twice as slowly
#else
  const double budget = 4;
#endif
  for (uint64_t seed = first_seed; seed < first_seed + count; ++seed) {
    const std::string text = unusual_arm_spec(seed, options);
    const ArmOutcome out = run_bounded(3 * budget + 30, [&] {
      SCOPED_TRACE(text);
      Analysis a;
      try {
        a = analyze_text(text, "unusual_" + std::to_string(seed), false, budget);
      } catch (const AnalysisLimitError&) {
        return kStopped;
      }
      const int rows = static_cast<int>(spec_of(a).task_rows.size());
      EXPECT_EQ(a.generic_rank, quad_generic_rank(spec_of(a)));
      if (a.square) {
        EXPECT_EQ(a.identically_singular, a.generic_rank < rows);
        if (!a.identically_singular) {
          expect_factors_give_det(a);
          expect_no_zero_factor(a);
          return kCheckedSquare;
        }
      }
      return kChecked;
    });
    if (out == kFailed) ADD_FAILURE() << "seed " << seed << " (its messages are above):\n" << text;
    done += out == kChecked || out == kCheckedSquare;
    square_checked += out == kCheckedSquare;
    stopped += out == kStopped;
  }
  std::printf("unusual arms: %d analysed (%d with a factored det), %d stopped at the time limit\n",
              done, square_checked, stopped);
  EXPECT_GE(done, min_done);
  EXPECT_GE(square_checked, min_square);
}

TEST(ExactAngles, RandomUnusualArmsMatchTheQuadReference) { check_unusual_arms(1, 30, {}, 15, 3); }

TEST(ExactAngles, RandomUnusualArmsWithAngleParametersMatchTheQuadReference) {
  // Twists and offsets that are parameters (tw and -tw share one pair): the analysis holds for
  // every value of them, so it must hold at the defaults the reference uses.
  UnusualArmOptions o;
  o.max_joints = 5;
  o.angle_parameters = true;
  check_unusual_arms(101, 12, o, 6, 1);
}

}  // namespace
}  // namespace kinegen::test
