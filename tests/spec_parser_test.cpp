#include "spec/spec_parser.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "spec/dh_model.hpp"
#include "spec/spec_error.hpp"
#include "spec/value_grammar.hpp"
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

TEST(SpecParser, BaseAndToolFramesInTheValueGrammar) {
  RobotSpec s = parse_robot_spec_text(
      "name: x\nparameters:\n  h: 0.089\n  yaw0: 0.25\njoints:\n"
      "  - {type: revolute}\n"
      "base: {xyz: [0, -0.5, h], rpy: [0, -pi/2, 90deg]}\n"
      "tool:\n  rpy: [yaw0, 0, -yaw0]\n",
      "x.yaml");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];  // h and yaw0 are used, by the frames only
  ASSERT_TRUE(s.base && s.tool);
  EXPECT_EQ(s.base->pos.line, 7);
  EXPECT_EQ(s.base->xyz[0].number, 0);
  EXPECT_EQ(s.base->xyz[1].number, GiNaC::numeric(-1, 2));
  EXPECT_EQ(s.base->xyz[2].param, "h");
  EXPECT_EQ(s.base->xyz[2].pos.line, 7);
  EXPECT_EQ(s.base->xyz[2].pos.column, 23);
  EXPECT_EQ(s.base->rpy[1].kind, AngleValue::Kind::PiMultiple);
  EXPECT_EQ(s.base->rpy[1].number, GiNaC::numeric(-1, 2));
  EXPECT_EQ(s.base->rpy[2].number, GiNaC::numeric(1, 2));
  EXPECT_EQ(s.base->rpy[2].text, "90deg");
  // xyz left out: zeros.
  for (const auto& x : s.tool->xyz) EXPECT_TRUE(x.is_zero());
  EXPECT_EQ(s.tool->rpy[0].kind, AngleValue::Kind::Param);
  EXPECT_EQ(s.tool->rpy[2].param, "yaw0");
  EXPECT_EQ(s.tool->rpy[2].sign, -1);
  EXPECT_EQ(s.tool->rpy[1].text, "0");
  // Both keys left out, and no frames at all.
  RobotSpec e = parse_robot_spec_text("name: x\njoints: [{type: revolute}]\ntool: {}\n", "x.yaml");
  ASSERT_TRUE(e.tool);
  EXPECT_FALSE(e.base);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(e.tool->xyz[i].is_zero() && e.tool->rpy[i].is_zero());
  EXPECT_FALSE(parse_robot_spec_text(kGood, "arm.yaml").tool);
}

TEST(SpecParser, BadBaseAndToolEntriesSayWhereAndWhatIsValid) {
  const std::string arm = "name: x\nparameters:\n  h: 0.1\njoints:\n  - {type: revolute, d: h}\n";
  EXPECT_EQ(error_of(arm + "base: {xyz: [0, 0, 0], rot: [0, 0, 0]}\n"),
            "bad.yaml:6:24: base: unknown key 'rot' (did you mean 'rpy'?); valid keys: xyz, rpy");
  EXPECT_EQ(error_of(arm + "tool: {xyz: [0, 0]}\n"),
            "bad.yaml:6:13: tool: 'xyz' must be a list of three values [x, y, z] in metres "
            "(numbers or parameters); found 2 values");
  EXPECT_EQ(error_of(arm + "tool: {rpy: 0}\n"),
            "bad.yaml:6:13: tool: 'rpy' must be a list of three values [roll, pitch, yaw] "
            "(angles such as 0, 90deg, pi/2); found a value");
  EXPECT_EQ(error_of(arm + "tool: [0, 0, 0.1]\n"),
            "bad.yaml:6:7: tool must be a mapping {xyz: [x, y, z], rpy: [roll, pitch, yaw]} "
            "(either key may be left out for zeros); found a list");
  EXPECT_EQ(error_of(arm + "base: {xyz: [0, 0, 90deg]}\n"),
            "bad.yaml:6:20: base: xyz[2] (z) is a length: it must be a number in metres or a "
            "parameter name such as 'a2' or '-a2'; found the angle '90deg'");
  EXPECT_EQ(error_of(arm + "base: {xyz: [0, 0, hh]}\n"),
            "bad.yaml:6:20: base: xyz[2] (z): parameter 'hh' is not defined under 'parameters' "
            "(did you mean 'h'?); defined parameters: h");
  EXPECT_EQ(error_of(arm + "tool: {rpy: [0, 1.5rad, 0]}\n"),
            "bad.yaml:6:17: tool: rpy[1] (pitch) is '1.5rad', but plain numbers are already "
            "radians: write '1.5' without the unit (degrees are written '90deg')");
  EXPECT_EQ(error_of(arm + "tool: {rpy: [0, 0, q1]}\n"),
            "bad.yaml:6:20: tool: rpy[2] (yaw) must be a constant; found 'q1', which uses the "
            "variable of joint 1 (q1): the tool frame is fixed (write a number, an angle or a "
            "parameter)");
  EXPECT_EQ(error_of(arm + "tool: {xyz: [0, 0, 0]}\ntool: {xyz: [0, 0, 1]}\n"),
            "bad.yaml:7:1: robot spec: duplicate key 'tool' (first at line 6, column 1); YAML "
            "would silently use only one of them: remove one");
  EXPECT_NE(error_of(arm + "tool: {xyz: [0, 0, 1e7]}\n")
                .find("bad.yaml:6:20: tool: xyz[2] (z): "
                      "'1e7' is too large"),
            std::string::npos);
  EXPECT_NE(error_of(arm + "tool: {xyz: [0, , 0]}\n").find("bad.yaml:6:"), std::string::npos);
}

