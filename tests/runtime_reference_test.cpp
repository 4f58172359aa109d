// Tests of the numeric runtime reference (kinegen/runtime): it is only useful as a judge of the
// generated code if it is itself right, so it is checked three independent ways: against finite
// differences of its own FK, against a peer implementation (Orocos KDL), and against poses worked
// out by hand.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "kinegen/runtime/dh_table.hpp"
#include "kinegen/runtime/eigen.hpp"
#include "kinegen/runtime/kdl_chain.hpp"
#include "kinegen/runtime/reference.hpp"
#include "kinegen/runtime/verify.hpp"

namespace {

namespace rt = kinegen::runtime;
using rt::Convention;
using rt::DhRow;
using rt::DhTable;
using rt::JointType;

constexpr JointType R = JointType::Revolute;
constexpr JointType P = JointType::Prismatic;

constexpr double deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

// ---------------------------------------------------------------------------------------------
// Hand-written tables (the robots/*.yaml values), declared constexpr the way generated
// *_spec.hpp headers declare theirs.

constexpr DhRow kPumaRows[] = {
    {R, 0.0, deg(90), 0.0, 0.0},         {R, 0.4318, 0.0, 0.0, 0.0},
    {R, 0.0203, deg(-90), 0.15005, 0.0}, {R, 0.0, deg(90), 0.4318, 0.0},
    {R, 0.0, deg(-90), 0.0, 0.0},        {R, 0.0, 0.0, 0.0, 0.0},
};
constexpr DhTable kPuma = rt::make_table(Convention::Standard, kPumaRows);

constexpr DhRow kStanfordRows[] = {
    {R, 0.0, deg(-90), 0.0, 0.0}, {R, 0.0, deg(90), 0.154, 0.0}, {P, 0.0, 0.0, 0.0, 0.0},
    {R, 0.0, deg(-90), 0.0, 0.0}, {R, 0.0, deg(90), 0.0, 0.0},   {R, 0.0, 0.0, 0.263, 0.0},
};
constexpr DhTable kStanford = rt::make_table(Convention::Standard, kStanfordRows);

// Modified DH: a row holds a_{i-1}, alpha_{i-1}, theta_i, d_i.
constexpr DhRow kRx90Rows[] = {
    {R, 0.0, 0.0, 0.0, 0.0},      {R, 0.0, deg(-90), 0.0, 0.0}, {R, 0.45, 0.0, 0.0, 0.0},
    {R, 0.0, deg(90), 0.45, 0.0}, {R, 0.0, deg(-90), 0.0, 0.0}, {R, 0.0, deg(90), 0.0, 0.0},
};
constexpr DhTable kRx90 = rt::make_table(Convention::Modified, kRx90Rows);

// RRPR; alpha_2 = 180 deg points z_2 down, so q3 > 0 lowers the tool.
constexpr DhRow kScaraRows[] = {
    {R, 0.325, 0.0, 0.0, 0.0},
    {R, 0.275, deg(180), 0.0, 0.0},
    {P, 0.0, 0.0, 0.0, 0.0},
    {R, 0.0, 0.0, 0.1, 0.0},
};
constexpr DhTable kScara = rt::make_table(Convention::Standard, kScaraRows);

static_assert(kPuma.dof == 6 && kStanford.dof == 6 && kRx90.dof == 6 && kScara.dof == 4);

struct NamedTable {
  std::string name;
  DhTable table;
};

const std::vector<NamedTable>& all_tables() {
  static const std::vector<NamedTable> tables = {
      {"puma560", kPuma}, {"stanford", kStanford}, {"rx90", kRx90}, {"scara", kScara}};
  return tables;
}

// Random geometry with nonzero offsets everywhere: the robot tables above all have theta = 0 and
// no prismatic d offset, so they alone would not catch an offset applied wrongly.
struct RandomTable {
  std::vector<DhRow> rows;
  DhTable table(Convention convention) const {
    return DhTable{convention, static_cast<int>(rows.size()), rows.data()};
  }
};

RandomTable random_table(int dof, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(-0.5, 0.5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::bernoulli_distribution prismatic(0.3);
  RandomTable t;
  for (int i = 0; i < dof; ++i) {
    t.rows.push_back({prismatic(rng) ? P : R, length(rng), angle(rng), length(rng), angle(rng)});
  }
  return t;
}

double max_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

// ---------------------------------------------------------------------------------------------
// (a) The reference Jacobian is the derivative of the reference FK.

class ReferenceFiniteDifference : public ::testing::TestWithParam<NamedTable> {};

TEST_P(ReferenceFiniteDifference, JacobianMatchesCentralDifferencesOfForward) {
  const DhTable& table = GetParam().table;
  constexpr double kStep = 1e-6;
  constexpr double kTol = 1e-7;
  std::mt19937_64 rng(20240601);
  for (int c = 0; c < 200; ++c) {
    const std::vector<double> q = rt::random_configuration(table, rng);
    const Eigen::MatrixXd j = rt::jacobian(table, q.data());
    const Eigen::MatrixXd jv = rt::finite_difference_linear_jacobian(table, q.data(), kStep);
    const Eigen::MatrixXd jw = rt::finite_difference_angular_jacobian(table, q.data(), kStep);
    ASSERT_LE(max_abs(j.topRows(3) - jv), kTol) << "config " << c;
    ASSERT_LE(max_abs(j.bottomRows(3) - jw), kTol) << "config " << c;
  }
}

TEST_P(ReferenceFiniteDifference, FramesEndAtForwardAndTaskJacobianSelectsRows) {
  const DhTable& table = GetParam().table;
  std::mt19937_64 rng(7);
  const std::vector<double> q = rt::random_configuration(table, rng);
  const std::vector<Eigen::Matrix4d> f = rt::frames(table, q.data());
  ASSERT_EQ(f.size(), static_cast<std::size_t>(table.dof));
  EXPECT_EQ(f.back(), rt::forward(table, q.data()));
  const Eigen::MatrixXd j = rt::jacobian(table, q.data());
  const Eigen::MatrixXd t = rt::task_jacobian(table, q.data(), {5, 0, 2});
  ASSERT_EQ(t.rows(), 3);
  EXPECT_EQ(t.row(0), j.row(5));
  EXPECT_EQ(t.row(1), j.row(0));
  EXPECT_EQ(t.row(2), j.row(2));
}

INSTANTIATE_TEST_SUITE_P(Robots, ReferenceFiniteDifference, ::testing::ValuesIn(all_tables()),
                         [](const auto& info) { return info.param.name; });

TEST(ReferenceFiniteDifference, RandomTablesWithOffsetsBothConventions) {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 20; ++k) {
    const RandomTable geometry = random_table(7, rng);
    for (Convention convention : {Convention::Standard, Convention::Modified}) {
      const DhTable table = geometry.table(convention);
      const std::vector<double> q = rt::random_configuration(table, rng);
      const Eigen::MatrixXd j = rt::jacobian(table, q.data());
      const Eigen::MatrixXd fd = rt::finite_difference_jacobian(
          [&](const double* x) { return rt::forward(table, x); }, table.dof, q.data(), 1e-6);
      ASSERT_LE(max_abs(j - fd), 1e-7) << "table " << k;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// (b) Peer check against Orocos KDL, through kinegen/runtime/kdl_chain.hpp (its comments list the
// KDL semantics the construction relies on; the KdlSemantics tests below pin them down).

using rt::kdl_chain;

Eigen::Matrix4d to_eigen(const KDL::Frame& f) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t(r, c) = f.M(r, c);
    t(r, 3) = f.p(r);
  }
  return t;
}

class KdlPeer {
 public:
  explicit KdlPeer(const DhTable& table) : chain_(kdl_chain(table)), fk_(chain_), jac_(chain_) {}
  KdlPeer(const KdlPeer&) = delete;
  KdlPeer& operator=(const KdlPeer&) = delete;

  Eigen::Matrix4d forward(const std::vector<double>& q) {
    KDL::Frame f;
    EXPECT_EQ(fk_.JntToCart(joints(q), f), 0);
    return to_eigen(f);
  }

  Eigen::MatrixXd jacobian(const std::vector<double>& q) {
    KDL::Jacobian j(static_cast<unsigned int>(q.size()));
    EXPECT_EQ(jac_.JntToJac(joints(q), j), 0);
    return j.data;
  }

 private:
  static KDL::JntArray joints(const std::vector<double>& q) {
    KDL::JntArray a(static_cast<unsigned int>(q.size()));
    for (std::size_t i = 0; i < q.size(); ++i) a(static_cast<unsigned int>(i)) = q[i];
    return a;
  }

  KDL::Chain chain_;  // first member: the solvers below hold a reference to it
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
};

struct PeerErrors {
  double forward = 0.0;
  double jacobian = 0.0;
};

PeerErrors compare_with_kdl(const DhTable& table, int n_configs, std::uint64_t seed) {
  KdlPeer kdl(table);
  std::mt19937_64 rng(seed);
  PeerErrors worst;
  for (int c = 0; c < n_configs; ++c) {
    const std::vector<double> q = rt::random_configuration(table, rng);
    worst.forward = std::max(worst.forward, max_abs(rt::forward(table, q.data()) - kdl.forward(q)));
    worst.jacobian =
        std::max(worst.jacobian, max_abs(rt::jacobian(table, q.data()) - kdl.jacobian(q)));
  }
  return worst;
}

class KdlPeerCheck : public ::testing::TestWithParam<NamedTable> {};

TEST_P(KdlPeerCheck, ForwardAndJacobianAgreeAt1000Configurations) {
  const NamedTable& t = GetParam();
  const PeerErrors e = compare_with_kdl(t.table, 1000, 12345);
  std::printf("[   KDL    ] %-9s max |FK - KDL| = %.3g, max |J - KDL| = %.3g\n", t.name.c_str(),
              e.forward, e.jacobian);
  EXPECT_LE(e.forward, 1e-12);
  EXPECT_LE(e.jacobian, 1e-12);
}

// rx90 is modified DH: compared through the RotAxis construction described above.
INSTANTIATE_TEST_SUITE_P(Robots, KdlPeerCheck, ::testing::ValuesIn(all_tables()),
                         [](const auto& info) { return info.param.name; });

TEST(KdlPeerCheck, RandomTablesWithOffsetsBothConventions) {
  std::mt19937_64 rng(4242);
  PeerErrors worst;
  for (int k = 0; k < 50; ++k) {
    const RandomTable geometry = random_table(7, rng);
    for (Convention convention : {Convention::Standard, Convention::Modified}) {
      const PeerErrors e = compare_with_kdl(geometry.table(convention), 20, rng());
      worst.forward = std::max(worst.forward, e.forward);
      worst.jacobian = std::max(worst.jacobian, e.jacobian);
    }
  }
  std::printf("[   KDL    ] random    max |FK - KDL| = %.3g, max |J - KDL| = %.3g\n", worst.forward,
              worst.jacobian);
  EXPECT_LE(worst.forward, 1e-12);
  EXPECT_LE(worst.jacobian, 1e-12);
}

// Pins down the KDL behaviour kdl_chain() depends on: a Joint offset does not move the zero pose.
TEST(KdlSemantics, SegmentCancelsJointOffset) {
  const KDL::Frame tip = KDL::Frame::DH(0.3, 0.4, 0.5, 0.0);
  const KDL::Segment plain(KDL::Joint(KDL::Joint::RotZ), tip);
  const KDL::Segment offset(KDL::Joint(KDL::Joint::RotZ, 1.0, 0.7), tip);
  EXPECT_LE(max_abs(to_eigen(plain.pose(0.2)) - to_eigen(offset.pose(0.2))), 1e-15);
}

// Why kdl_chain() needs RotAxis for modified DH: RotZ + DH_Craig1989 rotates about z_{i-1}
// instead of z_i, which goes unnoticed at q = 0 and is wrong everywhere else.
TEST(KdlSemantics, RotZWithCraigFrameIsWrongAwayFromZero) {
  KDL::Chain naive;
  for (const DhRow& row : kRx90Rows) {
    naive.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH_Craig1989(row.a, row.alpha, row.d, row.theta)));
  }
  KDL::ChainFkSolverPos_recursive fk(naive);
  KDL::JntArray q(6);
  KDL::Frame f;
  ASSERT_EQ(fk.JntToCart(q, f), 0);
  const std::vector<double> zero(6, 0.0);
  EXPECT_LE(max_abs(to_eigen(f) - rt::forward(kRx90, zero.data())), 1e-15);

