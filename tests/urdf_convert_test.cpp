// kinegen convert (issue 13, DH extraction): URDF -> DH spec -> the spec parser -> the runtime's
// numeric DH reference (which shares no code with the generator), against the URDF arm model's
// symbolic FK and J and against a KDL chain built from urdfdom's reading of the file; the factored
// det J of the URDF model against the DH spec's, factor by factor; and the verb through the real
// binary (exit codes, nothing written on bad input).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <kinegen/runtime/reference.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analysis/analysis.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_parser.hpp"
#include "support/cli_run.hpp"
#include "support/model_kinematics.hpp"
#include "support/random_urdf.hpp"
#include "support/spec_table.hpp"
#include "support/urdf_kdl.hpp"
#include "symbolic/canonical.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_eval.hpp"
#include "urdf/dh_extraction.hpp"
#include "urdf/dh_spec_writer.hpp"
#include "urdf/urdf_error.hpp"
#include "urdf/urdf_model.hpp"

namespace kinegen {
namespace {

namespace fs = std::filesystem;

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() / ("kinegen_convert_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}
struct RemoveWorkDir {
  ~RemoveWorkDir() { fs::remove_all(work_dir()); }
} remove_work_dir;

std::string shared(const std::string& file) {
  return std::string(KINEGEN_SHARED_URDF_DIR) + "/" + file;
}

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

using test::ModelKinematics;

// The DH spec written for `model`, read back from its file by the spec parser.
struct Converted {
  urdf::DhExtraction dh;
  std::string path, text;
  test::SpecTable table;
};

Converted convert(const ArmModel& model, Convention convention, const std::string& name) {
  Converted c;
  c.dh = urdf::extract_dh(model, convention);
  c.text = urdf::dh_spec_text(model, c.dh, name + ".urdf", {});
  c.path = (work_dir() / (name + ".yaml")).string();
  std::ofstream(c.path) << c.text;
  c.table = test::spec_table(c.path);
  return c;
}

std::vector<double> random_q(const ArmModel& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-3.1, 3.1), slide(-0.5, 0.5);
  std::vector<double> q(m.dof());
  for (int j = 0; j < m.dof(); ++j)
    q[j] = m.joints[j].type == JointType::Prismatic ? slide(rng) : angle(rng);
  return q;
}

// Max |difference| of FK and J between the model (symbolic core) and the DH table (runtime
// reference) over `trials` configurations of `seed`.
double max_difference(const ModelKinematics& k, const runtime::DhTable& table, unsigned seed,
                      int trials = 20) {
  std::mt19937_64 rng(seed);
  double worst = 0;
  const int n = k.model.dof();
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> q = random_q(k.model, rng);
    const auto slots = k.eval.slots(q);
    const Eigen::Matrix4d T = runtime::forward(table, q.data());
    const Eigen::MatrixXd J = runtime::jacobian(table, q.data());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(k.fk(slots, r, c) - T(r, c)));
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < n; ++j) worst = std::max(worst, std::abs(k.jac(slots, r, j) - J(r, j)));
  }
  return worst;
}

// The same against the KDL chain of urdfdom's reading of the file.
double max_difference(const test::KdlArm& kdl, const ArmModel& m, const runtime::DhTable& table,
                      unsigned seed, int trials = 20) {
  std::mt19937_64 rng(seed);
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> q = random_q(m, rng);
    const KDL::Frame f = kdl.forward(q);
    const auto Jk = kdl.jacobian(q);
    const Eigen::Matrix4d T = runtime::forward(table, q.data());
    const Eigen::MatrixXd J = runtime::jacobian(table, q.data());
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(f.M(r, c) - T(r, c)));
      worst = std::max(worst, std::abs(f.p(r) - T(r, 3)));
    }
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < m.dof(); ++j) worst = std::max(worst, std::abs(Jk[r][j] - J(r, j)));
  }
  return worst;
}

struct ChainCase {
  std::string file, base, tip;
  int dof;
  Convention convention;
};

