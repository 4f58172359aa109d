// The IK family each arm gets, decided exactly from its model: the robots/ arms and the IK test
// arms, and arms built to sit just off a family (an offset that breaks the wrist's common point,
// a twist that breaks the parallel axes), which must get no closed form and say why.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "ik/free_joint.hpp"
#include "ik/ik_method.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_parser.hpp"
#include "support/cli_run.hpp"
#include "support/random_urdf.hpp"
#include "symbolic/chain.hpp"
#include "urdf/urdf_model.hpp"
#include "urdf/urdf_xml.hpp"

namespace kinegen {
namespace {

IkMethod family_of_model(const ArmModel& model) {
  Ring ring(model);
  const Chain chain = lower_to_chain(model, ring);
  return derive_ik(ring, chain, model);
}
IkMethod family_of_file(const std::string& path) {
  return family_of_model(dh_arm_model(parse_robot_spec_file(path)));
}
IkMethod family_of_text(const std::string& text) {
  return family_of_model(dh_arm_model(parse_robot_spec_text(text, "test.yaml")));
}

TEST(IkFamily, RobotsDirectory) {
  const std::string dir = KINEGEN_ROBOTS_DIR;
  using F = IkMethod::Family;
  const struct {
    const char* robot;
    F family;
    int rank;
  } cases[] = {{"puma560", F::SphericalWrist, 1}, {"rx90", F::SphericalWrist, 1},
               {"ur5", F::ParallelAxes, 0},       {"stanford", F::SphericalWrist, 1},
               {"iiwa7", F::SphericalWrist, 1},  // with q3 free: ik_free_joint.cpp
               {"scara", F::Planar, 0},           {"planar3r", F::Planar, 0},
               {"seed_rrrrrr", F::None, 0},       {"jaco6", F::General6R, 0}};
  for (const auto& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const IkMethod m = family_of_file(dir + "/" + c.robot + ".yaml");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(m.family, c.family) << c.robot << ": " << m.reason;
    EXPECT_EQ(m.position_rank, c.rank) << c.robot;
    EXPECT_EQ(m.family == F::None, !m.reason.empty()) << c.robot;
    EXPECT_EQ(m.max_solutions, m.family == F::None        ? 0
                               : m.family == F::Planar    ? 2
                               : m.family == F::General6R ? 16
                                                          : 8)
        << c.robot;
    EXPECT_LT(s, 1.0) << c.robot << ": the IK derivation took " << s << " s";
  }
}

// A URDF mimic joint moves its master's variable in a second transform (or at another rate): no
// solver takes that, so no arm with one gets an analytic inverse(), whatever its joints' axes, and
// the reason names the joint.
TEST(IkFamily, MimicJointsHaveNoAnalyticInverse) {
  int mimic = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const test::RandomUrdf r = test::random_urdf(seed);
    const ArmModel model = urdf::urdf_arm_model_of(
        urdf::parse_urdf_xml("random_" + std::to_string(seed) + ".urdf", r.text),
        {"base", r.tip, "", 1e-9});
    const IkMethod m = family_of_model(model);
    if (!r.has_mimic) continue;
    ++mimic;
    EXPECT_EQ(m.family, IkMethod::Family::None) << r.text;
    EXPECT_NE(m.reason.find("mimic"), std::string::npos) << m.reason;
  }
  EXPECT_GE(mimic, 5);
}

// Seven joints: the six-joint model with the free joint a parameter, through the same detection.
TEST(IkFamily, FreeJoint) {
  ArmModel iiwa =
      dh_arm_model(parse_robot_spec_file(std::string(KINEGEN_ROBOTS_DIR) + "/iiwa7.yaml"));
  const IkMethod m = family_of_model(iiwa);
  EXPECT_EQ(m.free_joint, 2);
  EXPECT_EQ(m.family, IkMethod::Family::SphericalWrist);
  EXPECT_FALSE(m.first_row_zero);  // axes 1 and 2 meet
  ASSERT_TRUE(m.sub);
  EXPECT_EQ(m.sub->model.dof(), 6);
  // Fixing the elbow q4 leaves shoulder and wrist at a fixed distance (rank 5); the others leave
  // a closed form (a spherical wrist at one end): here the last (each choice costs exact rank
  // checks; ik_free_joint_test checks the rule's choice on the test arm ik_srs).
  for (int j : {3, 6}) {
    iiwa.ik_free_joint = j;
    const IkMethod f = family_of_model(iiwa);
    EXPECT_EQ(f.free_joint, j);
    EXPECT_EQ(f.family == IkMethod::Family::None, j == 3) << j << ": " << f.reason;
  }
  // An offset that breaks the wrist's common point (a6 != 0) and one that breaks the shoulder's
  // (a1 != 0): no joint leaves a closed form, so the general 6R elimination takes the rest.
  const std::string broken = R"(name: broken
convention: standard
joints:
  - {type: revolute, a: 0.05, alpha: -90deg, d: 0.34}
  - {type: revolute, a: 0, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0.4}
  - {type: revolute, a: 0, alpha: -90deg, d: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: 0.4}
  - {type: revolute, a: 0.07, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: 0, d: 0.126}
)";
  const IkMethod b = family_of_text(broken);
  EXPECT_EQ(b.family, IkMethod::Family::General6R) << b.reason;
  EXPECT_NE(b.free_choice.find("no joint leaves a closed-form"), std::string::npos)
      << b.free_choice;
}

