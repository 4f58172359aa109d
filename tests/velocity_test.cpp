// The twist by link-by-link velocity propagation equals J * qd exactly (normal form), on every
// robot: the paper's cross-check, done right.
#include "symbolic/velocity.hpp"

#include <gtest/gtest.h>

#include "analysis/analysis.hpp"
#include "support/analyze_spec.hpp"
#include "support/robots.hpp"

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

INSTANTIATE_TEST_SUITE_P(Robots, Velocity, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace kinegen::test
