// The general 6R inverse kinematics (kinegen/runtime/ik_general_6r.hpp, issue 15) tested as IKFast
// tests its solvers (DESIGN section 10): success (the sampled q is among inverse(forward(q)) to
// 1e-9, near-singular samples counted apart), wrong solutions (every returned solution's forward()
// equals the pose to 1e-10) and missing solutions against an independent count (the distinct
// converged solutions of the runtime's DLS solver from many random starts). Random standard-DH
// arms with twists of 30 and 60 degrees and others and every a and d non-zero, a Jaco-like arm
// (60 degree wrist twists), the published 16-solution example of Manocha and Canny, roots at
// joint 3 = pi; with KINEGEN_IK_GENERAL_HEADER (Release builds) also the generated inverse() of
// tests/robots/ik_general with random Params.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <kinegen/robots/jaco6.hpp>
#include <kinegen/robots/jaco6_spec.hpp>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/ik_general_6r.hpp>
#include <random>
#include <vector>

#include "support/dh_arm.hpp"
#ifdef KINEGEN_IK_GENERAL_HEADER
#include <kinegen/robots/ik_general.hpp>
#include <kinegen/robots/ik_general_spec.hpp>
#endif

namespace {

namespace rt = kinegen::runtime;
constexpr double kPi = 3.14159265358979323846;

using kinegen::test::DhArm;

// The arm under test, held statically (the DLS solver takes a type); fk and jac by DhArm, the
// solver's geometry from its zero configuration.
struct Arm {
  static inline DhArm arm{};
  static inline rt::DhRow rows[6]{};
  [[maybe_unused]] static constexpr int dof = 6;
  static void set(const DhArm& a) {
    arm = a;
    for (int j = 0; j < 6; ++j) rows[j] = {rt::JointType::Revolute, a.a[j], a.alpha[j], a.d[j], 0};
  }
  static rt::DhTable table() { return {rt::Convention::Standard, 6, rows}; }
  static void forward(const double* q, double* t) { arm.forward(q, t); }
  static void jacobian(const double* q, double* j) { arm.jacobian(q, j); }
  static rt::JointLimits limits() { return {}; }
  static std::vector<int> task_rows() { return {0, 1, 2, 3, 4, 5}; }
  static int inverse(const double* T, double* q) {
    double h[6][3], o[6][3], M[16];
    arm.geometry(h, o, M);
    auto fk = [](const double* x, double* F) { arm.forward(x, F); };
    auto jac = [](const double* x, double* J) { arm.jacobian(x, J); };
    auto fk_trig = [](const double* x, const double*, const double*, double* F) {
      arm.forward(x, F);
    };
    return rt::inverse_general_6r(h, o, M, T, fk, jac, fk_trig, 16, q);
  }
};

double wrapped(double a) { return std::fabs(std::remainder(a, 2 * kPi)); }

double pose_error(const double* a, const double* b) {
  double e = 0;
  for (int k = 0; k < 15; ++k)
    if (k % 4 != 3) e = std::max(e, std::fabs(a[k] - b[k]));
  return e;
}

double sigma_min(const double* J) {
  const Eigen::Map<const Eigen::Matrix<double, 6, 6>> m(J);
  return Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(m).singularValues()(5);
}

bool contains(const double* sols, int n, const double* q, double tol) {
  for (int k = 0; k < n; ++k) {
    double d = 0;
    for (int j = 0; j < 6; ++j) d = std::max(d, wrapped(sols[6 * k + j] - q[j]));
    if (d <= tol) return true;
  }
  return false;
}

struct Tally {
  int samples = 0, found = 0, near_singular = 0, near_singular_missed = 0, wrong = 0, nan = 0;
  int over_bound = 0, solutions = 0;
  double worst_pose = 0;
};

// Random q in [-pi, pi]^6 (joint 3 = pi where pi3 is set); A::inverse(T, q) and A::forward.
template <class A>
void ikfast(int samples, std::mt19937_64& rng, Tally& t, bool pi3 = false) {
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < samples; ++i) {
    double q[6], T[16], J[36], F[16], sols[6 * 16];
    for (double& x : q) x = U(rng);
    if (pi3) q[2] = kPi;
    A::forward(q, T);
    A::jacobian(q, J);
    const int n = A::inverse(T, sols);
    ++t.samples;
    t.solutions += n;
    if (n > 16) ++t.over_bound;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < 6; ++j)
        if (!std::isfinite(sols[6 * k + j])) ++t.nan;
      A::forward(sols + 6 * k, F);
      const double e = pose_error(F, T);
      t.worst_pose = std::max(t.worst_pose, e);
      if (!(e <= 1e-10)) ++t.wrong;
    }
    const bool ok = contains(sols, n, q, 1e-9);
    if (sigma_min(J) < 1e-6) {
      ++t.near_singular;
      if (!ok) ++t.near_singular_missed;
    } else if (ok) {
      ++t.found;
    } else {
      std::printf("missed q = %.17g %.17g %.17g %.17g %.17g %.17g (sigma_min %.3g, %d solutions)\n",
                  q[0], q[1], q[2], q[3], q[4], q[5], sigma_min(J), n);
    }
  }
}