  const std::vector<double> bent = {0.4, -0.3, 0.8, 0.2, -0.6, 0.5};
  for (unsigned int i = 0; i < 6; ++i) q(i) = bent[i];
  ASSERT_EQ(fk.JntToCart(q, f), 0);
  EXPECT_GT(max_abs(to_eigen(f) - rt::forward(kRx90, bent.data())), 1e-2);
}

// ---------------------------------------------------------------------------------------------
// (c) Modified DH against an equivalent standard chain, and hand-computed poses.

// A modified chain is Rx(al_0) Tx(a_0) * prod_i [Rz(th_i) Tz(d_i) Rx(al_i) Tx(a_i)] with
// (a_i, al_i) taken from the next modified row (0 past the last); Rx and Tx commute, so every
// bracket is a standard row and T_mod = B * T_std with the constant B = Rx(al_0) Tx(a_0).
struct StandardEquivalent {
  std::vector<DhRow> rows;
  Eigen::Matrix4d base;
  DhTable table() const {
    return DhTable{Convention::Standard, static_cast<int>(rows.size()), rows.data()};
  }
};

StandardEquivalent to_standard(const DhTable& modified) {
  StandardEquivalent s;
  const int n = modified.dof;
  for (int i = 0; i < n; ++i) {
    const DhRow& row = modified.rows[i];
    const DhRow next = i + 1 < n ? modified.rows[i + 1] : DhRow{R, 0.0, 0.0, 0.0, 0.0};
    s.rows.push_back({row.type, next.a, next.alpha, row.d, row.theta});
  }
  s.base = rt::link_transform(Convention::Modified,
                              DhRow{R, modified.rows[0].a, modified.rows[0].alpha, 0.0, 0.0}, 0.0);
  return s;
}