TEST(IkFamily, TestArms) {
  const std::string dir = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/";
  const IkMethod p = family_of_file(dir + "ik_pieper.yaml");
  EXPECT_EQ(p.family, IkMethod::Family::SphericalWrist);
  EXPECT_EQ(p.position_rank, 2);  // axes 1 and 2 skew: the quartic case
  EXPECT_EQ(family_of_file(dir + "ik_parallel.yaml").family, IkMethod::Family::ParallelAxes);
  // The general 6R arm (every length and twist a parameter): the elimination, up to 16, derived
  // within the generation budget (< 2 s).
  const auto t0 = std::chrono::steady_clock::now();
  const IkMethod g = family_of_file(dir + "ik_general.yaml");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  EXPECT_EQ(g.family, IkMethod::Family::General6R) << g.reason;
  EXPECT_EQ(g.max_solutions, 16);
  EXPECT_TRUE(g.reason.empty());
  EXPECT_TRUE(family_of_file(std::string(KINEGEN_ROBOTS_DIR) + "/stanford.yaml").prismatic_third);
  EXPECT_FALSE(p.reversed);
  // The families on the reversed chain.
  const IkMethod w = family_of_file(dir + "ik_wrist_first.yaml");
  EXPECT_EQ(w.family, IkMethod::Family::SphericalWrist) << w.reason;
  EXPECT_TRUE(w.reversed);
  EXPECT_EQ(w.position_rank, 2);  // axes 6 and 5 skew
  const IkMethod r = family_of_file(dir + "ik_parallel_35.yaml");
  EXPECT_EQ(r.family, IkMethod::Family::ParallelAxes) << r.reason;
  EXPECT_TRUE(r.reversed);
  EXPECT_EQ(r.parallel_first, 1);
  const IkMethod p13 = family_of_file(dir + "ik_parallel_13.yaml");
  EXPECT_EQ(p13.family, IkMethod::Family::ParallelAxes) << p13.reason;
  EXPECT_FALSE(p13.reversed);
  EXPECT_EQ(p13.parallel_first, 0);
  EXPECT_EQ(p13.max_solutions, 8);
  const IkMethod p46 = family_of_file(dir + "ik_parallel_46.yaml");
  EXPECT_EQ(p46.family, IkMethod::Family::ParallelAxes) << p46.reason;
  EXPECT_TRUE(p46.reversed);
  EXPECT_EQ(p46.parallel_first, 0);
  EXPECT_NE(p46.method.find("joints 4-6 parallel"), std::string::npos) << p46.method;
  const IkMethod cyl = family_of_file(dir + "ik_cylindrical.yaml");
  EXPECT_EQ(cyl.family, IkMethod::Family::SphericalWrist) << cyl.reason;
  EXPECT_EQ(cyl.prismatic_position, 2);
  EXPECT_EQ(cyl.max_solutions, 4);
  const IkMethod gantry = family_of_file(dir + "ik_gantry.yaml");
  EXPECT_EQ(gantry.family, IkMethod::Family::SphericalWrist) << gantry.reason;
  EXPECT_EQ(gantry.prismatic_position, 3);
  EXPECT_EQ(gantry.max_solutions, 2);
  const IkMethod five_w = family_of_file(dir + "ik_five_wrist.yaml");
  EXPECT_EQ(five_w.family, IkMethod::Family::SphericalWrist) << five_w.reason;
  EXPECT_EQ(five_w.virtual_joint, 1);
  const IkMethod five_p = family_of_file(dir + "ik_five_parallel.yaml");
  EXPECT_EQ(five_p.family, IkMethod::Family::ParallelAxes) << five_p.reason;
  EXPECT_EQ(five_p.virtual_joint, 2);
  // Solved on its controlled rows: axis 1 along base z, the row wz left out.
  EXPECT_EQ(five_p.controlled_axis, 2);
  // The tool point off the meeting point of axes 4 and 5: the whole pose.
  EXPECT_EQ(five_w.controlled_axis, -1);
  const IkMethod five_r = family_of_file(dir + "ik_five_wrist_rows.yaml");
  EXPECT_EQ(five_r.family, IkMethod::Family::SphericalWrist) << five_r.reason;
  EXPECT_EQ(five_r.controlled_axis, 2);
  EXPECT_EQ(five_r.max_solutions, 8);
}

