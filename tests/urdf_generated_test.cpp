// The generated code of URDF arms (issue 13): FK, frames, J and J-dot of every generated header
// listed in urdf_generated_cases.hpp (robots/urdf, the chains of ../shared/urdf/chains.json, 40
// random URDFs with mimic joints) against two implementations that share no code with the
// generator: a KDL chain built from urdfdom's reading of the same file (support/urdf_kdl.hpp), and
// the runtime's chain reference (reference.hpp) read from the generated *_spec.hpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/reference.hpp>
#include <kinegen/runtime/robot.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/spec_table.hpp"
#include "support/urdf_kdl.hpp"
#include "urdf_generated_cases.hpp"

namespace {

namespace rt = kinegen::runtime;
namespace kt = kinegen::test;

struct UrdfCase {
  const char* name;
  std::string file, base, tip, group;
  double kdl_tolerance;
  int dof;
  rt::ChainTable chain;
  void (*forward)(const double* q, double* t);
  void (*jacobian)(const double* q, double* j);
  void (*frames)(const double* q, double* f);
  void (*jacobian_dot)(const double* q, const double* qd, double* jd);
  void (*jacobian_dot_qd)(const double* q, const double* qd, double* a);
  rt::JointLimits limits;
};

#define KG_CASE(NS, FILE, BASE, TIP, GROUP, TOL)                                                \
  UrdfCase {                                                                                    \
#NS, FILE, BASE, TIP, GROUP, TOL, kinegen::robots::NS::dof, kinegen::robots::NS::spec::chain, \
        [](const double* q, double* t) {                                                        \
          kinegen::robots::NS::forward(q, kinegen::robots::NS::Params{}, t);                    \
        },                                                                                      \
        [](const double* q, double* j) {                                                        \
          kinegen::robots::NS::jacobian(q, kinegen::robots::NS::Params{}, j);                   \
        },                                                                                      \
        [](const double* q, double* f) {                                                        \
          kinegen::robots::NS::frames(q, kinegen::robots::NS::Params{}, f);                     \
        },                                                                                      \
        [](const double* q, const double* qd, double* jd) {                                     \
          kinegen::robots::NS::jacobian_dot(q, qd, kinegen::robots::NS::Params{}, jd);          \
        },                                                                                      \
        [](const double* q, const double* qd, double* a) {                                      \
          kinegen::robots::NS::jacobian_dot_qd(q, qd, kinegen::robots::NS::Params{}, a);        \
        },                                                                                      \
        kinegen::robots::NS::spec::Robot::limits() \
  }

std::vector<UrdfCase> cases_of(const std::string& group) {
  std::vector<UrdfCase> all = {KINEGEN_URDF_CASES};
  std::vector<UrdfCase> out;
  for (auto& c : all) {
    if (c.group != group) continue;
    if (c.tip.empty()) {  // a random URDF: its tip is in the .tip file beside it
      std::ifstream in(c.file.substr(0, c.file.size() - 5) + ".tip");
      std::getline(in, c.tip);
    }
    out.push_back(c);
  }
  return out;
}

double max_abs(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
}

struct Errors {
  double reference = 0;      // generated FK, frames and J against the chain reference
  double kdl = 0;            // generated FK and J against KDL
  double reference_kdl = 0;  // the chain reference's own FK and J against KDL
  double reference_fd = 0;   // the reference's J against central differences of its FK
  double kdl_jdot = 0;       // generated J-dot and J-dot * qd against KDL's J-dot solver
};

Errors errors_of(const UrdfCase& c, int configurations, unsigned seed) {
  const kt::KdlArm kdl(c.file, c.base, c.tip);
  EXPECT_EQ(kdl.dof, c.dof);
  const rt::JointLimits ranges = rt::sampling_ranges(c.chain, c.limits);
  std::mt19937_64 rng(seed);
  Errors e;
  const auto keep = [](double& worst, double x) { worst = std::isnan(x) ? x : std::max(worst, x); };
  for (int k = 0; k < configurations; ++k) {
    const std::vector<double> q = rt::random_configuration(c.chain, rng, ranges);
    Eigen::Matrix4d t;
    Eigen::MatrixXd j(6, c.dof);
    std::vector<double> f(static_cast<size_t>(16 * c.dof));
    c.forward(q.data(), t.data());
    c.jacobian(q.data(), j.data());
    c.frames(q.data(), f.data());
    const Eigen::Matrix4d t_ref = rt::forward(c.chain, q.data());
    const Eigen::MatrixXd j_ref = rt::jacobian(c.chain, q.data());
    keep(e.reference, std::max(max_abs(t, t_ref), max_abs(j, j_ref)));
    const std::vector<Eigen::Matrix4d> f_ref = rt::frames(c.chain, q.data());
    for (int i = 0; i < c.dof; ++i)
      keep(e.reference, max_abs(Eigen::Map<const Eigen::Matrix4d>(f.data() + 16 * i), f_ref[i]));

    const KDL::Frame pose = kdl.forward(q);
    const std::vector<std::vector<double>> jk = kdl.jacobian(q);
    Eigen::Matrix4d t_kdl = Eigen::Matrix4d::Identity();
    Eigen::MatrixXd j_kdl(6, c.dof);
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) t_kdl(r, col) = pose.M(r, col);
      t_kdl(r, 3) = pose.p(r);
    }
    for (int r = 0; r < 6; ++r)
      for (int col = 0; col < c.dof; ++col) j_kdl(r, col) = jk[r][col];
    keep(e.kdl, std::max(max_abs(t, t_kdl), max_abs(j, j_kdl)));
    keep(e.reference_kdl, std::max(max_abs(t_ref, t_kdl), max_abs(j_ref, j_kdl)));
    std::vector<double> qd(static_cast<size_t>(c.dof));
    for (double& x : qd) x = std::uniform_real_distribution<double>(-1, 1)(rng);
    Eigen::MatrixXd jd(6, c.dof);
    Eigen::Matrix<double, 6, 1> a;
    c.jacobian_dot(q.data(), qd.data(), jd.data());
    c.jacobian_dot_qd(q.data(), qd.data(), a.data());
    const auto [jd_kdl, a_kdl] = kdl.jacobian_dot(q, qd);
    for (int r = 0; r < 6; ++r)
      for (int col = 0; col < c.dof; ++col) keep(e.kdl_jdot, std::abs(jd(r, col) - jd_kdl[r][col]));
    for (int r = 0; r < 3; ++r)
      keep(e.kdl_jdot, std::max(std::abs(a(r) - a_kdl.vel(r)), std::abs(a(3 + r) - a_kdl.rot(r))));
    if (k < 10) {
      keep(e.reference_fd, max_abs(j_ref.topRows(3),
                                   rt::finite_difference_linear_jacobian(c.chain, q.data(), 1e-6)));
      keep(e.reference_fd, max_abs(j_ref.bottomRows(3), rt::finite_difference_angular_jacobian(
                                                            c.chain, q.data(), 1e-6)));
    }
  }
  return e;
}