void expect_modified_equals_standard(const DhTable& modified, std::uint64_t seed) {
  const StandardEquivalent s = to_standard(modified);
  Eigen::MatrixXd rotate = Eigen::MatrixXd::Zero(6, 6);  // re-expresses twists in frame 0
  rotate.topLeftCorner(3, 3) = s.base.topLeftCorner(3, 3);
  rotate.bottomRightCorner(3, 3) = s.base.topLeftCorner(3, 3);
  std::mt19937_64 rng(seed);
  for (int c = 0; c < 200; ++c) {
    const std::vector<double> q = rt::random_configuration(modified, rng);
    const Eigen::Matrix4d t_std = s.base * rt::forward(s.table(), q.data());
    ASSERT_LE(max_abs(rt::forward(modified, q.data()) - t_std), 1e-12);
    const Eigen::MatrixXd j_std = rotate * rt::jacobian(s.table(), q.data());
    ASSERT_LE(max_abs(rt::jacobian(modified, q.data()) - j_std), 1e-12);
  }
}

TEST(ModifiedConvention, Rx90EqualsEquivalentStandardChain) {
  expect_modified_equals_standard(kRx90, 31);
}

TEST(ModifiedConvention, RandomTablesEqualEquivalentStandardChain) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 20; ++k) {
    const RandomTable geometry = random_table(6, rng);
    expect_modified_equals_standard(geometry.table(Convention::Modified), rng());
  }
}