const char* kWrist = R"(name: w
convention: standard
parameters: {a2: 0.4, d4: 0.4}
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: d4}
  - {type: revolute, a: A5, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: 0, d: 0.1}
task_rows: [vx, vy, vz, wx, wy, wz]
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(IkFamily, JustOffTheFamily) {
  const IkMethod on = family_of_text(with(kWrist, "A5", "0"));
  EXPECT_EQ(on.family, IkMethod::Family::SphericalWrist);
  EXPECT_EQ(on.position_rank, 1);
  EXPECT_FALSE(on.first_row_zero);  // joints 1 and 2 meet
  // a5 != 0: axes 5 and 6 no longer meet axis 4's point.
  // Off the closed-form families, six revolute joints get the general 6R method (issue 15),
  // whose description keeps the closed-form detector's reason.
  const IkMethod off = family_of_text(with(kWrist, "A5", "0.01"));
  EXPECT_EQ(off.family, IkMethod::Family::General6R);
  EXPECT_NE(off.method.find("no spherical wrist"), std::string::npos) << off.method;
  // A parameter offset is off the family for every value but 0, so the exact test says no too.
  const IkMethod param = family_of_text(
      with(with(kWrist, "A5", "a5"), "{a2: 0.4, d4: 0.4}", "{a2: 0.4, d4: 0.4, a5: 0}"));
  EXPECT_EQ(param.family, IkMethod::Family::General6R);
}

const char* kParallel13 = R"(name: p13
convention: standard
parameters: {a1: 0.4, a2: 0.35}
joints:
  - {type: revolute, a: a1, alpha: ALPHA1, d: 0.1}
  - {type: revolute, a: a2, alpha: 0, d: 0}
  - {type: revolute, a: 0.05, alpha: 90deg, d: 0.1}
  - {type: revolute, a: 0.02, alpha: -90deg, d: 0.1}
  - {type: revolute, a: A5, alpha: 90deg, d: 0.1}
  - {type: revolute, a: 0, alpha: 0, d: 0.1}