// Success at least `rate` of the regular samples; no wrong, NaN or excess solutions.
void expect_clean(const char* what, const Tally& t, double rate) {
  const int regular = t.samples - t.near_singular;
  std::printf(
      "%s: %d samples, success %d of %d regular (near-singular %d, of them missed %d), wrong %d, "
      "worst pose error %.2e, %.2f solutions per pose\n",
      what, t.samples, t.found, regular, t.near_singular, t.near_singular_missed, t.wrong,
      t.worst_pose, double(t.solutions) / t.samples);
  EXPECT_GE(t.found, rate * regular) << what;
  EXPECT_EQ(t.wrong, 0) << what;
  EXPECT_EQ(t.nan, 0) << what;
  EXPECT_EQ(t.over_bound, 0) << what;
}

struct MissingTally {
  int poses = 0, dls_distinct = 0, returned = 0, missed = 0, poses_all_found = 0;
};

// The distinct converged solutions (merged at 1e-6, six values each) of the runtime's DLS solver
// from `starts` random starts on pose T: the independent count.
template <class A>
std::vector<double> dls_solutions(const double* T, int starts, std::mt19937_64& rng) {
  rt::IkOptions o;
  o.max_restarts = 0;
  const rt::IkSolver<A> dls(A{}, o);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  std::vector<double> found;
  for (int s = 0; s < starts; ++s) {
    double start[6];
    for (double& x : start) x = U(rng);
    const rt::IkResult r = dls.solve(T, start);
    if (r.status != rt::IkStatus::converged) continue;
    if (contains(found.data(), static_cast<int>(found.size() / 6), r.q.data(), 1e-6)) continue;
    found.insert(found.end(), r.q.begin(), r.q.begin() + 6);
  }
  return found;
}

// Per pose the distinct converged solutions of the DLS solver from `starts` random starts (merged
// at 1e-6); each must be among inverse()'s.
template <class A>
void missing(int poses, int starts, std::mt19937_64& rng, MissingTally& m) {
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < poses; ++i) {
    double q[6], T[16], J[36], sols[6 * 16];
    for (double& x : q) x = U(rng);
    A::forward(q, T);
    A::jacobian(q, J);
    if (sigma_min(J) < 1e-4) continue;
    ++m.poses;
    const int n = A::inverse(T, sols);
    m.returned += n;
    const std::vector<double> found = dls_solutions<A>(T, starts, rng);
    for (std::size_t k = 0; k < found.size(); k += 6) {
      ++m.dls_distinct;
      if (!contains(sols, n, found.data() + k, 1e-6)) {
        ++m.missed;
        std::printf("DLS solution not returned: %.17g %.17g %.17g %.17g %.17g %.17g\n", found[k],
                    found[k + 1], found[k + 2], found[k + 3], found[k + 4], found[k + 5]);
      }
    }
    if (static_cast<int>(found.size() / 6) >= n) ++m.poses_all_found;
  }
}

void report_missing(const char* what, const MissingTally& m, int starts) {
  std::printf(
      "%s: missing-solution count on %d poses, %d DLS starts each: %d distinct converged DLS "
      "solutions, inverse() returned %d, DLS found all of them on %d poses; missing %d\n",
      what, m.poses, starts, m.dls_distinct, m.returned, m.poses_all_found, m.missed);
}

// Heavy sweeps only without sanitizers (the Release stage of CI).
#ifndef KINEGEN_IK_MISSING_STARTS
#define KINEGEN_IK_MISSING_STARTS 30
#define KINEGEN_IK_SAMPLES 20
#else
#define KINEGEN_IK_SAMPLES 200
#endif
constexpr int kStarts = KINEGEN_IK_MISSING_STARTS;
constexpr int kSamples = KINEGEN_IK_SAMPLES;