void PrintTo(const ChainCase& c, std::ostream* os) {
  *os << c.file << " " << c.base << " -> " << c.tip
      << (c.convention == Convention::Standard ? " standard" : " modified");
}

std::vector<ChainCase> shared_chains() {
  std::ifstream in(shared("chains.json"));
  const auto j = nlohmann::json::parse(in);
  std::vector<ChainCase> out;
  for (const auto& c : j["chains"])
    for (Convention conv : {Convention::Standard, Convention::Modified})
      out.push_back({c["file"], c["base"], c["tip"], c["dof"], conv});
  return out;
}

std::string chain_name(const ::testing::TestParamInfo<ChainCase>& i) {
  std::string s = i.param.file.substr(0, i.param.file.find('.')) + "_" + i.param.tip + "_from_" +
                  i.param.base +
                  (i.param.convention == Convention::Standard ? "_standard" : "_modified");
  for (char& ch : s)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class ConvertSharedChain : public ::testing::TestWithParam<ChainCase> {};

// The DH spec of every chain of ../shared/urdf equals the URDF model to round-off, and the literal
// file (KDL) to the file's own precision; every value of these arms is exact.
TEST_P(ConvertSharedChain, DhSpecEqualsTheUrdfModel) {
  const ChainCase& c = GetParam();
  const ArmModel m = urdf::urdf_arm_model(shared(c.file), {c.base, c.tip, "", 1e-9});
  const Converted dh = convert(m, c.convention, chain_name({c, 0}));
  ASSERT_EQ(static_cast<int>(dh.table.rows.size()), c.dof);
  EXPECT_TRUE(dh.dh.exact) << dh.text;
  const ModelKinematics k(m);
  const double d = max_difference(k, dh.table.table(), 21);
  EXPECT_LT(d, 1e-12) << dh.text;
  const double dk =
      max_difference(test::KdlArm(shared(c.file), c.base, c.tip), m, dh.table.table(), 22);
  EXPECT_LT(dk, 1e-9) << dh.text;
  RecordProperty("max_difference_model", sci(d));
  RecordProperty("max_difference_kdl", sci(dk));
}

INSTANTIATE_TEST_SUITE_P(Chains, ConvertSharedChain, ::testing::ValuesIn(shared_chains()),
                         chain_name);

// sign * each factor (canonical text, power), sorted: the factored det J as a comparable value.
std::pair<int, std::vector<std::string>> factor_list(const Analysis& a) {
  std::vector<std::string> fs;
  for (const auto& f : a.factorization.factors)
    fs.push_back(print_factor(*a.ring, f.expr, f.power, Notation::Plain));
  std::sort(fs.begin(), fs.end());
  return {a.factorization.sign, fs};
}

// det J is invariant under the base and tool frames: the DH spec's factored det J is the URDF's,
// factor by factor (the joint variables keep the URDF's names). Where the spec's values are all
// exact, the factors are the same polynomials (the same canonical text); where some are rounded,
// each factor of the URDF's is a constant multiple of one of the spec's (checked at random
// configurations), with the same power.
// Returns false where det J is identically zero (then both say so, with the same generic rank).
bool expect_same_factors(const ArmModel& urdf_model, const Converted& dh, bool exact) {
  const Analysis a = analyze(urdf_model, {true});
  const Analysis b = analyze(dh_arm_model(parse_robot_spec_file(dh.path)), {true});
  EXPECT_TRUE(a.square);
  EXPECT_TRUE(b.square);
  EXPECT_EQ(a.identically_singular, b.identically_singular) << dh.text;
  EXPECT_EQ(a.generic_rank, b.generic_rank) << dh.text;
  if (a.identically_singular) return false;
  EXPECT_FALSE(a.factorization.factors.empty());
  EXPECT_TRUE(b.factorization.verified);
  if (exact) {
    EXPECT_EQ(factor_list(a), factor_list(b)) << dh.text;
    return true;
  }
  // Non-constant factors: values at a few configurations, as a direction (scale removed).
  auto profile = [&](const Analysis& x, const RingFactor& f) {
    std::mt19937_64 rng(9);
    std::vector<double> v;
    for (int t = 0; t < 6; ++t) v.push_back(x.ring->evaluate(f.expr, random_q(urdf_model, rng)));
    double n = 0;
    for (double y : v) n += y * y;
    for (double& y : v) y /= std::sqrt(n) * (v[0] < 0 ? -1 : 1);
    return v;
  };
  auto varying = [](const Analysis& x) {
    std::vector<const RingFactor*> out;
    for (const auto& f : x.factorization.factors)
      if (x.ring->has_joint_symbols(f.expr)) out.push_back(&f);
    return out;
  };
  const auto fa = varying(a), fb = varying(b);
  EXPECT_EQ(fa.size(), fb.size()) << dh.text;
  std::vector<bool> used(fb.size(), false);
  for (const RingFactor* f : fa) {
    const auto pa = profile(a, *f);
    bool found = false;
    for (size_t k = 0; k < fb.size() && !found; ++k) {
      if (used[k] || fb[k]->power != f->power) continue;
      const auto pb = profile(b, *fb[k]);
      double d = 0;
      for (size_t t = 0; t < pa.size(); ++t) d = std::max(d, std::abs(pa[t] - pb[t]));
      if (d < 1e-9) used[k] = found = true;
    }
    EXPECT_TRUE(found) << print_factor(*a.ring, f->expr, f->power, Notation::Plain) << "\n"
                       << dh.text;
  }
  return true;
}

std::vector<ChainCase> square_chains() {
  std::vector<ChainCase> out;
  for (const auto& c : shared_chains())
    if (c.dof == 6) out.push_back(c);
  return out;
}
class ConvertSquareChain : public ConvertSharedChain {};
TEST_P(ConvertSquareChain, FactoredDeterminantIsTheUrdfs) {
  const ChainCase& c = GetParam();
  const ArmModel m = urdf::urdf_arm_model(shared(c.file), {c.base, c.tip, "", 1e-9});
  EXPECT_TRUE(expect_same_factors(m, convert(m, c.convention, chain_name({c, 0}) + "_det"), true));
}
INSTANTIATE_TEST_SUITE_P(Chains, ConvertSquareChain, ::testing::ValuesIn(square_chains()),
                         chain_name);

// The comparison notices a wrong table: 1 um on one length of the UR5's.
TEST(ConvertChecks, AWrongTableIsNoticed) {
  const ArmModel m = urdf::urdf_arm_model(shared("ur5.urdf"), {"base_link", "tool0", "", 1e-9});
  Converted dh = convert(m, Convention::Standard, "ur5_wrong");
  const ModelKinematics k(m);
  EXPECT_LT(max_difference(k, dh.table.table(), 3), 1e-12);
  dh.table.rows[1].a += 1e-6;
  EXPECT_GT(max_difference(k, dh.table.table(), 3), 1e-7);
}

// Seeded random URDFs without mimic joints (support/random_urdf.hpp, as urdf_import_test uses):
// odd and special rpy, random and negative axes, fixed joints between actuated ones, prismatic
// joints, values with 4 to 17 digits; both conventions.
TEST(ConvertRandomArms, DhSpecEqualsTheUrdfModelAndKdl) {
  int prismatic = 0, inexact = 0, odd_axis = 0;
  double worst = 0, worst_kdl = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const test::RandomUrdf r = test::random_urdf(seed, false);
    const std::string path = (work_dir() / ("random_" + std::to_string(seed) + ".urdf")).string();
    std::ofstream(path) << r.text;
    SCOPED_TRACE(path + "\n" + r.text);
    const ArmModel m = urdf::urdf_arm_model(path, {"base", r.tip, "", 1e-9});
    ASSERT_EQ(m.dof(), r.dof);
    const ModelKinematics k(m);
    const test::KdlArm kdl(path, "base", r.tip);
    for (Convention conv : {Convention::Standard, Convention::Modified}) {
      const Converted dh = convert(
          m, conv, "random_" + std::to_string(seed) + (conv == Convention::Standard ? "s" : "m"));
      SCOPED_TRACE(dh.text);
      const double d = max_difference(k, dh.table.table(), seed, 10);
      const double dk = max_difference(kdl, m, dh.table.table(), seed, 10);
      EXPECT_LT(d, 1e-12);
      EXPECT_LT(dk, 1e-12);
      worst = std::max(worst, d);
      worst_kdl = std::max(worst_kdl, dk);
      inexact += !dh.dh.exact;
    }
    odd_axis += r.has_odd_axis;
    for (const auto& j : m.joints) prismatic += j.type == JointType::Prismatic;
  }
  // The generator really produced what the test is about.
  EXPECT_GE(prismatic, 10);
  EXPECT_GE(odd_axis, 3);
  EXPECT_GE(inexact, 5);
  RecordProperty("max_difference_model", sci(worst));
  RecordProperty("max_difference_kdl", sci(worst_kdl));
}

