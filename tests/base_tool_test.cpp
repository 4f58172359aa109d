// Base and tool frames (issue 12): forward kinematics and the Jacobian refer to the world frame and
// the tool point, and match the runtime reference, which applies the same two frames on its own
// (Eigen products of its own Rz Ry Rx); det J, its factors and the generic rank are those of the
// arm without them (both changes multiply J by matrices of determinant 1).
#include <gtest/gtest.h>

#include <kinegen/runtime/reference.hpp>
#include <random>

#include "support/analyze_spec.hpp"
#include "support/robots.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/velocity.hpp"

namespace kinegen {
namespace {

LengthValue metres(GiNaC::numeric x) { return {x, "", 1, {}}; }
LengthValue parameter(const std::string& name) { return {0, name, 1, {}}; }
AngleValue pi_times(GiNaC::numeric k) { return {AngleValue::Kind::PiMultiple, k, "", 1, "", {}}; }
AngleValue radians(GiNaC::numeric x) { return {AngleValue::Kind::Radians, x, "", 1, "", {}}; }

// Exact constants of each kind the ring handles: rationals, a length parameter, multiples of
// 15 degrees (30deg, -pi/2, pi/4, 150deg) and rational radians.
FrameSpec base_frame() {
  return {
      {metres(GiNaC::numeric(1, 10)), metres(GiNaC::numeric(-1, 4)), metres(GiNaC::numeric(3, 5))},
      {pi_times(GiNaC::numeric(1, 6)), pi_times(GiNaC::numeric(-1, 2)),
       radians(GiNaC::numeric(3, 10))},
      {}};
}
FrameSpec tool_frame() {
  return {{metres(0), metres(GiNaC::numeric(1, 20)), parameter("tool_length")},
          {pi_times(GiNaC::numeric(1, 4)), pi_times(0), pi_times(GiNaC::numeric(5, 6))},
          {}};
}

// The robot with both frames; its numeric table carries them (test::NumericRobot reads them from
// the spec's numbers, nothing of the symbolic core).
test::NumericRobot with_frames(const std::string& name) {
  RobotSpec spec = parse_robot_spec_file(test::robot_path(name));
  spec.parameters.push_back({"tool_length", GiNaC::numeric(3, 20), {}});
  spec.base = base_frame();
  spec.tool = tool_frame();
  return test::numeric_robot_of(spec);
}

double eval(const Analysis& a, const ex& e, const std::vector<double>& q) {
  return a.ring->evaluate(e, q);
}

class BaseTool : public ::testing::TestWithParam<std::string> {};

TEST_P(BaseTool, ForwardAndJacobianMatchTheReference) {
  const test::NumericRobot w = with_frames(GetParam());
  const Analysis a = analyze(w.spec, {true});
  const auto rel = poses_relative_to(*a.ring, a.chain, 0);
  const runtime::DhTable table = w.table();
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> q = w.random_q(rng);
    const auto frames = runtime::frames(table, q.data());
    for (size_t i = 0; i < frames.size(); ++i)
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(eval(a, a.frames[i].R[r][c], q), frames[i](r, c), 1e-12) << i;
        EXPECT_NEAR(eval(a, a.frames[i].p[r], q), frames[i](r, 3), 1e-12) << i;
      }
    const Eigen::Matrix4d T = runtime::forward(table, q.data());
    const Transform& tool = rel[a.chain.tool_pose()];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(eval(a, tool.R[r][c], q), T(r, c), 1e-12);
      EXPECT_NEAR(eval(a, tool.p[r], q), T(r, 3), 1e-12);
    }
    const Eigen::MatrixXd J = runtime::jacobian(table, q.data());
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < w.spec.dof(); ++j)
        EXPECT_NEAR(eval(a, a.jacobian[r][j], q), J(r, j), 1e-12) << r << "," << j;
  }
}

TEST_P(BaseTool, TheReferenceAppliesTheFrames) {
  // Not a tautology of the test above: the tool point must really move (else both could ignore
  // the frames and agree).
  const test::NumericRobot w = with_frames(GetParam());
  std::mt19937_64 rng(3);
  const std::vector<double> q = w.random_q(rng);
  const Eigen::Matrix4d with = runtime::forward(w.table(), q.data());
  const Eigen::Matrix4d without =
      runtime::forward(test::numeric_robot(GetParam()).table(), q.data());
  EXPECT_GT((with - without).norm(), 0.1);
}

TEST_P(BaseTool, DeterminantFactorsAndRankDoNotChange) {
  const test::NumericRobot w = with_frames(GetParam());
  const Analysis a = analyze(w.spec, {true});
  const Analysis plain = analyze(test::numeric_robot(GetParam()).spec, {true});
  // The invariance is that of the full 6-row J: a subset of rows in a turned world frame is
  // another task (a SCARA's wz row, say, is zero in a world frame whose z is horizontal).
  if (w.spec.task_rows.size() != 6) GTEST_SKIP() << "fewer than six task rows";
  EXPECT_EQ(a.generic_rank, plain.generic_rank);
  EXPECT_EQ(a.identically_singular, plain.identically_singular);
  ASSERT_EQ(a.square, plain.square);
  if (!a.square) return;
  auto texts = [](const Analysis& x) {
    std::vector<std::string> t;
    for (const auto& f : x.factorization.factors)
      t.push_back(print_polynomial(*x.ring, f.expr, Notation::Text) + "^" +
                  std::to_string(f.power));
    return t;
  };
  EXPECT_EQ(texts(a), texts(plain));
  EXPECT_EQ(a.factorization.sign, plain.factorization.sign);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = w.random_q(rng);
    const double d = eval(a, a.det, q), d0 = eval(plain, plain.det, q);
    EXPECT_NEAR(d, d0, 1e-12 * (1 + std::abs(d0)));
    // and the det of the reference's task J with the frames, independently
    const Eigen::MatrixXd J = runtime::task_jacobian(w.table(), q.data(), w.spec.task_rows);
    EXPECT_NEAR(J.determinant(), d0, 1e-9 * (1 + std::abs(d0)));
  }
}

TEST_P(BaseTool, VelocityPropagationIsJTimesRatesExactly) {
  const test::NumericRobot w = with_frames(GetParam());
  const Analysis a = analyze(w.spec, {true});
  const Ring& ring = *a.ring;
  const VelocityPropagation vp = propagate_velocities(ring, a.chain);
  for (int r = 0; r < 6; ++r) {
    ex Jqd = 0;
    for (int j = 0; j < w.spec.dof(); ++j) Jqd += a.jacobian[r][j] * ring.joints()[j].qd;
    EXPECT_TRUE(ring.reduce(vp.tool_twist[r] - Jqd).is_zero()) << r;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, BaseTool,
                         ::testing::Values("ur5", "puma560", "stanford", "scara", "iiwa7",
                                           "seed_rrrrrp"));

}  // namespace
}  // namespace kinegen