// A random general arm: every a and d from +-[0.03, 0.5] m, every twist 30 or 60 degrees or from
// +-[0.3, 2.8] rad (a third each, random sign).
DhArm random_arm(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(0.03, 0.5), twist(0.3, 2.8);
  std::bernoulli_distribution sign(0.5);
  std::uniform_int_distribution<int> kind(0, 2);
  DhArm a;
  for (int j = 0; j < 6; ++j) {
    a.a[j] = (sign(rng) ? -1 : 1) * length(rng);
    a.d[j] = (sign(rng) ? -1 : 1) * length(rng);
    const int k = kind(rng);
    a.alpha[j] = (sign(rng) ? -1 : 1) * (k == 0 ? kPi / 6 : k == 1 ? kPi / 3 : twist(rng));
  }
  return a;
}

TEST(IkGeneral6r, RandomArms) {
  std::mt19937_64 rng(15);
  Tally t;
  MissingTally m;
  for (int k = 0; k < 30; ++k) {
    Arm::set(random_arm(rng));
    ikfast<Arm>(kSamples, rng, t);
    missing<Arm>(4, kStarts / 5, rng, m);
  }
  expect_clean("random general 6R arms", t, 0.999);
  report_missing("random general 6R arms", m, kStarts / 5);
  EXPECT_EQ(m.missed, 0);
  EXPECT_GT(m.dls_distinct, 30);
}

// The 14 equations (kinegen/runtime/ik_general_6r_closure.hpp, the algebra the generated ones are
// emitted by) hold at the joint angles of the pose, for every joint the closure may start at:
// (P0 + c Pc + s Ps) m34 = Q m01 with the products of the basis {1, cos, sin} of the joints, the
// pose from the arm's forward kinematics (not from the equations' links).
TEST(IkGeneral6r, ClosureEquationsHoldAtTheJointAngles) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  double worst = 0;
  int full_rank = 0, checks = 0;
  for (int arm = 0; arm < 20; ++arm) {
    const DhArm a = random_arm(rng);
    double h[6][3], o[6][3], M[16];
    a.geometry(h, o, M);
    for (int pose = 0; pose < 5; ++pose) {
      double q[6], T[16];
      for (double& x : q) x = U(rng);
      a.forward(q, T);
      const auto P = rt::ik_problem<double>(h, o, M, T);
      rt::ik6r::Rigid C[6], L[6];
      rt::ik6r::Solver::loop_links(P, C);
      rt::ik6r::DoubleAlgebra d;
      for (int k = 0; k < 6; ++k) {
        rt::ik6r::links_from(d, C, k, L);
        const auto e = rt::ik6r::closure_equations(d, L);
        double t[6];
        for (int i = 0; i < 6; ++i) t[i] = q[(k + i) % 6];
        const double b3[3] = {1, std::cos(t[3]), std::sin(t[3])};
        const double b4[3] = {1, std::cos(t[4]), std::sin(t[4])};
        const double b1[3] = {1, std::cos(-t[1]), std::sin(-t[1])};
        const double b0[3] = {1, std::cos(-t[0]), std::sin(-t[0])};
        Eigen::Matrix<double, 14, 8> Q;
        for (int r = 0; r < 14; ++r) {
          double left = 0, right = 0, size = 0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
              const double c = e.P0[r][3 * i + j] + std::cos(t[2]) * e.Pc[r][3 * i + j] +
                               std::sin(t[2]) * e.Ps[r][3 * i + j];
              left += c * b3[i] * b4[j];
              size += std::fabs(c);
              if (i || j) {
                right += e.Q[r][3 * i + j - 1] * b1[i] * b0[j];
                size += std::fabs(e.Q[r][3 * i + j - 1]);
                Q(r, 3 * i + j - 1) = e.Q[r][3 * i + j - 1];
              }
            }
          worst = std::max(worst, std::fabs(left - right) / size);
          ++checks;
        }
        const auto sv = Eigen::JacobiSVD<Eigen::Matrix<double, 14, 8>>(Q).singularValues();
        if (sv(7) > 1e-8 * sv(0)) ++full_rank;
      }
    }
  }
  std::printf("closure equations: %d rows, worst relative residual %.2e; Q of rank 8 in %d of %d\n",
              checks, worst, full_rank, checks / 14);
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(full_rank, checks / 14);  // general arms: no start degenerates
}