TEST(ValueGrammar, BareTextTakesWhatASpecTakes) {
  const RobotSpec s = parse_robot_spec_text(
      "name: x\nparameters:\n  off: 0.5\n  ext: 0.2\njoints:\n"
      "  - {type: revolute, theta: off}\n  - {type: prismatic, a: ext}\n",
      "x.yaml");
  const auto R = JointType::Revolute, P = JointType::Prismatic;
  auto value = [&](const std::string& t, JointType type) {
    return read_joint_value(t, type, s.parameters, "--fix q1", nullptr);
  };
  EXPECT_DOUBLE_EQ(value("-90deg", R), -M_PI / 2);
  EXPECT_DOUBLE_EQ(value(" pi/2 ", R), M_PI / 2);
  EXPECT_DOUBLE_EQ(value("3*pi/4", R), 3 * M_PI / 4);
  EXPECT_DOUBLE_EQ(value("-pi", R), -M_PI);  // not reduced: a position, not a DH angle
  EXPECT_DOUBLE_EQ(value("0.25", R), 0.25);
  EXPECT_DOUBLE_EQ(value("-off", R), -0.5);
  EXPECT_DOUBLE_EQ(value("0.1", P), 0.1);
  EXPECT_DOUBLE_EQ(value("-ext", P), -0.2);
  auto error = [&](const std::string& t, JointType type) -> std::pair<std::string, bool> {
    try {
      value(t, type);
    } catch (const ValueError& e) {
      return {e.what(), e.generic()};
    }
    return {"accepted", false};
  };
  // What specs reject, the command line rejects, for the same reasons.
  EXPECT_EQ(error("1.5rad", R).first,
            "--fix q1 is '1.5rad', but plain numbers are already radians: write '1.5' without the "
            "unit (degrees are written '90deg')");
  EXPECT_EQ(error("90°", R).first,
            "--fix q1 has an unknown angle unit '°' in '90°'; write degrees as '90deg', or use "
            "'pi/2' or a number in radians");
  EXPECT_EQ(error("3pi/4", R).first,
            "--fix q1 must be an angle (a number in radians, '90deg', 'pi/2', 'pi') or a "
            "parameter; found '3pi/4' (write '3*pi')");
  EXPECT_EQ(error("100mm", P).first,
            "--fix q1 is '100mm', but lengths are plain numbers in metres: write '0.1' without "
            "the unit");
  EXPECT_EQ(error("90deg", P).first.find("--fix q1 is a length"), 0u);
  for (const char* generic : {"", "ninety", "1.2.3"}) EXPECT_TRUE(error(generic, R).second);
  EXPECT_FALSE(error("pi/0", R).second);
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(read_joint_value("90", R, s.parameters, "--fix q1", &warnings), 90);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("write '90deg'"), std::string::npos) << warnings[0];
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
        dh_arm_model(parse_robot_spec_text("name: x\n" + rest + "joints:\n" + joints, "x.yaml")));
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