// At q = 0 every RX-90 rotation cancels: the upper arm lies along x (a_2 = 0.45), the forearm
// along z (d_4 = 0.45). Axes: z1 = z4 = z6 = z, z2 = z3 = z5 = y.
TEST(HandComputed, Rx90AtZero) {
  const double q[6] = {};
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.block<3, 1>(0, 3) << 0.45, 0.0, 0.45;
  EXPECT_LE(max_abs(rt::forward(kRx90, q) - expected), 1e-15);

  Eigen::MatrixXd j(6, 6);
  j << 0.0, 0.45, 0.45, 0.0, 0.0, 0.0,  // vx
      0.45, 0.0, 0.0, 0.0, 0.0, 0.0,    // vy
      0.0, -0.45, 0.0, 0.0, 0.0, 0.0,   // vz
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0,     // wx
      0.0, 1.0, 1.0, 0.0, 1.0, 0.0,     // wy
      1.0, 0.0, 0.0, 1.0, 0.0, 1.0;     // wz
  EXPECT_LE(max_abs(rt::jacobian(kRx90, q) - j), 1e-15);
}

// The PUMA zero pose of Corke's toolbox: p = (a2 + a3, -d3, d4), R = I.
TEST(HandComputed, PumaAtZero) {
  const double q[6] = {};
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.block<3, 1>(0, 3) << 0.4318 + 0.0203, -0.15005, 0.4318;
  EXPECT_LE(max_abs(rt::forward(kPuma, q) - expected), 1e-15);
}

