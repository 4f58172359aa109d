// URDF input (issue 13): FK and J of the imported model against a KDL chain built from urdfdom's
// reading of the same file (support/urdf_kdl.hpp), for the real robots of ../shared/urdf and
// for seeded random URDFs; snapping decisions; the chain the importer chose.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analysis/analysis.hpp"
#include "support/model_kinematics.hpp"
#include "support/random_urdf.hpp"
#include "support/urdf_kdl.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_eval.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_model.hpp"

namespace kinegen {
namespace {

using test::ModelKinematics;

// Max |kinegen - KDL| over FK and J at `trials` random configurations.
double max_difference(const ModelKinematics& k, const test::KdlArm& kdl, unsigned seed,
                      int trials = 20) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), slide(-0.5, 0.5);
  double worst = 0;
  const int n = k.model.dof();
  for (int t = 0; t < trials; ++t) {
    std::vector<double> q(n);
    for (int j = 0; j < n; ++j)
      q[j] = k.model.joints[j].type == JointType::Prismatic ? slide(rng) : angle(rng);
    const auto slots = k.eval.slots(q);
    const KDL::Frame f = kdl.forward(q);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        worst =
            std::max(worst, std::abs(NumericEvaluator::eval(k.T[4 * r + c], slots) - f.M(r, c)));
      worst = std::max(worst, std::abs(NumericEvaluator::eval(k.T[4 * r + 3], slots) - f.p(r)));
    }
    const auto J = kdl.jacobian(q);
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < n; ++j)
        worst = std::max(worst, std::abs(NumericEvaluator::eval(k.J[r * n + j], slots) - J[r][j]));
  }
  return worst;
}

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

std::string shared(const std::string& file) {
  return std::string(KINEGEN_SHARED_URDF_DIR) + "/" + file;
}

struct ChainCase {
  std::string file, base, tip;
  int dof;
};

void PrintTo(const ChainCase& c, std::ostream* os) {
  *os << c.file << " " << c.base << " -> " << c.tip;
}

std::vector<ChainCase> shared_chains() {
  std::ifstream in(shared("chains.json"));
  const auto j = nlohmann::json::parse(in);
  std::vector<ChainCase> out;
  for (const auto& c : j["chains"]) out.push_back({c["file"], c["base"], c["tip"], c["dof"]});
  return out;
}

class UrdfSharedChain : public ::testing::TestWithParam<ChainCase> {};

// Default settings: the snapped model equals the literal file to the file's own precision.
TEST_P(UrdfSharedChain, SnappedMatchesKdlToTheFilesPrecision) {
  const ChainCase& c = GetParam();
  const test::KdlArm kdl(shared(c.file), c.base, c.tip);
  const ModelKinematics snapped(urdf::urdf_arm_model(shared(c.file), {c.base, c.tip, "", 1e-9}));
  ASSERT_EQ(snapped.model.dof(), c.dof);
  ASSERT_EQ(kdl.dof, c.dof);
  const double d = max_difference(snapped, kdl, 17);
  EXPECT_LT(d, 1e-9);
  RecordProperty("max_difference", sci(d));
}

std::string chain_name(const ::testing::TestParamInfo<ChainCase>& i) {
  std::string s =
      i.param.file.substr(0, i.param.file.find('.')) + "_" + i.param.tip + "_from_" + i.param.base;
  for (char& ch : s)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Chains, UrdfSharedChain, ::testing::ValuesIn(shared_chains()), chain_name);

// --snap 0: every value as written, exactly; the model equals urdfdom + KDL to round-off, on the
// chains whose literal values keep the symbolic FK small. Panda, iiwa and Kinova
// write each twist as a 16-digit decimal: unsnapped, every one is a constant (cos, sin) pair and
// their FK alone takes 15 s to minutes (the snapped chains are checked above).
std::vector<ChainCase> literal_chains() {
  std::vector<ChainCase> out;
  for (const auto& c : shared_chains())
    if (c.file == "ur5.urdf" || c.file == "pr2.urdf" || c.file == "abb_irb2400.urdf" ||
        c.file == "rrrp.urdf")
      out.push_back(c);
  return out;
}
class UrdfLiteralChain : public UrdfSharedChain {};
TEST_P(UrdfLiteralChain, LiteralMatchesKdlToRoundOff) {
  const ChainCase& c = GetParam();
  const test::KdlArm kdl(shared(c.file), c.base, c.tip);
  const ModelKinematics literal(urdf::urdf_arm_model(shared(c.file), {c.base, c.tip, "", 0}));
  EXPECT_TRUE(literal.model.imported->snapped.empty());
  const double d = max_difference(literal, kdl, 18);
  EXPECT_LT(d, 1e-12);
  RecordProperty("max_difference", sci(d));
}
INSTANTIATE_TEST_SUITE_P(Chains, UrdfLiteralChain, ::testing::ValuesIn(literal_chains()),
                         chain_name);