task_rows: [vx, vy, vz, wx, wy, wz]
)";

// Joints 1-3 parallel with axes 5 and 6 meeting; off it by an offset a5 (axes 5 and 6 skew) or
// a twist of 1 degree between axes 1 and 2.
TEST(IkFamily, Parallel13JustOffTheFamily) {
  const IkMethod on = family_of_text(with(with(kParallel13, "A5", "0"), "ALPHA1", "0"));
  EXPECT_EQ(on.family, IkMethod::Family::ParallelAxes) << on.reason;
  EXPECT_EQ(on.parallel_first, 0);
  EXPECT_FALSE(on.reversed);
  const IkMethod skew = family_of_text(with(with(kParallel13, "A5", "0.01"), "ALPHA1", "0"));
  EXPECT_EQ(skew.family, IkMethod::Family::General6R);
  EXPECT_NE(skew.method.find("joints 1-3 are parallel, but the axes of joints 5 and 6 do not meet"),
            std::string::npos)
      << skew.method;
  const IkMethod tilted = family_of_text(with(with(kParallel13, "A5", "0"), "ALPHA1", "1deg"));
  EXPECT_EQ(tilted.family, IkMethod::Family::General6R) << tilted.method;
}

const char* kSlides = R"(name: sl
convention: standard
parameters: {d4: 0.1}
joints:
  - {type: JOINT1, a: 0.05, alpha: ALPHA1, d: 0, theta: 0}
  - {type: prismatic, a: 0.04, alpha: -90deg, d: 0, theta: THETA2}
  - {type: prismatic, a: 0.03, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: d4}
  - {type: revolute, a: A5, alpha: -90deg, d: 0}
  - {type: revolute, a: 0, alpha: 0, d: 0.08}
task_rows: [vx, vy, vz, wx, wy, wz]
)";

std::string slides(const std::string& joint1, const std::string& alpha1, const std::string& theta2,
                   const std::string& a5) {
  return with(with(with(with(kSlides, "JOINT1", joint1), "ALPHA1", alpha1), "THETA2", theta2), "A5",
              a5);
}

// Prismatic position joints: a gantry (three slides spanning space) and a cylindrical arm (a turn
// and two slides), each with a spherical wrist; just off: slides in one plane, the two slides of
// the cylindrical arm both normal to axis 1, a wrist whose axes miss one point, a slide after the
// wrist's first joint.
TEST(IkFamily, PrismaticPositionJoints) {
  using F = IkMethod::Family;
  const IkMethod gantry = family_of_text(slides("prismatic", "-90deg", "90deg", "0"));
  EXPECT_EQ(gantry.family, F::SphericalWrist) << gantry.reason;
  EXPECT_EQ(gantry.prismatic_position, 3);
  const IkMethod flat = family_of_text(slides("prismatic", "-90deg", "0", "0"));
  EXPECT_EQ(flat.family, F::None);
  EXPECT_NE(flat.reason.find("one plane"), std::string::npos) << flat.reason;
  const IkMethod cyl = family_of_text(slides("revolute", "0", "0", "0"));
  EXPECT_EQ(cyl.family, F::SphericalWrist) << cyl.reason;
  EXPECT_EQ(cyl.prismatic_position, 2);
  EXPECT_EQ(cyl.max_solutions, 4);
  // Joint 1 about z, both slides horizontal (along -y and -x): no vertical reach.
  const IkMethod level = family_of_text(slides("revolute", "90deg", "90deg", "0"));
  EXPECT_EQ(level.family, F::None);
  EXPECT_NE(level.reason.find("do not span"), std::string::npos) << level.reason;
  const IkMethod skew = family_of_text(slides("revolute", "0", "0", "0.01"));
  EXPECT_EQ(skew.family, F::None);
  EXPECT_NE(skew.reason.find("no spherical wrist"), std::string::npos) << skew.reason;
  const IkMethod late = family_of_text(with(slides("revolute", "0", "0", "0"),
                                            "{type: revolute, a: 0, alpha: 90deg, d: d4}",
                                            "{type: prismatic, a: 0, alpha: 90deg, d: 0}"));
  EXPECT_EQ(late.family, F::None);
  EXPECT_NE(late.reason.find("joint 4 is prismatic"), std::string::npos) << late.reason;
  // No general method with prismatic joints: the reason points at the numeric solver.
  EXPECT_NE(late.reason.find("kinegen::runtime::IkSolver"), std::string::npos) << late.reason;
}