// Roots at joint 3 = pi: where the plain half-angle substitution has them at infinity.
TEST(IkGeneral6r, JointThreeAtPi) {
  std::mt19937_64 rng(16);
  Tally t;
  for (int k = 0; k < 10; ++k) {
    Arm::set(random_arm(rng));
    ikfast<Arm>(kSamples / 2, rng, t, true);
  }
  expect_clean("general 6R arms, joint 3 = pi", t, 1.0);
}

// A Jaco-like arm (Kinova's published DH table of the Jaco 2 with the 60 degree wrist): axes 1
// and 2 meet, axes 2 and 3 are parallel, the wrist axes do not meet in a point, so no closed-form
// family; the eliminated chain is special (the reversed chain is taken where Q loses rank).
DhArm jaco() {
  const double D1 = 0.2755, D2 = 0.41, D3 = 0.2073, D4 = 0.0741, D5 = 0.0741, D6 = 0.16,
               e2 = 0.0098;
  const double aa = kPi / 6, sa = std::sin(aa), s2a = std::sin(2 * aa), d4b = D3 + sa / s2a * D4,
               d5b = sa / s2a * (D4 + D5), d6b = sa / s2a * D5 + D6;
  DhArm a;
  const double alpha[6] = {kPi / 2, kPi, kPi / 2, kPi / 3, kPi / 3, kPi};
  const double len[6] = {0, D2, 0, 0, 0, 0}, d[6] = {D1, 0, -e2, -d4b, -d5b, -d6b};
  for (int j = 0; j < 6; ++j) a.a[j] = len[j], a.alpha[j] = alpha[j], a.d[j] = d[j];
  return a;
}

TEST(IkGeneral6r, JacoLikeArm) {
  std::mt19937_64 rng(17);
  Arm::set(jaco());
  Tally t;
  ikfast<Arm>(10 * kSamples, rng, t);
  expect_clean("Jaco-like arm", t, 0.999);
  MissingTally m;
  missing<Arm>(kStarts >= 500 ? 200 : 10, kStarts, rng, m);
  report_missing("Jaco-like arm", m, kStarts);
  EXPECT_EQ(m.missed, 0);
}

