// Issue 19 item 1: generated code ignored angle parameters set at run time. The arm of the issue
// (tests/robots/angle_params.yaml: alpha tw and -tw, theta th and -th) generated at build time,
// with tw and th moved (tw = 0 among them) and checked against the runtime reference built from a
// DH table written out here by hand, not from the spec parser or the generator.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <kinegen/robots/angle_params.hpp>
#include <kinegen/runtime/reference.hpp>
#include <random>
#include <string>
#include <vector>

namespace r = kinegen::robots::angle_params;
namespace rt = kinegen::runtime;

namespace {

// The spec's rows at p, by hand: a, alpha, d, theta.
struct Table {
  rt::DhRow rows[3];
  rt::DhTable table() const { return {rt::Convention::Standard, 3, rows}; }
};

Table table_at(const r::Params& p) {
  return {{{rt::JointType::Revolute, p.a1, p.tw, 0.0, p.th},
           {rt::JointType::Revolute, p.a2, -p.tw, 0.0, 0.0},
           {rt::JointType::Revolute, p.a3, 0.0, 0.0, -p.th}}};
}

std::vector<r::Params> moved_params() {
  std::vector<r::Params> out;
  auto with = [](double tw, double th) {
    r::Params p;
    p.tw = tw;
    p.th = th;
    return p;
  };
  out.push_back(with(0.0, 0.3));   // the case: no twist at all
  out.push_back(with(0.7, 0.0));   // no offset
  out.push_back(with(0.0, 0.0));   // both gone
  out.push_back(with(-1.2, 2.5));  // other signs and quadrants
  out.push_back(with(M_PI / 2, -0.4));
  r::Params all = with(1.9, -2.2);  // the lengths moved as well
  all.a1 = 0.45, all.a2 = 0.15, all.a3 = 0.6;
  out.push_back(all);
  return out;
}

std::string describe(const r::Params& p) {
  return "tw=" + std::to_string(p.tw) + " th=" + std::to_string(p.th) +
         " a=" + std::to_string(p.a1) + "," + std::to_string(p.a2) + "," + std::to_string(p.a3);
}

TEST(AngleParams, ForwardJacobianAndDetFollowParams) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const r::Params& p : moved_params()) {
    const Table t = table_at(p);
    for (int k = 0; k < 1000; ++k) {
      const double q[3] = {angle(rng), angle(rng), angle(rng)};
      double T[16], J[18];
      r::forward(q, p, T);
      r::jacobian(q, p, J);
      const Eigen::Matrix4d Tr = rt::forward(t.table(), q);
      const Eigen::MatrixXd Jr = rt::jacobian(t.table(), q);
      for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
          ASSERT_NEAR(T[4 * c + row], Tr(row, c), 1e-12) << describe(p);
      for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 6; ++row)
          ASSERT_NEAR(J[6 * c + row], Jr(row, c), 1e-12) << describe(p);
      // task rows vx vy vz: the top three rows, determinant by Eigen's LU
      const double ref = Jr.topRows(3).partialPivLu().determinant();
      ASSERT_NEAR(r::det_jacobian(q, p), ref, 1e-12 * (1 + std::fabs(ref))) << describe(p);
    }
  }
}

// The symptom of the issue: with tw = 0 the arm is planar (every axis along z0), so the tool
// never leaves the plane z = 0 and det J vanishes; the baked code kept the old twist.
TEST(AngleParams, ZeroTwistMakesThePlanarArm) {
  r::Params p;
  p.tw = 0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    const double q[3] = {angle(rng), angle(rng), angle(rng)};
    double T[16], T0[16];
    r::forward(q, p, T);
    r::forward(q, r::Params{}, T0);
    ASSERT_NEAR(T[14], 0.0, 1e-15);
    ASSERT_NEAR(T[10], 1.0, 1e-15);
    ASSERT_NEAR(r::det_jacobian(q, p), 0.0, 1e-15);
    ASSERT_GT(std::fabs(T0[14]) + std::fabs(T0[10] - 1), 1e-6);  // the default arm is not planar
  }
}

// singular_factors() takes p too: the analysis factors det J as -a3 * sin(tw) * (...), so the
// factors named a3 and sin(tw) must be p.a3 and sin(p.tw), and their product (with the
// remaining factor, each to the first power) must be det J at the moved parameters.
TEST(AngleParams, SingularFactorsFollowParams) {
  ASSERT_EQ(r::num_singular_factors, 3);
  int i_a3 = -1, i_tw = -1, i_rest = -1;
  for (int i = 0; i < r::num_singular_factors; ++i) {
    const std::string name = r::singular_factor_name(i);
    (name == "a3" ? i_a3 : name == "sin(tw)" ? i_tw : i_rest) = i;
  }
  ASSERT_GE(i_a3, 0);
  ASSERT_GE(i_tw, 0);
  ASSERT_GE(i_rest, 0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const r::Params& p : moved_params()) {
    const Table t = table_at(p);
    for (int k = 0; k < 200; ++k) {
      const double q[3] = {angle(rng), angle(rng), angle(rng)};
      double f[3];
      r::singular_factors(q, p, f);
      ASSERT_EQ(f[i_a3], p.a3);
      ASSERT_NEAR(f[i_tw], std::sin(p.tw), 1e-15);
      const double ref = rt::jacobian(t.table(), q).topRows(3).partialPivLu().determinant();
      ASSERT_NEAR(-f[0] * f[1] * f[2], ref, 1e-12 * (1 + std::fabs(ref))) << describe(p);
    }
  }
}

// float and a batch scalar take the same run-time angles.
TEST(AngleParams, OtherScalarsFollowParams) {
  using Batch = Eigen::Array<double, 4, 1>;
  r::Params p;
  p.tw = -0.9;
  p.th = 1.3;
  const double q[3] = {0.4, -1.1, 2.0};
  double T[16];
  r::forward(q, p, T);
  const float qf[3] = {0.4f, -1.1f, 2.0f};
  float Tf[16];
  r::forward(qf, p, Tf);
  const Batch qb[3] = {Batch::Constant(0.4), Batch::Constant(-1.1), Batch::Constant(2.0)};
  Batch Tb[16];
  r::forward(qb, p, Tb);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(Tf[i], T[i], 2e-6);
    EXPECT_NEAR(Tb[i][2], T[i], 1e-15);
  }
}

}  // namespace