const char* kFive = R"(name: five
convention: standard
joints:
  - {type: revolute, a: 0.05, alpha: 90deg, d: 0.3}
  - {type: revolute, a: 0.4, alpha: ALPHA2, d: 0}
  - {type: revolute, a: 0.04, alpha: 90deg, d: 0}
  - {type: revolute, a: A4, alpha: -90deg, d: 0.35}
  - {type: revolute, a: 0, alpha: 0, d: 0.08}
task_rows: ROWS
)";

// Five revolute joints on five task rows: axes 4 and 5 meeting (a4 = 0), or joints 2-4 parallel
// (not in this arm: joint 3 twists by 90 degrees); off it
// with a4 != 0, and with four task rows for five joints.
TEST(IkFamily, FiveJointArms) {
  using F = IkMethod::Family;
  auto five = [](const std::string& alpha2, const std::string& a4, const std::string& rows) {
    return family_of_text(with(with(with(kFive, "ALPHA2", alpha2), "A4", a4), "ROWS", rows));
  };
  const IkMethod on = five("0", "0", "[vx, vy, vz, wx, wy]");
  EXPECT_EQ(on.family, F::SphericalWrist) << on.reason;
  EXPECT_EQ(on.virtual_joint, 1);
  const IkMethod off = five("0", "0.01", "[vx, vy, vz, wx, wy]");
  EXPECT_EQ(off.family, F::None);
  EXPECT_NE(off.reason.find("axes 4 and 5 meet or joints 2-4 are parallel"), std::string::npos)
      << off.reason;
  // Four task rows for five joints: no square problem.
  EXPECT_EQ(five("0", "0", "[vx, vy, vz, wz]").family, F::None);
  // The tool point (d5 = 0.08 along axis 5) is off the meeting point: the whole pose, whichever
  // angular row is left out; a linear row left out: the whole pose too.
  EXPECT_EQ(on.controlled_axis, -1);
  EXPECT_EQ(five("0", "0", "[vx, vy, vz, wy, wz]").controlled_axis, -1);
  EXPECT_EQ(five("0", "0", "[vx, vy, wx, wy, wz]").controlled_axis, -1);
}

// Axes 4 and 5 meeting at the tool point: the controlled rows, the base axis of the angular row
// left out; not where a linear row is left out.
TEST(IkFamily, FiveJointControlledRows) {
  auto five = [](const std::string& rows) {
    std::string t = with(with(with(kFive, "ALPHA2", "0"), "A4", "0"), "ROWS", rows);
    const std::string d5 = "d: 0.08}";
    t.replace(t.rfind(d5), d5.size(), "d: 0}");
    return family_of_text(t);
  };
  EXPECT_EQ(five("[vx, vy, vz, wx, wy]").controlled_axis, 2);
  EXPECT_EQ(five("[vx, vy, vz, wx, wz]").controlled_axis, 1);
  EXPECT_EQ(five("[vx, vy, vz, wy, wz]").controlled_axis, 0);
  const IkMethod lin = five("[vx, vy, wx, wy, wz]");
  EXPECT_EQ(lin.controlled_axis, -1);
  EXPECT_EQ(lin.virtual_joint, 1);
}