// Random URDFs of 6 joints (seeds 3, 9, 15, ...) whose geometry is exact: the DH spec's factored
// det J is the URDF's, the same polynomials where every value is written exactly, constant
// multiples where lengths are rounded to 15 digits. (Where the geometry is numeric, every odd DH
// angle is a (cos, sin) pair of its own in the spec's analysis, which then takes minutes: those
// arms are checked numerically only, above.)
TEST(ConvertRandomArms, SquareOnesKeepTheirFactors) {
  int checked = 0, exact = 0;
  for (unsigned seed = 3; seed < 400 && checked < 6; seed += 6) {
    const test::RandomUrdf r = test::random_urdf(seed, false);
    const std::string path = (work_dir() / ("square_" + std::to_string(seed) + ".urdf")).string();
    std::ofstream(path) << r.text;
    const ArmModel m = urdf::urdf_arm_model(path, {"base", r.tip, "", 1e-9});
    ASSERT_EQ(m.dof(), 6);
    const Converted dh = convert(m, seed % 4 == 3 ? Convention::Standard : Convention::Modified,
                                 "square_" + std::to_string(seed));
    if (!dh.dh.exact) continue;
    SCOPED_TRACE(path + "\n" + r.text);
    const bool all_exact = dh.text.find("# Every value is exact.") != std::string::npos;
    if (!expect_same_factors(m, dh, all_exact)) continue;  // det J = 0: both say so
    ++checked;
    exact += all_exact;
  }
  EXPECT_EQ(checked, 6);
  RecordProperty("written_exactly", exact);
}