std::string sci(double x) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << x;
  return os.str();
}

void check_group(const std::string& group, int expected, int configurations) {
  const std::vector<UrdfCase> cases = cases_of(group);
  ASSERT_EQ(static_cast<int>(cases.size()), expected);
  Errors worst;
  for (const UrdfCase& c : cases) {
    SCOPED_TRACE(std::string(c.name) + ": " + c.file + " " + c.base + " -> " + c.tip);
    const Errors e = errors_of(c, configurations, 2026);
    EXPECT_LE(e.reference, 1e-12);
    EXPECT_LE(e.kdl, c.kdl_tolerance);
    EXPECT_LE(e.reference_kdl, c.kdl_tolerance);
    EXPECT_LE(e.reference_fd, 1e-7);
    EXPECT_LE(e.kdl_jdot, c.kdl_tolerance);
    worst.reference = std::max(worst.reference, e.reference);
    worst.kdl_jdot = std::max(worst.kdl_jdot, e.kdl_jdot);
    worst.kdl = std::max(worst.kdl, e.kdl);
    worst.reference_fd = std::max(worst.reference_fd, e.reference_fd);
  }
  ::testing::Test::RecordProperty("max_reference_error", sci(worst.reference));
  ::testing::Test::RecordProperty("max_kdl_error", sci(worst.kdl));
  ::testing::Test::RecordProperty("max_reference_fd_error", sci(worst.reference_fd));
  ::testing::Test::RecordProperty("max_kdl_jacobian_dot_error", sci(worst.kdl_jdot));
  std::printf("%s: worst J-dot difference from KDL %s\n", group.c_str(),
              sci(worst.kdl_jdot).c_str());
}