const char* kPlanar = R"(name: pl
convention: standard
parameters: {L1: 0.4, L2: 0.3}
joints:
  - {type: revolute, a: L1, alpha: 0, d: 0}
  - {type: revolute, a: L2, alpha: ALPHA, d: 0}
  - {type: JOINT3, a: A3, alpha: 0, d: 0}
task_rows: ROWS
)";

std::string planar(const std::string& alpha, const std::string& joint3, const std::string& a3,
                   const std::string& rows) {
  return with(with(with(with(kPlanar, "ALPHA", alpha), "JOINT3", joint3), "A3", a3), "ROWS", rows);
}

TEST(IkFamily, PlanarArms) {
  using F = IkMethod::Family;
  const IkMethod on = family_of_text(planar("0", "revolute", "0.2", "[vx, vy, wz]"));
  EXPECT_EQ(on.family, F::Planar) << on.reason;
  EXPECT_EQ(on.plane_axis, 2);
  EXPECT_EQ(on.prismatic_joint, -1);
  EXPECT_EQ(on.max_solutions, 2);
  // The task rows must be the ones the planar motion controls, in any order.
  EXPECT_EQ(family_of_text(planar("0", "revolute", "0.2", "[wz, vy, vx]")).family, F::Planar);
  EXPECT_EQ(family_of_text(planar("0", "revolute", "0.2", "[vx, vz, wz]")).family, F::None);
  // A twist of 1 degree: the axes are no longer parallel.
  const IkMethod tilted = family_of_text(planar("1deg", "revolute", "0.2", "[vx, vy, wz]"));
  EXPECT_EQ(tilted.family, F::None);
  EXPECT_NE(tilted.reason.find("planar arm"), std::string::npos) << tilted.reason;
  // Two revolute joints and a prismatic one: too few angles for the plane and its rotation.
  EXPECT_EQ(family_of_text(planar("0", "prismatic", "0", "[vx, vy, vz]")).family, F::None);
  // A third axis on the second: the planar 2R degenerates.
  const IkMethod coincide =
      family_of_text(with(planar("0", "revolute", "0.2", "[vx, vy, wz]"), "a: L2", "a: 0"));
  EXPECT_EQ(coincide.family, F::None);
  EXPECT_NE(coincide.reason.find("coincide"), std::string::npos) << coincide.reason;
}

// Four joints on vx vy vz wz: with a revolute axis off base z there is no closed form, and the
// reason's rate of a tool column's heading is checked against a central difference of that
// heading under random rotations.
TEST(IkFamily, FourJointYawRows) {
  using F = IkMethod::Family;
  const char* palletizer = R"(name: pal
convention: standard
parameters: {d1: 0.4, a2: 0.5, a3: 0.45, a4: 0.1}
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: 0}
  - {type: revolute, a: a3, alpha: 0, d: 0}
  - {type: revolute, a: a4, alpha: AL4, d: 0}