// A mimic joint has no DH row: refused, naming the file and line.
TEST(ConvertChecks, MimicJointsAreRefused) {
  int refused = 0;
  for (unsigned seed = 1; seed <= 20 && refused < 3; ++seed) {
    const test::RandomUrdf r = test::random_urdf(seed);
    if (!r.has_mimic) continue;
    const std::string path = (work_dir() / ("mimic_" + std::to_string(seed) + ".urdf")).string();
    std::ofstream(path) << r.text;
    const ArmModel m = urdf::urdf_arm_model(path, {"base", r.tip, "", 1e-9});
    try {
      urdf::extract_dh(m, Convention::Standard);
      ADD_FAILURE() << "no error for " << path;
    } catch (const urdf::UrdfError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("mimic joint"), std::string::npos) << e.what();
      // The line named is the <mimic> element's.
      const std::string what = e.what();
      const int line = std::stoi(what.substr(path.size() + 1));
      std::istringstream text(r.text);
      std::string l;
      for (int i = 0; i < line; ++i) std::getline(text, l);
      EXPECT_NE(l.find("<mimic"), std::string::npos) << what << "\n" << l;
      ++refused;
    }
  }
  EXPECT_EQ(refused, 3);
}

// Coincident axes (a revolute and a prismatic joint on one line), antiparallel ones (a negative
// axis), a 45-degree axis and a 30-degree yaw: the free choices are stated, the values exact in
// Q(sqrt(2), sqrt(3)) (written 135deg, -30deg; lengths with sqrt(3) rounded and noted), and FK and
// J are the URDF's.
TEST(ConvertChecks, CoincidentAndParallelAxesAndTheirChoices) {
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& origin, const std::string& axis) {
    return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>\n    <origin " + origin + "/><axis xyz=\"" + axis +
           "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  };
  const std::string text =
      "<?xml version=\"1.0\"?>\n<robot name=\"edge\">\n  <link name=\"base\"/><link "
      "name=\"l1\"/><link name=\"l2\"/><link name=\"l3\"/><link name=\"l4\"/><link "
      "name=\"l5\"/>\n" +
      joint("j1", "revolute", "base", "l1", "xyz=\"0 0 0.1\"", "0 0 1") +
      joint("j2", "prismatic", "l1", "l2", "xyz=\"0 0 0.2\"", "0 0 1") +
      joint("j3", "revolute", "l2", "l3", "xyz=\"0.3 0 0\"", "0 0 -1") +
      joint("j4", "revolute", "l3", "l4", "xyz=\"0 0.25 0\" rpy=\"0 0 0.5235987755982988\"",
            "0 1 1") +
      joint("j5", "revolute", "l4", "l5", "xyz=\"0.1 0 0\"", "1 0 1") + "</robot>\n";
  const std::string path = (work_dir() / "edge.urdf").string();
  std::ofstream(path) << text;
  const ArmModel m = urdf::urdf_arm_model(path, {"", "", "", 1e-9});
  const ModelKinematics k(m);
  const test::KdlArm kdl(path, "base", "l5");
  for (Convention conv : {Convention::Standard, Convention::Modified}) {
    const Converted dh = convert(m, conv, conv == Convention::Standard ? "edge_s" : "edge_m");
    EXPECT_LT(max_difference(k, dh.table.table(), 8), 1e-12) << dh.text;
    EXPECT_LT(max_difference(kdl, m, dh.table.table(), 8), 1e-12) << dh.text;
    for (const char* s : {"axes 1 and 2 (j1, j2) coincide: x1 is free (chose x0), and so is d1",
                          "axes 2 and 3 (j2, j3) are parallel: d2 is free (chose 0)",
                          "alpha: 135deg", "theta: -30deg", "exactly -3/10+1/8*sqrt(3)"})
      EXPECT_NE(dh.text.find(s), std::string::npos) << s << "\n" << dh.text;
  }
}