TEST(UrdfSharedChains, TheChainIsReported) {
  const ArmModel ur5 = urdf::urdf_arm_model(shared("ur5.urdf"), {"base", "tool0", "", 1e-9});
  ASSERT_TRUE(ur5.imported);
  const ImportedChain& c = *ur5.imported;
  EXPECT_EQ(c.base, "base");
  EXPECT_EQ(c.tip, "tool0");
  EXPECT_EQ(c.climbed, std::vector<std::string>{"base_link-base_fixed_joint"});
  EXPECT_EQ(c.folded_fixed, std::vector<std::string>{"wrist_3_link-tool0_fixed_joint"});
  EXPECT_EQ(ur5.name, "ur5");
  EXPECT_EQ(ur5.joints[0].name, "shoulder_pan_joint");
  EXPECT_EQ(ur5.joints[0].limits->first, -6.28318530718);
  // The yaw of -pi in base_link-base_fixed_joint is written -3.14159265359 (1e-12 off).
  bool yaw_pi = false;
  for (const auto& s : c.snapped) yaw_pi |= s.exact == "pi" && s.written == "-3.14159265359";
  EXPECT_TRUE(yaw_pi);
  const ArmModel pr2 =
      urdf::urdf_arm_model(shared("pr2.urdf"), {"base_link", "r_gripper_tool_frame", "", 1e-9});
  EXPECT_EQ(pr2.joints[0].type, JointType::Prismatic);
  EXPECT_GT(pr2.imported->ignored_joints.size(), 50u);
  EXPECT_FALSE(pr2.imported->folded_fixed.empty());
}

double product(const Ring& ring, const RingFactorization& f, const std::vector<double>& q) {
  double x = f.sign;
  for (const auto& g : f.factors) x *= std::pow(ring.evaluate(g.expr, q), g.power);
  return x;
}

Eigen::MatrixXd kdl_matrix(const test::KdlArm& kdl, const std::vector<double>& q) {
  const auto J = kdl.jacobian(q);
  Eigen::MatrixXd m(6, kdl.dof);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < kdl.dof; ++c) m(r, c) = J[r][c];
  return m;
}

// The full analysis of the URDF arms with 6 and 7 joints: the factored det J (6 joints) and each
// locked-joint determinant (7 joints) equal the determinants of KDL's J (without that column).
class UrdfSquareOrSevenChain : public UrdfSharedChain {};
TEST_P(UrdfSquareOrSevenChain, FactoredDeterminantsMatchKdl) {
  const ChainCase& c = GetParam();
  const test::KdlArm kdl(shared(c.file), c.base, c.tip);
  const Analysis a =
      analyze(urdf::urdf_arm_model(shared(c.file), {c.base, c.tip, "", 1e-9}), {true});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), slide(0.0, 0.3);
  for (int t = 0; t < 5; ++t) {
    std::vector<double> q(c.dof);
    for (int j = 0; j < c.dof; ++j)
      q[j] = a.model.joints[j].type == JointType::Prismatic ? slide(rng) : angle(rng);
    const Eigen::MatrixXd J = kdl_matrix(kdl, q);
    if (c.dof == 6) {
      ASSERT_TRUE(a.square);
      const double d = J.determinant();
      EXPECT_NEAR(product(*a.ring, a.factorization, q), d, 1e-9 * std::max(1.0, std::abs(d)));
      continue;
    }
    ASSERT_TRUE(a.rank_drop);
    ASSERT_EQ(a.rank_drop->locked.size(), 7u);
    for (const auto& lj : a.rank_drop->locked) {
      Eigen::MatrixXd m(6, 6);
      for (int k = 0, col = 0; k < 7; ++k)
        if (k != lj.joint) m.col(col++) = J.col(k);
      const double d = m.determinant();
      EXPECT_NEAR(product(*a.ring, lj.det, q), d, 1e-9 * std::max(1.0, std::abs(d))) << lj.joint;
    }
  }
}

std::vector<ChainCase> chains_of_6_or_7() {
  std::vector<ChainCase> out;
  for (const auto& c : shared_chains())
    if (c.dof == 6 || c.dof == 7) out.push_back(c);
  return out;
}
INSTANTIATE_TEST_SUITE_P(Chains, UrdfSquareOrSevenChain, ::testing::ValuesIn(chains_of_6_or_7()),
                         chain_name);

TEST(UrdfRandomArms, MatchKdl) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("kinegen_urdf_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  int mimic = 0, odd_axis = 0, prismatic = 0;
  double worst = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const test::RandomUrdf r = test::random_urdf(seed);
    const std::string path = (dir / ("random_" + std::to_string(seed) + ".urdf")).string();
    std::ofstream(path) << r.text;
    SCOPED_TRACE(path + "\n" + r.text);
    const ModelKinematics k(urdf::urdf_arm_model(path, {"base", r.tip, "", 1e-9}));
    const test::KdlArm kdl(path, "base", r.tip);
    ASSERT_EQ(k.model.dof(), r.dof);
    const double d = max_difference(k, kdl, seed, 10);
    EXPECT_LT(d, 1e-12);
    worst = std::max(worst, d);
    mimic += r.has_mimic;
    odd_axis += r.has_odd_axis;
    for (const auto& j : k.model.joints) prismatic += j.type == JointType::Prismatic;
  }
  // The generator really produced what the test is about.
  EXPECT_GE(mimic, 5);
  EXPECT_GE(odd_axis, 5);
  EXPECT_GE(prismatic, 10);
  RecordProperty("max_difference", sci(worst));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kinegen