task_rows: [vx, vy, vz, wz]
)";
  for (const char* al4 : {"0", "-90deg"}) {
    const IkMethod off = family_of_text(with(palletizer, "AL4", al4));
    EXPECT_EQ(off.family, F::None) << al4;
    EXPECT_NE(off.reason.find("four joints on vx vy vz wz"), std::string::npos) << off.reason;
    EXPECT_NE(off.reason.find("the axis of joint 2 is not"), std::string::npos) << off.reason;
  }
  // The same arm with the angular row wx names base x, whose axis 1 is not parallel to.
  const IkMethod wx = family_of_text(with(with(palletizer, "AL4", "0"), "wz]", "wx]"));
  EXPECT_NE(wx.reason.find("the axis of joint 1 is not"), std::string::npos) << wx.reason;
  // robots/scara.yaml (every revolute axis along z) keeps the planar family: RobotsDirectory.
  // The prismatic joint at 30 degrees to z: the planar family still; level, none.
  const IkMethod skew = family_of_file(KINEGEN_SOURCE_DIR "/tests/robots/ik_skew_scara.yaml");
  EXPECT_EQ(skew.family, F::Planar) << skew.reason;
  EXPECT_TRUE(skew.prismatic_inclined);
  EXPECT_EQ(skew.prismatic_joint, 2);
  EXPECT_EQ(family_of_text(R"(name: lvl
convention: standard
parameters: {L1: 0.35, L2: 0.3}
joints:
  - {type: revolute, a: L1, alpha: 0, d: 0.2}
  - {type: revolute, a: L2, alpha: 90deg, d: 0}
  - {type: prismatic, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 0, d: 0.1}
task_rows: [vx, vy, vz, wz]
)")
                .family,
            F::None);

  std::mt19937 rng(1414);
  std::uniform_real_distribution<double> u(-1, 1);
  using V = std::array<double, 3>;
  auto rotate = [](const V& w, double t, const V& c) {  // Rodrigues: exp(t [w]x) c
    const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), a = n * t;
    const V k{w[0] / n, w[1] / n, w[2] / n};
    const V kc{k[1] * c[2] - k[2] * c[1], k[2] * c[0] - k[0] * c[2], k[0] * c[1] - k[1] * c[0]};
    const double kd = k[0] * c[0] + k[1] * c[1] + k[2] * c[2];
    V r;
    for (int i = 0; i < 3; ++i)
      r[i] = c[i] * std::cos(a) + kc[i] * std::sin(a) + k[i] * kd * (1 - std::cos(a));
    return r;
  };
  double worst = 0;
  for (int sample = 0; sample < 300; ++sample) {
    const int ax = sample % 3, i = (ax + 1) % 3, j = (ax + 2) % 3;
    const V w{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    if (c[i] * c[i] + c[j] * c[j] < 0.05) continue;
    auto heading = [&](const V& v) { return std::atan2(v[j], v[i]); };
    const double h = 1e-5;
    double diff = heading(rotate(w, h, c)) - heading(rotate(w, -h, c));
    diff = std::remainder(diff, 2 * M_PI) / (2 * h);
    const double wc = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
    const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const double formula = w[ax] - c[ax] * (wc - w[ax] * c[ax]) / (cc - c[ax] * c[ax]);
    worst = std::max(worst, std::fabs(diff - formula));
  }
  EXPECT_LT(worst, 1e-6);
}