// Values as the spec's grammar writes them.
TEST(ConvertChecks, ValuesAreWrittenExactlyWhereTheGrammarCan) {
  std::string why;
  EXPECT_EQ(urdf::length_text(urdf::Num::rational(GiNaC::numeric(89159, 1000000)), &why),
            "0.089159");
  EXPECT_EQ(why, "");
  EXPECT_EQ(urdf::length_text(urdf::Num::rational(GiNaC::numeric(1, 3)), &why),
            "0.333333333333333");
  EXPECT_EQ(why, "exactly 1/3");
  const auto [c45, s45] = urdf::cos_sin_15deg(3);
  why.clear();
  EXPECT_EQ(urdf::length_text(c45 * urdf::Num::rational(GiNaC::numeric(1, 10)), &why),
            "0.0707106781186548");
  EXPECT_EQ(why, "exactly 1/20*sqrt(2)");
  bool rounded = false;
  EXPECT_EQ(urdf::angle_text(urdf::angle_of(c45, -s45), &rounded), "-45deg");
  EXPECT_FALSE(rounded);
  EXPECT_EQ(urdf::angle_text(urdf::angle_of(urdf::Num(-1), urdf::Num(0)), &rounded), "180deg");
  EXPECT_EQ(urdf::angle_text(urdf::angle_of(urdf::Num(3), urdf::Num(4)), &rounded),
            "0.927295218001612");
  EXPECT_TRUE(rounded);
  // Q(sqrt(2), sqrt(3)) arithmetic: (cos 15deg)^2 = (2 + sqrt(3))/4, and 1/(1 + sqrt(2)).
  const auto [c15, s15] = urdf::cos_sin_15deg(1);
  EXPECT_EQ((c15 * c15).exact_text(), "1/2+1/4*sqrt(3)");
  const urdf::Num x = urdf::Num(1) + urdf::cos_sin_15deg(3).first * urdf::Num(2);
  EXPECT_TRUE((x * (urdf::Num(1) / x) - urdf::Num(1)).is_zero());
  EXPECT_TRUE((c15 * c15 + s15 * s15 - urdf::Num(1)).is_zero());
}

