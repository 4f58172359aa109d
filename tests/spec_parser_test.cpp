#include "spec/spec_parser.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "spec/spec_error.hpp"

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
  EXPECT_NE(error_of("name: x\njoints:\n  - {type: revolute, a: L9}\n")
                .find("parameter 'L9' is not defined"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\njoints: [{type: revolute}]\ntask_rows: [vx, vx]\n").find("repeated"),
            std::string::npos);
}

TEST(SpecParser, DecimalsAreExactAndWithinWhatTheGeneratedCodeHolds) {
  using GiNaC::numeric;
  EXPECT_EQ(*parse_exact_decimal("0.4318"), numeric(4318, 10000));
  EXPECT_EQ(*parse_exact_decimal("-1e-3"), numeric(-1, 1000));
  EXPECT_EQ(*parse_exact_decimal(".5"), numeric(1, 2));
  EXPECT_EQ(*parse_exact_decimal("5."), numeric(5));
  EXPECT_EQ(*parse_exact_decimal("1e6"), numeric(1000000));
  EXPECT_EQ(*parse_exact_decimal("0e99999999999999"), numeric(0));
  EXPECT_EQ(*parse_exact_decimal("0.123456789012345"),
            numeric(123456789012345L, 1000000000000000L));  // 15 digits
  EXPECT_EQ(*parse_exact_decimal("1e-12"), numeric(1, 1000000000000L));
  for (const char* bad : {"1.5e6",
                          "1e7",
                          "1e-13",
                          "1234567890123456",
                          "0.43180000000000001",
                          "1e99999999999999999999",
                          "1e-99999999999999999999",
                          "nan",
                          ".nan",
                          ".inf",
                          "-.inf",
                          "inf",
                          "1e",
                          "e3",
                          ".",
                          "",
                          "-",
                          "0x10",
                          "1,5",
                          "1 000",
                          "1.2.3"})
    EXPECT_FALSE(parse_exact_decimal(bad)) << bad;
}

TEST(SpecParser, AnglesAreReducedToOneTurnButLimitsAreKeptAsWritten) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\njoints:\n"
      "  - {type: revolute, alpha: 450deg, theta: -3*pi/2, limits: [0, 340deg]}\n"
      "  - {type: revolute, alpha: 1000000deg, theta: -pi, limits: [-2*pi, 2*pi]}\n",
      "x.yaml");
  EXPECT_EQ(s.joints[0].alpha.number, GiNaC::numeric(1, 2));
  EXPECT_EQ(s.joints[0].theta.number, GiNaC::numeric(1, 2));
  EXPECT_DOUBLE_EQ(s.joints[0].limits->second, 340 * M_PI / 180);
  EXPECT_EQ(s.joints[1].alpha.number, GiNaC::numeric(-4, 9));  // 1e6 deg = 2777 turns + 280 deg
  EXPECT_EQ(s.joints[1].theta.number, GiNaC::numeric(1));      // -pi is pi
  EXPECT_DOUBLE_EQ(s.joints[1].limits->first, -2 * M_PI);
}

TEST(SpecParser, UnusedParametersAreWarningsWithTheirPosition) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\nparameters:\n  a2: 0.4\n  L9: 1\n  lim: 0.3\njoints:\n"
      "  - {type: prismatic, a: a2, limits: [0, lim]}\n",
      "x.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "x.yaml:4:3: warning: parameter 'L9' is defined but not used by any joint");
}

TEST(SpecParser, ShippedRobotsHaveNoWarnings) {
  for (const char* r : {"iiwa7", "planar3r", "puma560", "rx90", "scara", "seed_rrrrrp",
                        "seed_rrrrrr", "stanford", "ur5"}) {
    RobotSpec s = parse_robot_spec_file(std::string(KINEGEN_ROBOTS_DIR) + "/" + r + ".yaml");
    EXPECT_TRUE(s.warnings.empty()) << r << ": " << (s.warnings.empty() ? "" : s.warnings[0]);
  }
}

TEST(SpecParser, NamesEndingInDegOrContainingPiAreParameters) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\nparameters:\n  offset_deg: 0.1\n  pivot: 0.2\n  spine: 0.3\njoints:\n"
      "  - {type: revolute, a: pivot, alpha: offset_deg, theta: -pivot}\n"
      "  - {type: prismatic, d: spine, limits: [0, spine]}\n",
      "x.yaml");
  EXPECT_EQ(s.joints[0].alpha.kind, AngleValue::Kind::Param);
  EXPECT_EQ(s.joints[0].theta.param, "pivot");
  EXPECT_EQ(s.joints[0].theta.sign, -1);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(SpecParser, AliasesAreExpandedOnlyUpToTheNodeLimit) {
  // A few aliases are fine ...
  EXPECT_EQ(
      parse_robot_spec_text("name: x\njoints: [&r {type: revolute, a: 0}, *r]\n", "ok.yaml").dof(),
      2);
  // ... a billion nodes are refused quickly, without expanding them.
  std::string text = "name: x\ndescription: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + std::to_string(i - 1);
    text += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(error_of(text).find("more than 20000 YAML nodes"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(SpecParser, FileErrors) {
  auto file_error = [](const std::string& path) {
    try {
      parse_robot_spec_file(path);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(file_error("/nonexistent/robot.yaml"),
            "/nonexistent/robot.yaml: cannot open the robot spec: no such file");
  EXPECT_EQ(file_error(KINEGEN_ROBOTS_DIR),
            std::string(KINEGEN_ROBOTS_DIR) +
                ": is a directory, not a robot spec file (give a .yaml file such as "
                "robots/ur5.yaml)");
  EXPECT_EQ(file_error(""), "kinegen: the spec path is empty");
}

}  // namespace
}  // namespace kinegen
