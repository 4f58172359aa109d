#include <gtest/gtest.h>

#include "spec/spec_error.hpp"
#include "spec/spec_parser.hpp"

namespace kinegen {
namespace {

const char* kGood = R"(name: arm
parameters:
  a2: 0.4318
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: prismatic, a: -a2, alpha: -pi/2, d: 0.1, theta: pi}
)";

TEST(SpecParser, ReadsNumbersExactlyAndAnglesAsMultiplesOfPi) {
  RobotSpec s = parse_robot_spec_text(kGood, "arm.yaml");
  ASSERT_EQ(s.dof(), 2);
  EXPECT_EQ(s.parameters[0].value, GiNaC::numeric(4318, 10000));
  EXPECT_EQ(s.joints[0].alpha.kind, AngleValue::Kind::PiMultiple);
  EXPECT_EQ(s.joints[0].alpha.number, GiNaC::numeric(1, 2));
  EXPECT_EQ(s.joints[1].alpha.number, GiNaC::numeric(-1, 2));
  EXPECT_EQ(s.joints[1].theta.number, GiNaC::numeric(1));
  EXPECT_EQ(s.joints[1].a.param, "a2");
  EXPECT_EQ(s.joints[1].a.sign, -1);
  EXPECT_EQ(s.joints[1].d.number, GiNaC::numeric(1, 10));
  EXPECT_EQ(s.task_rows.size(), 6u);
  EXPECT_EQ(s.joints[1].name, "q2");
}

std::string error_of(const std::string& text) {
  try {
    parse_robot_spec_text(text, "bad.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(SpecParser, ErrorsNameFileLineColumnFieldAndWhatIsValid) {
  std::string bad = kGood;
  bad.replace(bad.find("90deg"), 5, "ninety");
  EXPECT_EQ(error_of(bad),
            "bad.yaml:5:35: joint 1: 'alpha' must be an angle (a number in radians, '90deg', "
            "'pi/2', 'pi') or a parameter; found 'ninety' (no parameter of that name is defined)");
  bad = kGood;
  bad.replace(bad.find("type: prismatic"), 15, "type: prismatc");
  EXPECT_NE(error_of(bad).find("bad.yaml:6:"), std::string::npos);
  EXPECT_NE(error_of(bad).find("did you mean 'prismatic'"), std::string::npos);
  EXPECT_NE(error_of("name: x\n").find("missing 'joints'"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("name: x\njoints:\n  - {type: revolute, a: L9}\n").find("parameter 'L9' is not defined"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\njoints: [{type: revolute}]\ntask_rows: [vx, vx]\n").find("repeated"),
            std::string::npos);
}

}  // namespace
}  // namespace kinegen