TEST(UrdfGenerated, TeamArmsMatchKdlAndTheChainReference) { check_group("robots", 2, 2000); }

TEST(UrdfGenerated, SharedChainsMatchKdlAndTheChainReference) {
  check_group("shared", KINEGEN_SHARED_CHAINS, 500);
}

TEST(UrdfGenerated, RandomUrdfsMatchKdlAndTheChainReference) {
  check_group("random", 40, 200);
  // The random arms hold what the test is about: mimic joints (a joint driving two or more
  // steps) and prismatic joints.
  int mimic = 0, prismatic = 0;
  for (const UrdfCase& c : cases_of("random")) {
    std::vector<int> steps(static_cast<size_t>(c.dof), 0);
    for (int k = 0; k < c.chain.num_steps; ++k)
      if (c.chain.steps[k].joint >= 0) ++steps[static_cast<size_t>(c.chain.steps[k].joint)];
    mimic += std::any_of(steps.begin(), steps.end(), [](int n) { return n > 1; });
    for (int i = 0; i < c.dof; ++i) prismatic += c.chain.joint_types[i] == rt::JointType::Prismatic;
  }
  EXPECT_GE(mimic, 5);
  EXPECT_GE(prismatic, 10);
}

// The checked-in DH conversion of each team arm (kinegen convert) is the same arm as the
// generated URDF code: FK and J of the spec's DH table (with its base and tool) equal to 1e-12.
TEST(UrdfGenerated, TeamArmsEqualTheirCheckedInDhConversions) {
  for (const UrdfCase& c : cases_of("robots")) {
    SCOPED_TRACE(c.name);
    const kt::SpecTable dh =
        kt::spec_table(std::string(KINEGEN_ROBOTS_DIR) + "/urdf/" + c.name + "_dh.yaml");
    ASSERT_EQ(static_cast<int>(dh.rows.size()), c.dof);
    std::mt19937_64 rng(5);
    double worst = 0;
    for (int k = 0; k < 1000; ++k) {
      const std::vector<double> q = rt::random_configuration(c.chain, rng, c.limits);
      Eigen::Matrix4d t;
      Eigen::MatrixXd j(6, c.dof);
      c.forward(q.data(), t.data());
      c.jacobian(q.data(), j.data());
      worst = std::max({worst, max_abs(t, rt::forward(dh.table(), q.data())),
                        max_abs(j, rt::jacobian(dh.table(), q.data()))});
    }
    EXPECT_LE(worst, 1e-12);
  }
}

// The runtime's solvers take a URDF arm's emitted adapter (chain() in place of table()).
TEST(UrdfGenerated, IkSolverTakesAChainRobot) {
  using Ur5 = kinegen::robots::ur5_arm::spec::Robot;
  static_assert(rt::KinematicRobot<Ur5> && rt::HasChainTable<Ur5> && rt::HasSingularFactors<Ur5>);
  const rt::IkSolver<Ur5> solver;
  std::mt19937_64 rng(11);
  int reached = 0;
  for (int k = 0; k < 20; ++k) {
    std::vector<double> q = rt::random_configuration(Ur5::chain(), rng);
    double target[16];
    Ur5{}.forward(q.data(), target);
    for (double& x : q) x += 0.2;
    const rt::IkResult r = solver.solve(target, q.data());
    reached += r.reached();
    if (r.reached()) {
      double t[16];
      Ur5{}.forward(r.q.data(), t);
      for (int i = 0; i < 16; ++i) EXPECT_NEAR(t[i], target[i], 1e-6);
    }
  }
  EXPECT_GE(reached, 18);
}

}  // namespace