// What `kinegen analyze` states: the JSON key inverse_kinematics and the text section.
TEST(IkFamily, AnalyzeReportsIt) {
  using test::CliResult;
  using test::run_kinegen;
  const CliResult ur5 = run_kinegen("analyze robots/ur5.yaml --format json --quiet");
  ASSERT_EQ(ur5.status, 0) << ur5.err;
  const auto ik = nlohmann::json::parse(ur5.out).at("inverse_kinematics");
  EXPECT_EQ(ik.at("family"), "three parallel axes");
  EXPECT_EQ(ik.at("max_solutions"), 8);
  EXPECT_NE(ik.at("method"), "none");
  EXPECT_FALSE(ik.contains("reason"));
  const CliResult planar = run_kinegen("analyze robots/planar3r.yaml --format json --quiet");
  ASSERT_EQ(planar.status, 0) << planar.err;
  const auto pl = nlohmann::json::parse(planar.out).at("inverse_kinematics");
  EXPECT_EQ(pl.at("family"), "planar");
  EXPECT_EQ(pl.at("max_solutions"), 2);
  const CliResult skew =
      run_kinegen("analyze tests/robots/ik_skew_scara.yaml --format json --quiet");
  ASSERT_EQ(skew.status, 0) << skew.err;
  const auto sk = nlohmann::json::parse(skew.out).at("inverse_kinematics");
  EXPECT_EQ(sk.at("family"), "planar");
  EXPECT_EQ(sk.at("max_solutions"), 2);
  EXPECT_NE(sk.at("method").get<std::string>().find("a prismatic joint at an angle to it"),
            std::string::npos);
  const CliResult seed = run_kinegen("analyze robots/seed_rrrrrr.yaml --format json --quiet");
  ASSERT_EQ(seed.status, 0) << seed.err;
  const auto none = nlohmann::json::parse(seed.out).at("inverse_kinematics");
  EXPECT_EQ(none.at("method"), "none");
  EXPECT_EQ(none.at("max_solutions"), 0);
  EXPECT_FALSE(none.at("reason").get<std::string>().empty());
  EXPECT_FALSE(none.contains("free_joints"));
  // Seven joints: the free joint the rule picks, and --ik-free.
  const CliResult iiwa = run_kinegen("analyze robots/iiwa7.yaml --format json --quiet");
  ASSERT_EQ(iiwa.status, 0) << iiwa.err;
  const auto free = nlohmann::json::parse(iiwa.out).at("inverse_kinematics");
  EXPECT_EQ(free.at("family"), "spherical wrist");
  EXPECT_EQ(free.at("max_solutions"), 8);
  EXPECT_EQ(free.at("free_joints"), nlohmann::json::array({"q3"}));
  EXPECT_EQ(free.at("free_joint_indices"), nlohmann::json::array({2}));
  EXPECT_NE(free.at("free_joint_choice").get<std::string>().find("not q4"), std::string::npos);
  const CliResult q4 = run_kinegen("analyze robots/iiwa7.yaml --ik-free q4 --format json --quiet");
  ASSERT_EQ(q4.status, 0) << q4.err;
  const auto elbow = nlohmann::json::parse(q4.out).at("inverse_kinematics");
  EXPECT_EQ(elbow.at("method"), "none");
  EXPECT_EQ(elbow.at("free_joints"), nlohmann::json::array({"q4"}));
  EXPECT_NE(elbow.at("reason").get<std::string>().find("generic rank below 6"), std::string::npos);
  const CliResult iiwa_text = run_kinegen("analyze robots/iiwa7.yaml --quiet");
  EXPECT_NE(iiwa_text.out.find("free joint q3:"), std::string::npos);
  const CliResult bad = run_kinegen("analyze robots/iiwa7.yaml --ik-free q9 --quiet");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("the joints of iiwa7 are q1, q2, q3, q4, q5, q6, q7"), std::string::npos)
      << bad.err;
  // generate --ik-free overrides the rule; an invalid choice writes nothing.
  const test::TempDir out;
  const CliResult q5 = run_kinegen("generate robots/iiwa7.yaml --ik-free q5 -q -o " +
                                   test::shell_quote(out.path.string()));
  ASSERT_EQ(q5.status, 0) << q5.err;
  const std::string header = test::read_file(out.path / "kinegen/robots/iiwa7.hpp");
  EXPECT_NE(header.find("inline constexpr int ik_free_joints[] = {4};"), std::string::npos);
  EXPECT_NE(header.find("int inverse(const S* T, const S* free, const Params& p, S* q) {"),
            std::string::npos);
  const test::TempDir untouched;
  const CliResult wrong = run_kinegen("generate robots/iiwa7.yaml --ik-free elbow -q -o " +
                                      test::shell_quote(untouched.path.string()));
  EXPECT_EQ(wrong.status, 2);
  EXPECT_TRUE(untouched.empty());
  const CliResult six = run_kinegen("analyze robots/puma560.yaml --ik-free q3 --quiet");
  EXPECT_EQ(six.status, 2);
  EXPECT_NE(six.err.find("seven joints"), std::string::npos) << six.err;
  const CliResult text = run_kinegen("analyze robots/puma560.yaml --quiet");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Inverse kinematics"), std::string::npos);
  EXPECT_NE(text.out.find("closed form (spherical wrist), at most 8 solutions"), std::string::npos);
}

}  // namespace
}  // namespace kinegen