// The published example of Manocha and Canny (IEEE Trans. Robotics and Automation 10(5), 1994,
// section V.F, after problem 6 of Wampler and Morgan 1991, a variant of the arm of Manseur and Doty
// 1989): the standard-DH arm of their Table I (twists 90 and 1 degrees), the hand pose they print
// to four digits (projected onto the rotations; the signs are those that all sixteen rows of
// their Table III reproduce) and the sixteen real solutions of their Table III (degrees, two
// decimals). inverse() must return sixteen solutions, each within the table's rounding (and the
// pose's) of one row, and DLS from many random starts must find no other.
TEST(IkGeneral6r, ManochaCannyPublishedExample) {
  const double a[6] = {0.3, 1.0, 0.0, 1.5, 0.0, 0.0}, d[6] = {0.0, 0.0, 0.2, 0.0, 0.0, 0.0},
               alpha_deg[6] = {90, 1, 90, 1, 90, 1};
  DhArm arm;
  for (int j = 0; j < 6; ++j)
    arm.a[j] = a[j], arm.d[j] = d[j], arm.alpha[j] = alpha_deg[j] * kPi / 180;
  Arm::set(arm);
  const double printed[3][4] = {{-0.7601, -0.6416, 0.1022, -1.1401},
                                {0.1333, 0.0, 0.9910, 0.0},
                                {-0.6359, 0.7669, 0.0855, 0.0}};
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = printed[r][c];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  double T[16] = {};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T[4 * c + r] = R(r, c);
    T[12 + r] = printed[r][3];
  }
  T[15] = 1;
  const double table[16][6] = {{-96.28, -6.27, 179.96, 38.48, 52.55, -39.40},
                               {-120.78, 172.33, -179.07, 31.33, -146.71, 142.82},
                               {88.67, -176.72, -176.72, -63.24, 157.19, 140.43},
                               {113.84, 5.30, -177.74, -55.92, -62.98, -43.37},
                               {-178.12, 108.19, -147.73, -5.69, -164.67, 179.58},
                               {168.32, -103.89, 146.60, -17.24, -171.87, 98.16},
                               {-12.94, -105.09, -114.97, 3.02, 7.41, -79.42},
                               {2.51, 108.07, 112.04, -10.52, 0.00, -0.10},
                               {2.51, 108.07, -67.95, -169.47, 179.99, 179.89},
                               {-12.94, -105.09, 65.02, 176.97, 172.58, 100.57},
                               {168.32, -103.89, -33.39, -162.75, -8.12, -81.83},
                               {-178.12, 108.19, 32.26, -174.30, -15.32, -0.41},
                               {88.67, -176.72, 3.27, -116.75, 22.80, -39.56},
                               {-96.28, -6.27, -0.03, 141.51, 127.44, 140.59},
                               {-120.78, 172.33, 0.92, 148.66, -33.28, -37.17},
                               {113.84, 5.30, 2.25, -124.07, -117.01, 136.62}};
  double sols[6 * 16], F[16];
  const int n = Arm::inverse(T, sols);
  ASSERT_EQ(n, 16);
  for (int k = 0; k < n; ++k) {
    Arm::forward(sols + 6 * k, F);
    EXPECT_LE(pose_error(F, T), 1e-10);
  }
  // Each row matches one returned solution and no two rows the same one.
  double worst = 0;
  std::vector<bool> used(16, false);
  for (const auto& row : table) {
    int best = -1;
    double best_d = 1e9;
    for (int k = 0; k < n; ++k) {
      double dk = 0;
      for (int j = 0; j < 6; ++j) dk = std::max(dk, wrapped(sols[6 * k + j] - row[j] * kPi / 180));
      if (dk < best_d) best_d = dk, best = k;
    }
    ASSERT_GE(best, 0);
    EXPECT_FALSE(used[best]) << "two rows of the table match solution " << best;
    used[best] = true;
    worst = std::max(worst, best_d);
  }
  std::printf("Manocha-Canny example: %d solutions, worst deviation from Table III %.3f deg\n", n,
              worst * 180 / kPi);
  EXPECT_LE(worst * 180 / kPi, 0.05);
  std::mt19937_64 rng(18);
  const int starts = kStarts >= 500 ? 4000 : 300;
  const std::vector<double> found = dls_solutions<Arm>(T, starts, rng);
  for (std::size_t k = 0; k < found.size(); k += 6)
    EXPECT_TRUE(contains(sols, n, found.data() + k, 1e-6));
  std::printf("Manocha-Canny example: DLS from %d starts found %d distinct solutions\n", starts,
              static_cast<int>(found.size() / 6));
  if (kStarts >= 500) {
    EXPECT_EQ(static_cast<int>(found.size() / 6), 16);
  }
}

// The committed generated inverse() of robots/jaco6.yaml (Kinova's JACO, 60 degree wrist: the
// general 6R path on its emitted equations), against the Jaco-like test arm's numeric DH (the same
// table, the offsets written to 1e-6 m in the spec) and the DLS count.
namespace jaco6 = kinegen::robots::jaco6;
struct Jaco6 {
  [[maybe_unused]] static constexpr int dof = 6;
  static rt::DhTable table() { return jaco6::spec::table; }
  static void forward(const double* q, double* t) { jaco6::forward(q, jaco6::Params{}, t); }
  static void jacobian(const double* q, double* j) { jaco6::jacobian(q, jaco6::Params{}, j); }
  static rt::JointLimits limits() { return {}; }
  static std::vector<int> task_rows() { return {0, 1, 2, 3, 4, 5}; }
  static int inverse(const double* T, double* q) { return jaco6::inverse(T, jaco6::Params{}, q); }
};

TEST(IkGeneral6r, GeneratedJaco6) {
  static_assert(jaco6::max_ik_solutions == 16);
  // The spec is the test arm's table: forward() agrees to the offsets' rounding.
  const DhArm a = jaco();
  const double q[6] = {0.3, -1.2, 2.1, -0.4, 1.7, -2.5};
  double Ta[16], Tg[16];
  a.forward(q, Ta);
  Jaco6::forward(q, Tg);
  EXPECT_LT(pose_error(Ta, Tg), 1e-6);
  std::mt19937_64 rng(23);
  Tally t;
  ikfast<Jaco6>(5 * kSamples, rng, t);
  expect_clean("generated inverse() of jaco6", t, 0.999);
  MissingTally m;
  missing<Jaco6>(kStarts >= 500 ? 40 : 4, kStarts / 5, rng, m);
  report_missing("generated inverse() of jaco6", m, kStarts / 5);
  EXPECT_EQ(m.missed, 0);
  EXPECT_GT(m.dls_distinct, 0);
}

