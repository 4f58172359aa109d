#include "spec/spec_parser.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "spec/spec_error.hpp"
#include "symbolic/budget.hpp"
#include "symbolic/budget_advice.hpp"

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

// k*pi, pi*k, k*pi/m with decimal k and m: exact multiples of pi, reduced like pi/2 and 3*pi/4
// (a parameter cannot hold pi, so "define a parameter" was no answer for them).
TEST(SpecParser, MultiplesOfPiWithNumericFactorsStayExact) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\njoints:\n"
      "  - {type: revolute, alpha: 0.5*pi, theta: pi*2}\n"
      "  - {type: revolute, alpha: pi*3/4, theta: -0.25*pi}\n"
      "  - {type: revolute, alpha: 1.5*pi/3, theta: 3 * pi / 0.5, limits: [-pi*1.5, 0.75*pi]}\n"
      "  - {type: revolute, alpha: .5*pi, theta: 2*pi*0.125}\n",
      "x.yaml");
  EXPECT_TRUE(s.warnings.empty());
  const auto pi_multiple = [](const AngleValue& v) {
    EXPECT_EQ(v.kind, AngleValue::Kind::PiMultiple) << v.text;
    return v.number;
  };
  EXPECT_EQ(pi_multiple(s.joints[0].alpha), GiNaC::numeric(1, 2));
  EXPECT_EQ(pi_multiple(s.joints[0].theta), GiNaC::numeric(0));  // 2*pi is 0
  EXPECT_EQ(pi_multiple(s.joints[1].alpha), GiNaC::numeric(3, 4));
  EXPECT_EQ(pi_multiple(s.joints[1].theta), GiNaC::numeric(-1, 4));
  EXPECT_EQ(pi_multiple(s.joints[2].alpha), GiNaC::numeric(1, 2));
  EXPECT_EQ(pi_multiple(s.joints[2].theta), GiNaC::numeric(0));  // 6*pi
  EXPECT_DOUBLE_EQ(s.joints[2].limits->first, -1.5 * M_PI);      // limits are not reduced
  EXPECT_DOUBLE_EQ(s.joints[2].limits->second, 0.75 * M_PI);
  EXPECT_EQ(pi_multiple(s.joints[3].alpha), GiNaC::numeric(1, 2));
  EXPECT_EQ(pi_multiple(s.joints[3].theta), GiNaC::numeric(1, 4));
  // What is not a rational multiple of pi says what is accepted.
  const std::string accepted =
      " (a multiple of pi is written k*pi, pi*k, pi/m or k*pi/m with numbers k and m, e.g. "
      "0.5*pi or 3*pi/4; other expressions with pi are not supported)";
  const std::string found =
      "bad.yaml:3:29: joint 1: 'alpha' must be an angle (a number in radians, "
      "'90deg', 'pi/2', 'pi') or a parameter; found '";
  for (const char* bad : {"pi*pi", "pi+1", "pi*2*3", "pi/2/3", "pi*-2", "2*pi^2"})
    EXPECT_EQ(error_of("name: x\njoints:\n  - {type: revolute, alpha: " + std::string(bad) + "}\n"),
              found + bad + "'" + accepted)
        << bad;
}

// 'alpha: 90' is 90 radians: accepted, with a warning that it is more than a turn.
TEST(SpecParser, PlainNumbersOfMoreThanATurnAreWarnedAsLikelyDegrees) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\njoints:\n"
      "  - {type: revolute, alpha: 90, theta: 6.28}\n"
      "  - {type: revolute, alpha: -6.3, theta: 0, limits: [-170, 170]}\n",
      "x.yaml");
  const std::vector<std::string> expected = {
      "x.yaml:3:29: warning: joint 1: 'alpha' is 90 radians, more than a full turn (plain numbers "
      "are radians): if you mean degrees, write '90deg'",
      "x.yaml:4:29: warning: joint 2: 'alpha' is -6.3 radians, more than a full turn (plain "
      "numbers are radians): if you mean degrees, write '-6.3deg'",
      "x.yaml:4:54: warning: joint 2: limits[0] is -170 radians, more than a full turn (plain "
      "numbers are radians): if you mean degrees, write '-170deg'",
      "x.yaml:4:60: warning: joint 2: limits[1] is 170 radians, more than a full turn (plain "
      "numbers are radians): if you mean degrees, write '170deg'"};
  EXPECT_EQ(s.warnings, expected);
  EXPECT_EQ(s.joints[0].alpha.kind, AngleValue::Kind::Radians);  // still read as written
  EXPECT_EQ(s.joints[0].alpha.number, GiNaC::numeric(90));
}

