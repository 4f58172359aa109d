// The twist by link-by-link velocity propagation equals J * qd exactly (normal form), on every
// robot: the paper's cross-check, done right. And J-dot, by two routes, exactly.
#include "symbolic/velocity.hpp"

#include <gtest/gtest.h>

#include "analysis/analysis.hpp"
#include "report/report.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"
#include "symbolic/derivative.hpp"
#include "symbolic/second_order.hpp"

namespace kinegen::test {
namespace {

class Velocity : public ::testing::TestWithParam<std::string> {};

TEST_P(Velocity, PropagatedTwistEqualsJacobianTimesRatesExactly) {
  Analysis a = analyze(parse_robot_spec_file(robot_path(GetParam())), {true});
  const Ring& ring = *a.ring;
  VelocityPropagation vp = propagate_velocities(ring, a.chain);
  ASSERT_EQ(vp.links.size(), static_cast<size_t>(a.model.dof()));
  for (int r = 0; r < 6; ++r) {
    GiNaC::ex Jqd = 0;
    for (int j = 0; j < a.model.dof(); ++j) Jqd += a.jacobian[r][j] * ring.joints()[j].qd;
    EXPECT_TRUE(ring.reduce(vp.tool_twist[r] - Jqd).is_zero()) << "row " << r;
  }
}

// Two routes to J-dot that share nothing but J's chain: the chain algorithm over dual values
// (second_order.cpp, what jacobian_dot() is generated from) and the exact symbolic derivative of
// each entry of J along the rates (derivative.cpp), sum over k of dJ/dqk * qk'.
TEST_P(Velocity, JacobianDotIsTheDerivativeOfJAlongTheRatesExactly) {
  Analysis a = analyze(parse_robot_spec_file(robot_path(GetParam())), {true});
  const Ring& ring = *a.ring;
  const SymMatrix Jd = base_jacobian_dot(ring, a.chain);
  const SymMatrix J = base_jacobian(ring, a.chain);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < a.model.dof(); ++c) {
      GiNaC::ex sum = 0;
      for (int k = 0; k < a.model.dof(); ++k)
        sum += joint_derivative(ring, J[r][c], k) * ring.joints()[k].qd;
      EXPECT_TRUE(ring.reduce(Jd[r][c] - sum).is_zero()) << "row " << r << " column " << c;
    }
}

// `analyze --second-order`: the section is there only when asked for, with one line per entry
// of J-dot (6 x dof) and the term count of the matrix the exact test above checks.
TEST(SecondOrderReport, PrintsEveryEntryOfJacobianDotWhenAsked) {
  Analysis a = analyze(parse_robot_spec_file(robot_path("planar3r")), {true});
  const std::string plain = render_report(a, ReportFormat::Text, {});
  const std::string with = render_report(a, ReportFormat::Text, {false, false, true});
  EXPECT_EQ(plain.find("Second order"), std::string::npos);
  ASSERT_NE(with.find("Second order: J-dot"), std::string::npos);
  size_t lines = 0;
  for (size_t at = with.find("  Jdot["); at != std::string::npos; at = with.find("  Jdot[", at + 1))
    ++lines;
  EXPECT_EQ(lines, 6u * static_cast<size_t>(a.model.dof()));
  const size_t terms = term_count(base_jacobian_dot(*a.ring, a.chain));
  EXPECT_NE(with.find(std::to_string(terms) + " terms in normal form"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Robots, Velocity, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace kinegen::test