#ifdef KINEGEN_IK_GENERAL_HEADER
namespace gen = kinegen::robots::ik_general;

// The generated inverse() of tests/robots/ik_general (standard DH, every a, d and twist a
// parameter) on random Params: the same draws as random_arm().
struct Generated {
  static inline gen::Params params{};
  [[maybe_unused]] static constexpr int dof = 6;
  static rt::DhTable table() { return kinegen::robots::ik_general::spec::table; }
  static void forward(const double* q, double* t) { gen::forward(q, params, t); }
  static void jacobian(const double* q, double* j) { gen::jacobian(q, params, j); }
  static rt::JointLimits limits() { return {}; }
  static std::vector<int> task_rows() { return {0, 1, 2, 3, 4, 5}; }
  static int inverse(const double* T, double* q) { return gen::inverse(T, params, q); }
};

// The generated inverse() (its 14 equations emitted by the generator, in the frames of the spec's
// joints) against the runtime's solver on the same arm (the equations built in double from the
// screw geometry, in frames of its own): the same solutions on every pose.
TEST(IkGeneral6r, GeneratedEquationsGiveTheRuntimeSolversSolutions) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  int poses = 0, solutions = 0, differ = 0;
  for (int k = 0; k < 10; ++k) {
    const DhArm a = random_arm(rng);
    Arm::set(a);
    gen::Params& p = Generated::params;
    double* fields[18] = {&p.a1, &p.a2, &p.a3, &p.a4,  &p.a5,  &p.a6,  &p.d1,  &p.d2,  &p.d3,
                          &p.d4, &p.d5, &p.d6, &p.al1, &p.al2, &p.al3, &p.al4, &p.al5, &p.al6};
    for (int j = 0; j < 6; ++j)
      *fields[j] = a.a[j], *fields[6 + j] = a.d[j], *fields[12 + j] = a.alpha[j];
    for (int i = 0; i < 10; ++i) {
      double q[6], T[16], sg[6 * 16], sr[6 * 16];
      for (double& x : q) x = U(rng);
      a.forward(q, T);
      const int ng = Generated::inverse(T, sg), nr = Arm::inverse(T, sr);
      ++poses;
      solutions += ng;
      bool same = ng == nr;
      for (int s = 0; same && s < ng; ++s) same = contains(sr, nr, sg + 6 * s, 1e-9);
      if (!same) ++differ;
    }
  }
  Generated::params = {};
  std::printf("generated vs runtime equations: %d poses, %d solutions, %d poses differ\n", poses,
              solutions, differ);
  EXPECT_EQ(differ, 0);
  EXPECT_GT(solutions, 2 * poses);
}

TEST(IkGeneral6r, GeneratedInverseOnRandomArms) {
  static_assert(gen::max_ik_solutions == 16);
  std::mt19937_64 rng(19);
  Tally t;
  MissingTally m;
  for (int k = 0; k < 30; ++k) {
    const DhArm a = random_arm(rng);
    gen::Params& p = Generated::params;
    double* fields[18] = {&p.a1, &p.a2, &p.a3, &p.a4,  &p.a5,  &p.a6,  &p.d1,  &p.d2,  &p.d3,
                          &p.d4, &p.d5, &p.d6, &p.al1, &p.al2, &p.al3, &p.al4, &p.al5, &p.al6};
    for (int j = 0; j < 6; ++j)
      *fields[j] = a.a[j], *fields[6 + j] = a.d[j], *fields[12 + j] = a.alpha[j];
    ikfast<Generated>(kSamples / 4, rng, t);
    missing<Generated>(2, kStarts / 5, rng, m);
  }
  // float: the same solver (in double inside), the solutions to float round-off.
  float Tf[16], qf[6 * 16];
  double qd[6] = {0.1, -0.4, 0.9, 1.3, -2.0, 0.5}, Td[16];
  Generated::forward(qd, Td);
  for (int k = 0; k < 16; ++k) Tf[k] = static_cast<float>(Td[k]);
  EXPECT_GE(gen::inverse(Tf, Generated::params, qf), 1);
  Generated::params = {};
  expect_clean("generated inverse(), random general arms", t, 0.999);
  report_missing("generated inverse(), random general arms", m, kStarts / 5);
  EXPECT_EQ(m.missed, 0);
}
#endif

}  // namespace