// The advice at the end of a limit message names only what the spec has.
TEST(SpecParserBudgetAdvice, NamesOnlyWhatTheSpecHas) {
  const std::string head = "the symbolic expressions of this spec grow too large";
  auto advice = [](const std::string& joints, const std::string& rest = "") {
    return budget_advice(
        parse_robot_spec_text("name: x\n" + rest + "joints:\n" + joints, "x.yaml"));
  };
  const std::string numeric_right_angles =
      "  - {type: revolute, a: 0.1, alpha: 90deg, d: 0.3}\n"
      "  - {type: revolute, a: 0.4, alpha: 0, d: 0.1}\n"
      "  - {type: revolute, a: 0.2, alpha: -pi/2}\n";
  // Three joints, three rows, numbers, right angles: nothing to simplify.
  EXPECT_EQ(advice(numeric_right_angles, "task_rows: [vx, vy, vz]\n"),
            head +
                ", and it has nothing to simplify (no named lengths, no angles other than "
                "multiples of 90deg, at most three task rows): raise the limit");
  // Six rows on three joints: fewer rows.
  EXPECT_EQ(advice(numeric_right_angles),
            head +
                ": choose fewer task_rows (e.g. task_rows: [vx, vy, vz]) so that J is smaller, or "
                "raise the limit");
  // Two joints, three rows: two rows.
  EXPECT_EQ(advice("  - {type: revolute, a: 0.1}\n  - {type: revolute, a: 0.2}\n",
                   "task_rows: [vx, vy, wz]\n"),
            head +
                ": choose fewer task_rows (e.g. task_rows: [vx, vy]) so that J is smaller, or "
                "raise the limit");
  // Odd twists (two distinct values, whatever the number of joints using them), three rows.
  EXPECT_EQ(advice("  - {type: revolute, a: 0.1, alpha: 0.3}\n"
                   "  - {type: revolute, a: 0.2, alpha: -0.3}\n"
                   "  - {type: revolute, a: 0.2, alpha: 0.3, theta: 30deg}\n",
                   "task_rows: [vx, vy, vz]\n"),
            head +
                ": write twists and offsets as multiples of 90deg where the arm has them (3 "
                "distinct angles here are not: each brings its own sine and cosine symbols or "
                "square roots), or "
                "raise the limit");
  // Named lengths (and a named twist, which is an angle, not a length), six rows.
  EXPECT_EQ(advice("  - {type: revolute, a: a1, alpha: tw, d: d1}\n"
                   "  - {type: revolute, a: a2, alpha: 90deg}\n"
                   "  - {type: revolute, a: a3, d: -d1}\n"
                   "  - {type: revolute, a: a4}\n",
                   "parameters: {a1: 0.1, a2: 0.2, a3: 0.3, a4: 0.4, d1: 0.5, tw: 0.3}\n"),
            head +
                ": give link parameters numeric values in the joints instead of parameter names "
                "(a1, d1, a2, a3, ...: each name is one more symbol), write twists and offsets "
                "as multiples of 90deg where the arm has them (1 angle here is not: it brings "
                "its own sine and cosine symbols or square roots), choose fewer task_rows (e.g. "
                "task_rows: [vx, "
                "vy, vz]) so that J is smaller, or raise the limit");
  EXPECT_EQ(advice("  - {type: revolute, a: a1}\n", "parameters: {a1: 0.1}\ntask_rows: [wz]\n"),
            head +
                ": give link parameters numeric values in the joints instead of parameter names "
                "(a1: the name is one more symbol), or raise the limit");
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