TEST(HandComputed, StanfordPrismaticExtendsAlongZ) {
  const double q[6] = {0.0, 0.0, 0.3, 0.0, 0.0, 0.0};
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.block<3, 1>(0, 3) << 0.0, 0.154, 0.3 + 0.263;
  EXPECT_LE(max_abs(rt::forward(kStanford, q) - expected), 1e-15);
  const Eigen::MatrixXd j = rt::jacobian(kStanford, q);
  EXPECT_LE(max_abs(j.col(2) - (Eigen::VectorXd(6) << 0, 0, 1, 0, 0, 0).finished()), 1e-15);
}

TEST(HandComputed, ScaraPrismaticLowersTool) {
  const double q[4] = {0.0, 0.0, 0.1, 0.0};
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.block<3, 3>(0, 0) = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  expected.block<3, 1>(0, 3) << 0.6, 0.0, -0.2;
  EXPECT_LE(max_abs(rt::forward(kScara, q) - expected), 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Measures.

// Task rows vx vy vz wz: the matrix is block lower triangular with a planar 2R block, so
// det = L1 L2 sin(q2), whatever q1, q3, q4.
TEST(Measures, ScaraTaskDeterminantIsL1L2SinQ2) {
  std::mt19937_64 rng(3);
  for (int c = 0; c < 100; ++c) {
    const std::vector<double> q = rt::random_configuration(kScara, rng);
    const Eigen::MatrixXd t = rt::task_jacobian(kScara, q.data(), {0, 1, 2, 5});
    EXPECT_NEAR(rt::determinant(t), 0.325 * 0.275 * std::sin(q[1]), 1e-14);
  }
}

// q5 = 0 aligns z3 and z5 (the first and last wrist axes): the classic wrist singularity.
TEST(Measures, PumaWristSingularityDropsRank) {
  const double q[6] = {0.3, -0.7, 1.1, 0.4, 0.0, -0.9};
  const Eigen::MatrixXd j = rt::jacobian(kPuma, q);
  EXPECT_EQ(rt::numeric_rank(j), 5);
  EXPECT_LE(rt::sigma_min(j), 1e-12);
  EXPECT_LE(std::abs(rt::determinant(j)), 1e-12);

  const double regular[6] = {0.3, -0.7, 1.1, 0.4, 0.5, -0.9};
  EXPECT_EQ(rt::numeric_rank(rt::jacobian(kPuma, regular)), 6);
  EXPECT_GT(rt::sigma_min(rt::jacobian(kPuma, regular)), 1e-3);
}

TEST(Measures, KnownMatrices) {
  Eigen::MatrixXd m(3, 3);
  m << 2, 0, 0, 0, 3, 0, 0, 0, 1e-12;
  EXPECT_DOUBLE_EQ(rt::sigma_min(m), 1e-12);
  EXPECT_EQ(rt::numeric_rank(m), 2);
  EXPECT_EQ(rt::numeric_rank(m, 1e-13, 0), 3);
  // Round-off alone (an exactly zero J evaluated in floating point) is rank 0, not full rank.
  Eigen::MatrixXd roundoff(3, 3);
  roundoff << 6e-17, 0, 0, 0, -1.2e-16, 0, 0, 0, 3e-17;
  EXPECT_EQ(rt::numeric_rank(roundoff), 0);
  EXPECT_EQ(rt::numeric_rank(roundoff, 1e-9, 0), 3);
  EXPECT_DOUBLE_EQ(rt::determinant(m), 6e-12);
  Eigen::MatrixXd swap(2, 2);
  swap << 0, 1, 1, 0;
  EXPECT_DOUBLE_EQ(rt::determinant(swap), -1.0);
  EXPECT_THROW(rt::determinant(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  EXPECT_EQ(rt::numeric_rank(Eigen::MatrixXd::Zero(6, 3)), 0);
}

// ---------------------------------------------------------------------------------------------
// Sampling.

TEST(Sampling, DefaultRangesAndReproducibility) {
  std::mt19937_64 a(1), b(1);
  for (int c = 0; c < 1000; ++c) {
    const std::vector<double> q = rt::random_configuration(kStanford, a);
    ASSERT_EQ(q, rt::random_configuration(kStanford, b));
    for (int i = 0; i < kStanford.dof; ++i) {
      if (kStanford.rows[i].type == JointType::Revolute) {
        ASSERT_GT(q[i], -std::numbers::pi);
        ASSERT_LE(q[i], std::numbers::pi);
      } else {
        ASSERT_GE(q[i], 0.05);
        ASSERT_LE(q[i], 0.5);
      }
    }
  }
}

TEST(Sampling, LimitsOverrideDefaults) {
  const rt::JointLimits limits = {{-0.1, 0.1}, {1.0, 2.0}, {0.0, 0.2}, {3.0, 3.0}};
  std::mt19937_64 rng(2);
  for (int c = 0; c < 1000; ++c) {
    const std::vector<double> q = rt::random_configuration(kScara, rng, limits);
    for (int i = 0; i < kScara.dof; ++i) {
      ASSERT_GE(q[i], limits[i].first);
      ASSERT_LE(q[i], limits[i].second);
    }
  }
  EXPECT_THROW(rt::random_configuration(kScara, rng, {{0.0, 1.0}}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Eigen views.

TEST(EigenViews, ColumnMajorLayout) {
  double t[16];
  for (int k = 0; k < 16; ++k) t[k] = k;
  EXPECT_EQ(rt::as_matrix4(static_cast<const double*>(t))(1, 0), 1.0);
  EXPECT_EQ(rt::as_matrix4(t)(0, 1), 4.0);
  rt::as_matrix4(t)(3, 3) = -1.0;
  EXPECT_EQ(t[15], -1.0);

  double j[12];
  for (int k = 0; k < 12; ++k) j[k] = k;
  EXPECT_EQ(rt::as_jacobian(static_cast<const double*>(j), 2)(5, 1), 11.0);

  const auto fwd = [](const double* q, double* out) {
    rt::as_matrix4(out) = rt::forward(kPuma, q);
  };
  const double q[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  EXPECT_EQ(rt::eval_forward(fwd, q), rt::forward(kPuma, q));
}

// ---------------------------------------------------------------------------------------------
// verify(): the reference posing as a generated robot must pass; corrupted ones must not.

rt::RobotFunctions reference_as_generated(const DhTable& table) {
  rt::RobotFunctions f;
  f.table = table;
  f.forward = [table](const double* q, double* t) { rt::as_matrix4(t) = rt::forward(table, q); };
  f.jacobian = [table](const double* q, double* j) {
    rt::as_jacobian(j, table.dof) = rt::jacobian(table, q);
  };
  f.frames = [table](const double* q, double* t) {
    const std::vector<Eigen::Matrix4d> frames = rt::frames(table, q);
    for (int i = 0; i < table.dof; ++i) rt::as_matrix4(t + 16 * i) = frames[i];
  };
  return f;
}

TEST(Verify, ReferencePassesItself) {
  rt::RobotFunctions f = reference_as_generated(kScara);
  f.task_rows = {0, 1, 2, 5};
  f.det = [](const double* q) { return 0.325 * 0.275 * std::sin(q[1]); };
  const rt::VerifyReport r = rt::verify(f, 200, 77);
  EXPECT_EQ(r.configurations, 200);
  EXPECT_TRUE(r.frames_checked);
  EXPECT_TRUE(r.det_checked);
  EXPECT_TRUE(r.within(1e-12, 1e-7)) << r;
}

TEST(Verify, DetectsWrongJacobianColumn) {
  rt::RobotFunctions f = reference_as_generated(kPuma);
  f.jacobian = [](const double* q, double* j) {
    Eigen::MatrixXd m = rt::jacobian(kPuma, q);
    m.col(3) *= -1.0;
    rt::as_jacobian(j, kPuma.dof) = m;
  };
  const rt::VerifyReport r = rt::verify(f, 20, 1);
  EXPECT_LE(r.forward_max_abs_error, 1e-15);
  EXPECT_GT(r.jacobian_max_abs_error, 0.5);
  EXPECT_GT(r.jacobian_fd_max_abs_error, 0.5);
  EXPECT_FALSE(r.within(1e-9, 1e-6));
}

TEST(Verify, DetectsWrongDeterminantSign) {
  rt::RobotFunctions f = reference_as_generated(kScara);
  f.task_rows = {0, 1, 2, 5};
  f.det = [](const double* q) { return -0.325 * 0.275 * std::sin(q[1]); };
  EXPECT_GT(rt::verify(f, 50, 2).det_max_rel_error, 0.1);
}

TEST(Verify, NanIsNeverAPass) {
  rt::RobotFunctions f = reference_as_generated(kPuma);
  f.forward = [](const double* q, double* t) {
    rt::as_matrix4(t) = rt::forward(kPuma, q);
    t[0] = std::numeric_limits<double>::quiet_NaN();
  };
  const rt::VerifyReport r = rt::verify(f, 5, 3);
  EXPECT_TRUE(std::isnan(r.forward_max_abs_error));
  EXPECT_FALSE(r.within(1e9, 1e9));
}

// The shape of a traits struct over a generated header: raw-pointer statics plus table().
struct ScaraTraits {
  static DhTable table() { return kScara; }
  static void forward(const double* q, double* t) { rt::as_matrix4(t) = rt::forward(kScara, q); }
  static void jacobian(const double* q, double* j) {
    rt::as_jacobian(j, kScara.dof) = rt::jacobian(kScara, q);
  }
  static double det(const double* q) { return 0.325 * 0.275 * std::sin(q[1]); }
  static std::vector<int> task_rows() { return {0, 1, 2, 5}; }
  static rt::JointLimits limits() { return {{-3.0, 3.0}, {-2.5, 2.5}, {0.0, 0.2}, {-3.0, 3.0}}; }
};

struct MinimalPumaTraits {
  static DhTable table() { return kPuma; }
  static void forward(const double* q, double* t) { rt::as_matrix4(t) = rt::forward(kPuma, q); }
  static void jacobian(const double* q, double* j) {
    rt::as_jacobian(j, kPuma.dof) = rt::jacobian(kPuma, q);
  }
};

static_assert(rt::RobotTraits<ScaraTraits> && rt::RobotTraits<MinimalPumaTraits>);

TEST(Verify, TraitsDetectOptionalMembers) {
  const rt::VerifyReport scara = rt::verify<ScaraTraits>(100, 8);
  EXPECT_FALSE(scara.frames_checked);
  EXPECT_TRUE(scara.det_checked);
  EXPECT_TRUE(scara.within(1e-12, 1e-7)) << scara;

  const rt::VerifyReport puma = rt::verify<MinimalPumaTraits>(100, 9);
  EXPECT_FALSE(puma.frames_checked);
  EXPECT_FALSE(puma.det_checked);
  EXPECT_TRUE(puma.within(1e-12, 1e-7)) << puma;
}

}  // namespace