// The verb through the real binary.
using test::CliResult;
using test::run_kinegen;
using test::shell_quote;

TEST(ConvertCli, WritesTheSpecWithItsResidualAndTheSameBytesEachRun) {
  const std::string out = (work_dir() / "ur5_cli.yaml").string();
  const std::string args = "convert " + shell_quote(shared("ur5.urdf")) +
                           " --base base_link --tip tool0 --convention modified -o " +
                           shell_quote(out);
  CliResult r = run_kinegen(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("kinegen convert: residual against the URDF over 200 random"),
            std::string::npos)
      << r.err;
  const std::string text = test::read_file(out);
  EXPECT_NE(text.find("# residual against the URDF"), std::string::npos) << text;
  EXPECT_NE(text.find("convention: modified"), std::string::npos) << text;
  EXPECT_NE(text.find("name: shoulder_pan_joint"), std::string::npos) << text;
  const test::SpecTable t = test::spec_table(out);
  const ModelKinematics k(
      urdf::urdf_arm_model(shared("ur5.urdf"), {"base_link", "tool0", "", 1e-9}));
  EXPECT_LT(max_difference(k, t.table(), 4), 1e-12);
  r = run_kinegen(args + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(test::read_file(out), text);
  // Without -o: the spec on stdout.
  r = run_kinegen("convert " + shell_quote(shared("ur5.urdf")) +
                  " --base base_link --tip tool0 --convention modified --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, text);
}

TEST(ConvertCli, HelpAndUsage) {
  CliResult r = run_kinegen("convert --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--convention", "--base", "--tip", "--name", "--snap", "-o"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << "\n" << r.out;
  r = run_kinegen("--help");
  EXPECT_NE(r.out.find("kinegen convert URDF"), std::string::npos) << r.out;
}

// Bad input: exit 2, the message first, nothing written.
TEST(ConvertCli, BadInputIsRefusedAndNothingIsWritten) {
  const fs::path dir = work_dir() / "bad";
  fs::create_directories(dir);
  const std::string out = (dir / "out.yaml").string();
  struct Case {
    std::string args, first_line;
  };
  const test::RandomUrdf mimic = [] {
    for (unsigned seed = 1;; ++seed)
      if (auto r = test::random_urdf(seed); r.has_mimic) return r;
  }();
  const std::string mimic_path = (dir / "mimic.urdf").string();
  std::ofstream(mimic_path) << mimic.text;
  const std::string broken = (dir / "broken.urdf").string();
  std::ofstream(broken) << "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n";
  const std::vector<Case> cases = {
      {"robots/ur5.yaml", "kinegen: convert takes a URDF file (*.urdf); found 'robots/ur5.yaml'"},
      {shell_quote(shared("ur5.urdf")) + " --convention craig",
       "kinegen: --convention must be standard or modified; found 'craig'"},
      {shell_quote(shared("ur5.urdf")) + " --tip nowhere", ""},
      {shell_quote(mimic_path) + " --tip " + mimic.tip, mimic_path + ":"},
      {shell_quote(broken), broken + ":"},
      {shell_quote(shared("ur5.urdf")) + " --max-seconds 5", "kinegen: unknown option"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_kinegen("convert " + c.args + " -o " + shell_quote(out));
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.first_line, 0), 0u) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // An output that cannot be written: status 1.
  const CliResult r = run_kinegen("convert " + shell_quote(shared("ur5.urdf")) +
                                  " --tip tool0 -o /proc/nope/out.yaml");
  EXPECT_EQ(r.status, 1) << r.err;
}

}  // namespace
}  // namespace kinegen
