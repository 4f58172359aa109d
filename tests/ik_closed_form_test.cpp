// The generated closed-form inverse() tested as IKFast tests its solvers (DESIGN section 10): for
// random configurations q, inverse(forward(q)) contains q (modulo 2 pi, success rate), every
// returned solution reproduces the pose (wrong solutions), and no solution the numeric DLS solver
// finds from many random starts is absent (missing solutions); on the robots/ arms that get an
// inverse() and on random arms of each family (random lengths and signs set through Params).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <kinegen/robots/ik_cylindrical.hpp>
#include <kinegen/robots/ik_cylindrical_spec.hpp>
#include <kinegen/robots/ik_five_parallel.hpp>
#include <kinegen/robots/ik_five_parallel_spec.hpp>
#include <kinegen/robots/ik_five_wrist.hpp>
#include <kinegen/robots/ik_five_wrist_rows.hpp>
#include <kinegen/robots/ik_five_wrist_rows_spec.hpp>
#include <kinegen/robots/ik_five_wrist_spec.hpp>
#include <kinegen/robots/ik_gantry.hpp>
#include <kinegen/robots/ik_gantry_spec.hpp>
#include <kinegen/robots/ik_parallel.hpp>
#include <kinegen/robots/ik_parallel_13.hpp>
#include <kinegen/robots/ik_parallel_13_spec.hpp>
#include <kinegen/robots/ik_parallel_35.hpp>
#include <kinegen/robots/ik_parallel_35_spec.hpp>
#include <kinegen/robots/ik_parallel_46.hpp>
#include <kinegen/robots/ik_parallel_46_spec.hpp>
#include <kinegen/robots/ik_parallel_spec.hpp>
#include <kinegen/robots/ik_pieper.hpp>
#include <kinegen/robots/ik_pieper_spec.hpp>
#include <kinegen/robots/ik_skew_scara.hpp>
#include <kinegen/robots/ik_skew_scara_spec.hpp>
#include <kinegen/robots/ik_wrist_first.hpp>
#include <kinegen/robots/ik_wrist_first_spec.hpp>
#include <kinegen/robots/planar3r.hpp>
#include <kinegen/robots/planar3r_spec.hpp>
#include <kinegen/robots/puma560.hpp>
#include <kinegen/robots/puma560_spec.hpp>
#include <kinegen/robots/rx90.hpp>
#include <kinegen/robots/rx90_spec.hpp>
#include <kinegen/robots/scara.hpp>
#include <kinegen/robots/scara_spec.hpp>
#include <kinegen/robots/stanford.hpp>
#include <kinegen/robots/stanford_spec.hpp>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/ik_select.hpp>
#include <random>
#include <vector>

namespace {

namespace rt = kinegen::runtime;
constexpr double kPi = 3.14159265358979323846;

// One arm of a generated namespace with its Params held statically (the DLS solver takes a type).
#define KINEGEN_IK_ARM(TYPE, NS, LENGTHS)                                                      \
  struct TYPE {                                                                                \
    static inline kinegen::robots::NS::Params params{};                                        \
    [[maybe_unused]] static constexpr int dof = 6;                                             \
    static constexpr unsigned lengths = LENGTHS; /* length joints: not compared modulo 2 pi */ \
    static constexpr int max_solutions = kinegen::robots::NS::max_ik_solutions;                \
    static kinegen::runtime::DhTable table() { return kinegen::robots::NS::spec::table; }      \
    static void forward(const double* q, double* t) {                                          \
      kinegen::robots::NS::forward(q, params, t);                                              \
    }                                                                                          \
    static void jacobian(const double* q, double* j) {                                         \
      kinegen::robots::NS::jacobian(q, params, j);                                             \
    }                                                                                          \
    template <class S>                                                                         \
    static int inverse(const S* t, S* q) {                                                     \
      return kinegen::robots::NS::inverse(t, params, q);                                       \
    }                                                                                          \
    template <class S>                                                                         \
    static void forward_s(const S* q, S* t) {                                                  \
      kinegen::robots::NS::forward(q, params, t);                                              \
    }                                                                                          \
    static kinegen::runtime::JointLimits limits() { return {}; }                               \
    static std::vector<int> task_rows() { return {0, 1, 2, 3, 4, 5}; }                         \
  };
KINEGEN_IK_ARM(Puma, puma560, 0u)
KINEGEN_IK_ARM(Ur5, ur5, 0u)
KINEGEN_IK_ARM(Rx90, rx90, 0u)
KINEGEN_IK_ARM(Pieper, ik_pieper, 0u)
KINEGEN_IK_ARM(Parallel, ik_parallel, 0u)
KINEGEN_IK_ARM(WristFirst, ik_wrist_first, 0u)
KINEGEN_IK_ARM(Parallel35, ik_parallel_35, 0u)
KINEGEN_IK_ARM(Parallel13, ik_parallel_13, 0u)
KINEGEN_IK_ARM(Parallel46, ik_parallel_46, 0u)
KINEGEN_IK_ARM(Stanford, stanford, 4u)
KINEGEN_IK_ARM(Cylindrical, ik_cylindrical, 6u)
KINEGEN_IK_ARM(Gantry, ik_gantry, 7u)
#undef KINEGEN_IK_ARM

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

bool contains(const double* sols, int n, const double* q, double tol, unsigned lengths = 0) {
  for (int k = 0; k < n; ++k) {
    double d = 0;
    for (int j = 0; j < 6; ++j)
      d = std::max(d, (lengths >> j) & 1u ? std::fabs(sols[6 * k + j] - q[j])
                                          : wrapped(sols[6 * k + j] - q[j]));
    if (d <= tol) return true;
  }
  return false;
}

// The length joints' values drawn from the stroke 0.1..1 m.
template <class A, class Dist>
void stroke(double* q, Dist& U, std::mt19937_64& rng) {
  for (int j = 0; j < 6; ++j)
    if ((A::lengths >> j) & 1u) q[j] = 0.1 + 0.9 * (U(rng) + kPi) / (2 * kPi);
}

struct Tally {
  int samples = 0, found = 0, near_singular = 0, near_singular_missed = 0, wrong = 0, nan = 0;
  int over_bound = 0;
  double worst_pose = 0;
};

// Random q in [-pi, pi]^6: q must be among inverse(forward(q)) to 1e-9 unless the Jacobian's
// smallest singular value is below 1e-6 (counted apart); every solution reproduces the pose.
template <class A>
void ikfast(int samples, std::mt19937_64& rng, Tally& t) {
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < samples; ++i) {
    double q[6], T[16], J[36], F[16];
    std::vector<double> sols(6 * A::max_solutions + 6);
    for (double& x : q) x = U(rng);
    stroke<A>(q, U, rng);
    A::forward(q, T);
    A::jacobian(q, J);
    const int n = A::inverse(T, sols.data());
    ++t.samples;
    if (n > A::max_solutions) ++t.over_bound;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < 6; ++j)
        if (!std::isfinite(sols[6 * k + j])) ++t.nan;
      A::forward(sols.data() + 6 * k, F);
      const double e = pose_error(F, T);
      t.worst_pose = std::max(t.worst_pose, e);
      if (!(e <= 1e-10)) ++t.wrong;
    }
    const bool ok = contains(sols.data(), n, q, 1e-9, A::lengths);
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

void expect_clean(const char* what, const Tally& t) {
  std::printf(
      "%s: %d samples, success %d of %d regular (near-singular %d, of them missed %d), wrong %d, "
      "worst pose error %.2e\n",
      what, t.samples, t.found, t.samples - t.near_singular, t.near_singular,
      t.near_singular_missed, t.wrong, t.worst_pose);
  EXPECT_EQ(t.found, t.samples - t.near_singular) << what;
  EXPECT_EQ(t.wrong, 0) << what;
  EXPECT_EQ(t.nan, 0) << what;
  EXPECT_EQ(t.over_bound, 0) << what;
}

// Missing solutions against an independent count: per pose the distinct converged solutions of
// the numeric DLS solver from `starts` random starts (joint angles wrapped, merged at 1e-6); each
// must be among inverse()'s. Counts the DLS solutions and inverse()'s on those poses.
struct MissingTally {
  int poses = 0, dls_distinct = 0, returned = 0, missed = 0;
  int poses_all_found = 0;  // poses where DLS found every solution inverse() returned
};

template <class A>
void missing(int poses, int starts, std::mt19937_64& rng, MissingTally& m) {
  rt::IkOptions o;
  o.max_restarts = 0;
  const rt::IkSolver<A> dls(A{}, o);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < poses; ++i) {
    double q[6], T[16], J[36];
    for (double& x : q) x = U(rng);
    stroke<A>(q, U, rng);
    A::forward(q, T);
    A::jacobian(q, J);
    if (sigma_min(J) < 1e-4) continue;
    ++m.poses;
    std::vector<double> sols(6 * A::max_solutions), found;
    const int n = A::inverse(T, sols.data());
    m.returned += n;
    for (int s = 0; s < starts; ++s) {
      double start[6];
      for (double& x : start) x = U(rng);
      stroke<A>(start, U, rng);
      const rt::IkResult r = dls.solve(T, start);
      if (r.status != rt::IkStatus::converged) continue;
      const int distinct = static_cast<int>(found.size() / 6);
      if (contains(found.data(), distinct, r.q.data(), 1e-6, A::lengths)) continue;
      found.insert(found.end(), r.q.begin(), r.q.begin() + 6);
      ++m.dls_distinct;
      if (!contains(sols.data(), n, r.q.data(), 1e-6, A::lengths)) ++m.missed;
    }
    if (static_cast<int>(found.size() / 6) >= n) ++m.poses_all_found;
  }
}

// DLS starts per pose for the missing-solution count: the 500 of issue 14 where the tests are
// built without sanitizers (the Release stage of CI), fewer under them, where every DLS
// iteration costs ten times as much.
#ifndef KINEGEN_IK_MISSING_STARTS
#define KINEGEN_IK_MISSING_STARTS 30
#endif
constexpr int kMissingStarts = KINEGEN_IK_MISSING_STARTS;

void report_missing(const char* what, const MissingTally& m, int starts) {
  std::printf(
      "%s: missing-solution count on %d poses, %d DLS starts each: %d distinct converged DLS "
      "solutions, inverse() returned %d, DLS found all of them on %d poses; missing %d\n",
      what, m.poses, starts, m.dls_distinct, m.returned, m.poses_all_found, m.missed);
}

// A random arm of the family: every length drawn from +-[0.03, 0.5] m, every twist parameter
// from +-[0.3, 2.8] rad.
struct Randomize {
  std::mt19937_64& rng;
  void operator()(const char* name, double& v) const {
    std::uniform_real_distribution<double> length(0.03, 0.5), twist(0.3, 2.8);
    std::bernoulli_distribution sign(0.5);
    const bool is_twist = name[0] == 't';
    v = (sign(rng) ? -1 : 1) * (is_twist ? twist(rng) : length(rng));
  }
};

template <class A, class Visit>
void run_family(const char* name, int arms, int samples, Visit visit) {
  std::mt19937_64 rng(15);
  Tally t;
  MissingTally m;
  const int starts = kMissingStarts / 5;
  for (int a = 0; a < arms; ++a) {
    A::params = {};
    visit(A::params, Randomize{rng});
    ikfast<A>(samples, rng, t);
    missing<A>(4, starts, rng, m);
  }
  A::params = {};
  expect_clean(name, t);
  report_missing(name, m, starts);
  EXPECT_EQ(m.missed, 0) << name;
  EXPECT_GT(m.dls_distinct, arms) << name;
}

template <class A>
void run_robot(const char* name, int samples) {
  std::mt19937_64 rng(14);
  Tally t;
  ikfast<A>(samples, rng, t);
  expect_clean(name, t);
  MissingTally m;
  missing<A>(200, kMissingStarts, rng, m);
  report_missing(name, m, kMissingStarts);
  EXPECT_EQ(m.missed, 0) << name;
  EXPECT_GE(m.poses, 190) << name;
  // The count is independent only if DLS finds most solutions: with 500 starts on a regular
  // pose it finds all of them on nearly every pose.
  if (kMissingStarts >= 500) {
    EXPECT_GE(m.poses_all_found, m.poses * 9 / 10) << name;
  }
}

TEST(IkClosedForm, Puma560) { run_robot<Puma>("puma560", 10000); }
TEST(IkClosedForm, Ur5) { run_robot<Ur5>("ur5", 10000); }
TEST(IkClosedForm, Rx90) { run_robot<Rx90>("rx90", 10000); }
// Joint 3 prismatic (stroke 0.1..1 m sampled; inverse() returns the reflected stroke too).
TEST(IkClosedForm, Stanford) { run_robot<Stanford>("stanford", 10000); }

TEST(IkClosedForm, RandomSphericalWristArms) {
  run_family<Pieper>("random spherical-wrist arms", 30, 300,
                     [](auto& p, Randomize r) { kinegen::robots::ik_pieper::visit_params(p, r); });
}
TEST(IkClosedForm, RandomParallelAxesArms) {
  run_family<Parallel>("random joints-2-4-parallel arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_parallel::visit_params(p, r);
  });
}

// The families on the chain read backwards: a spherical wrist at joints 1-3, joints 3-5 parallel.
TEST(IkClosedForm, RandomWristFirstArms) {
  run_family<WristFirst>("random wrist-at-joints-1-3 arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_wrist_first::visit_params(p, r);
  });
}
TEST(IkClosedForm, RandomParallel35Arms) {
  run_family<Parallel35>("random joints-3-5-parallel arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_parallel_35::visit_params(p, r);
  });
}

// Joints 1-3 parallel with axes 5 and 6 meeting, and the same read backwards (joints 4-6
// parallel, axes 1 and 2 meeting).
TEST(IkClosedForm, RandomParallel13Arms) {
  run_family<Parallel13>("random joints-1-3-parallel arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_parallel_13::visit_params(p, r);
  });
}
TEST(IkClosedForm, RandomParallel46Arms) {
  run_family<Parallel46>("random joints-4-6-parallel arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_parallel_46::visit_params(p, r);
  });
}

// Prismatic position joints with a spherical wrist: a cylindrical arm (joint 1 revolute, joints 2
// and 3 prismatic) and a gantry (joints 1-3 prismatic), every length, twist and the gantry's
// joint-2 angle random; strokes 0.1..1 m sampled, the solver's lengths unbounded.
TEST(IkClosedForm, RandomCylindricalArms) {
  run_family<Cylindrical>("random cylindrical arms", 30, 300, [](auto& p, Randomize r) {
    kinegen::robots::ik_cylindrical::visit_params(p, r);
  });
}
TEST(IkClosedForm, RandomGantryArms) {
  run_family<Gantry>("random gantry arms", 30, 300,
                     [](auto& p, Randomize r) { kinegen::robots::ik_gantry::visit_params(p, r); });
}

// Every returned solution reproduces T, none is NaN, no two are the same.
template <class A>
int check_solutions(const double* T, std::vector<double>& sols) {
  sols.assign(6 * A::max_solutions, 0.0);
  const int n = A::inverse(T, sols.data());
  EXPECT_LE(n, A::max_solutions);
  for (int k = 0; k < n; ++k) {
    double F[16];
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(sols[6 * k + j]));
    A::forward(sols.data() + 6 * k, F);
    EXPECT_LE(pose_error(F, T), 1e-10) << "solution " << k;
    for (int i = 0; i < k; ++i) {
      double d = 0;
      for (int j = 0; j < 6; ++j) d = std::max(d, wrapped(sols[6 * k + j] - sols[6 * i + j]));
      EXPECT_GT(d, 1e-7) << "solutions " << i << " and " << k << " are the same";
    }
  }
  return n;
}

// The documented rule at a wrist singularity: of two aligned axes the first is 0, the second
// takes the whole turn.
TEST(IkClosedForm, PumaWristSingularity) {
  const double q[6] = {0.3, -0.5, 0.4, 0.7, 0.0, -0.2};
  double T[16];
  Puma::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Puma>(T, sols);
  EXPECT_GE(n, 1);
  int singular = 0;
  for (int k = 0; k < n; ++k)
    if (wrapped(sols[6 * k + 4]) < 1e-9) {
      ++singular;
      EXPECT_EQ(sols[6 * k + 3], 0.0);
    }
  EXPECT_GE(singular, 1);
  const double rep[6] = {q[0], q[1], q[2], 0.0, 0.0, q[3] + q[5]};
  EXPECT_TRUE(contains(sols.data(), n, rep, 1e-9));
}

TEST(IkClosedForm, Ur5WristSingularity) {
  const double q[6] = {0.3, -0.9, 1.1, 0.4, 0.0, 0.6};
  double T[16];
  Ur5::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Ur5>(T, sols);
  EXPECT_GE(n, 1);
  int singular = 0;
  for (int k = 0; k < n; ++k)
    if (wrapped(sols[6 * k + 4]) < 1e-9) {
      ++singular;
      EXPECT_EQ(sols[6 * k + 5], 0.0);
    }
  EXPECT_GE(singular, 1);
}

// The wrist at joints 1-3 (solved on the reversed chain): at q2 = 0 the axes of joints 1 and 3
// line up; the documented rule is joint 3 = 0, joint 1 takes the whole turn.
TEST(IkClosedForm, WristFirstSingularity) {
  WristFirst::params = {};
  const double q[6] = {0.3, 0.0, 0.5, 0.4, -0.6, 0.2};
  double T[16];
  WristFirst::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<WristFirst>(T, sols);
  int singular = 0;
  for (int k = 0; k < n; ++k)
    if (wrapped(sols[6 * k + 1]) < 1e-9) {
      ++singular;
      EXPECT_EQ(sols[6 * k + 2], 0.0);
    }
  EXPECT_GE(singular, 1);
  const double rep[6] = {q[0] + q[2], 0.0, 0.0, q[3], q[4], q[5]};
  EXPECT_TRUE(contains(sols.data(), n, rep, 1e-9));
}

// Joints 1-3 parallel (about base z): where axis 6 (the tool's z column) lines up with them,
// joints 1, 2, 3 and 6 turn about four parallel axes (a continuum); the documented rule picks
// joint 6 so that the links a1 and a2 are at a right angle (cos q2 = 0), or as near to one as
// the circle joint 6 moves axis 3's point on reaches. Checked against the continuum as the DLS
// solver samples it from 300 random starts: no sampled solution has |cos q2| below the rule's.
// Joints 4 and 5 that line axis 6 up by Newton on the tool z column's x and y.
TEST(IkClosedForm, Parallel13WristSingularity) {
  Parallel13::params = {};
  double q[6] = {0.3, -0.7, 0.5, 0.4, 0.9, 0.6}, T[16];
  for (int it = 0; it < 50; ++it) {
    Parallel13::forward(q, T);
    double J[2][2], F[16];
    const double f[2] = {T[8], T[9]}, h = 1e-7;
    for (int c = 0; c < 2; ++c) {
      double x[6];
      std::copy(q, q + 6, x);
      x[3 + c] += h;
      Parallel13::forward(x, F);
      J[0][c] = (F[8] - f[0]) / h;
      J[1][c] = (F[9] - f[1]) / h;
    }
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    q[3] -= (J[1][1] * f[0] - J[0][1] * f[1]) / det;
    q[4] -= (J[0][0] * f[1] - J[1][0] * f[0]) / det;
  }
  Parallel13::forward(q, T);
  ASSERT_LT(std::hypot(T[8], T[9]), 1e-15);
  std::vector<double> sols;
  const int n = check_solutions<Parallel13>(T, sols);
  EXPECT_GE(n, 2);  // the two elbow branches at least
  double rule = 1;
  for (int k = 0; k < n; ++k) rule = std::min(rule, std::fabs(std::cos(sols[6 * k + 1])));
  rt::IkOptions o;
  o.max_restarts = 0;
  const rt::IkSolver<Parallel13> dls(Parallel13{}, o);
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  double sampled = 1;
  int converged = 0;
  for (int s = 0; s < 300; ++s) {
    double start[6];
    for (double& x : start) x = U(rng);
    const rt::IkResult r = dls.solve(T, start);
    if (r.status == rt::IkStatus::not_converged) continue;  // singular: within tolerance too
    ++converged;
    sampled = std::min(sampled, std::fabs(std::cos(r.q[1])));
  }
  std::printf(
      "joints-1-3 wrist singularity: %d solutions, rule |cos q2| %.3g, DLS (%d converged) "
      "least %.3g\n",
      n, rule, converged, sampled);
  EXPECT_GT(converged, 30);
  EXPECT_LE(rule, sampled + 1e-9);
}

// The prismatic-position arms at their wrist singularity (twists of joints 4 and 5 set to
// +-90 degrees, so that q5 = 0 lines axes 4 and 6 up): the rule of the spherical wrist, joint 4 =
// 0 and joint 6 takes the whole turn.
template <class A>
void prismatic_wrist_singularity(const char* name) {
  A::params = {};
  A::params.tw4 = kPi / 2;
  A::params.tw5 = -kPi / 2;
  double q[6] = {0.3, 0.5, 0.4, 0.7, 0.0, -0.2}, T[16];
  for (int j = 0; j < 3; ++j)
    if ((A::lengths >> j) & 1u) q[j] = 0.2 + 0.3 * j;
  A::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<A>(T, sols);
  int singular = 0;
  for (int k = 0; k < n; ++k)
    if (wrapped(sols[6 * k + 4]) < 1e-9) {
      ++singular;
      EXPECT_EQ(sols[6 * k + 3], 0.0) << name;
    }
  EXPECT_GE(singular, 1) << name;
  const double rep[6] = {q[0], q[1], q[2], 0.0, 0.0, q[3] + q[5]};
  EXPECT_TRUE(contains(sols.data(), n, rep, 1e-9, A::lengths)) << name;
  A::params = {};
}
TEST(IkClosedForm, PrismaticWristSingularity) {
  prismatic_wrist_singularity<Cylindrical>("ik_cylindrical");
  prismatic_wrist_singularity<Gantry>("ik_gantry");
}

// Joints 1-3 parallel with axis 5 lined up with them (twist 4 = twist 3 and q4 = pi: joints 1, 2,
// 3 and 5 parallel, a continuum): solutions are returned, every one is right, and the rule (the
// links of joints 1 and 2 at a right angle, or as near as reachable) does no worse than q.
TEST(IkClosedForm, Parallel13Axis5Aligned) {
  Parallel13::params = {};
  Parallel13::params.tw4 = Parallel13::params.tw3;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < 20; ++i) {
    double q[6], T[16];
    for (double& x : q) x = U(rng);
    q[3] = kPi;
    Parallel13::forward(q, T);
    std::vector<double> sols;
    const int n = check_solutions<Parallel13>(T, sols);
    EXPECT_GE(n, 1) << i;
    // q lies on the continuum the rule picks from: the rule's links are nearer a right angle.
    double rule = 1;
    for (int k = 0; k < n; ++k) rule = std::min(rule, std::fabs(std::cos(sols[6 * k + 1])));
    EXPECT_LE(rule, std::fabs(std::cos(q[1])) + 1e-9) << i;
  }
  Parallel13::params = {};
}

// The elbow stretched out: the two elbow branches meet and are returned once; q is among them.
TEST(IkClosedForm, Ur5StretchedElbow) {
  const double q[6] = {0.3, -0.9, 0.0, 0.4, 0.8, 0.6};
  double T[16];
  Ur5::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Ur5>(T, sols);
  EXPECT_TRUE(contains(sols.data(), n, q, 1e-6));
}

TEST(IkClosedForm, PumaStretchedElbow) {
  // Elbow: a3 cos q3 = d4 sin q3 puts the wrist centre on the far circle (q3 = atan2(a3, d4)).
  const double q3 = std::atan2(Puma::params.a3, Puma::params.d4);
  const double q[6] = {0.2, 0.4, q3, 0.5, 0.9, -0.3};
  double T[16];
  Puma::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Puma>(T, sols);
  EXPECT_TRUE(contains(sols.data(), n, q, 1e-6));
}

// Shoulder singularities (the factor kinegen analyze names "shoulder" is 0): the two branches of
// joint 1 meet; every solution is right, none twice, q among them.
TEST(IkClosedForm, ShoulderSingularities) {
  {
    const auto& p = Ur5::params;  // a2 c2 + a3 c23 + d5 s234 = 0
    const double q2 = -1.5, q3 = 3.1;
    const double q234 = std::asin(-(p.a2 * std::cos(q2) + p.a3 * std::cos(q2 + q3)) / p.d5);
    const double q[6] = {0.4, q2, q3, q234 - q2 - q3, 0.7, -0.5};
    double f[5], T[16];
    kinegen::robots::ur5::singular_factors(q, p, f);
    ASSERT_LT(std::fabs(f[4]), 1e-15);
    Ur5::forward(q, T);
    std::vector<double> sols;
    const int n = check_solutions<Ur5>(T, sols);
    EXPECT_TRUE(contains(sols.data(), n, q, 1e-6));
  }
  {
    const auto& p = Puma::params;  // a2 c2 + a3 c23 - d4 s23 = 0
    const double q2 = 0.3;
    const double q23 =
        std::acos(-p.a2 * std::cos(q2) / std::hypot(p.a3, p.d4)) - std::atan2(p.d4, p.a3);
    const double q[6] = {-0.6, q2, q23 - q2, 0.5, 0.9, -0.3};
    double f[4], T[16];
    kinegen::robots::puma560::singular_factors(q, p, f);
    ASSERT_LT(std::fabs(f[3]), 1e-15);
    Puma::forward(q, T);
    std::vector<double> sols;
    const int n = check_solutions<Puma>(T, sols);
    EXPECT_TRUE(contains(sols.data(), n, q, 1e-6));
  }
}

TEST(IkClosedForm, OutOfReachGivesNoSolution) {
  double q[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, T[16];
  std::vector<double> sols(48);
  Puma::forward(q, T);
  T[12] += 5.0;
  EXPECT_EQ(Puma::inverse(T, sols.data()), 0);
  Ur5::forward(q, T);
  T[14] += 5.0;
  EXPECT_EQ(Ur5::inverse(T, sols.data()), 0);
}

// inverse<float>: solutions whose FK (in double) reproduces the pose to float accuracy.
template <class A>
void float_solves(const char* name) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  int total = 0;
  for (int i = 0; i < 200; ++i) {
    float qf[6], Tf[16], sols[6 * A::max_solutions];
    for (float& x : qf) x = static_cast<float>(U(rng));
    A::forward_s(qf, Tf);
    const int n = A::inverse(Tf, sols);
    total += n;
    for (int k = 0; k < n; ++k) {
      double qd[6], F[16], Td[16];
      for (int j = 0; j < 6; ++j) qd[j] = sols[6 * k + j];
      for (int j = 0; j < 16; ++j) Td[j] = Tf[j];
      A::forward(qd, F);
      EXPECT_LE(pose_error(F, Td), 1e-4) << name;
    }
  }
  EXPECT_GT(total, 200) << name;
}
TEST(IkClosedForm, FloatPuma) { float_solves<Puma>("puma560"); }
TEST(IkClosedForm, FloatUr5) { float_solves<Ur5>("ur5"); }
TEST(IkClosedForm, FloatParallel13) { float_solves<Parallel13>("ik_parallel_13"); }
TEST(IkClosedForm, FloatParallel46) { float_solves<Parallel46>("ik_parallel_46"); }
TEST(IkClosedForm, FloatCylindrical) { float_solves<Cylindrical>("ik_cylindrical"); }
TEST(IkClosedForm, FloatGantry) { float_solves<Gantry>("ik_gantry"); }

}  // namespace

namespace {

// The runtime's choice among inverse()'s solutions: nearest to a reference within limits +-2 pi
// (each pose reached by two angles per joint), the 2 pi shift chosen per joint; and nothing where
// the limits exclude every solution.
TEST(IkClosedForm, NearestSolutionWithinLimits) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(-2 * kPi, 2 * kPi), noise(-0.05, 0.05);
  const rt::JointLimits limits(6, {-2 * kPi, 2 * kPi});
  int regular = 0;
  for (int i = 0; i < 500; ++i) {
    double q[6], ref[6], T[16], J[36];
    for (int j = 0; j < 6; ++j) {
      q[j] = U(rng);
      ref[j] = q[j] + noise(rng);
    }
    Ur5::forward(q, T);
    Ur5::jacobian(q, J);
    if (sigma_min(J) < 1e-3) continue;
    ++regular;
    double sols[6 * Ur5::max_solutions];
    const int n = Ur5::inverse(T, sols);
    const rt::SelectedSolution s = rt::nearest_solution(sols, n, 6, ref, limits);
    ASSERT_GE(s.index, 0);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(s.q[j], q[j], 1e-9) << "joint " << j;
      EXPECT_LE(std::fabs(s.q[j]), 2 * kPi);
    }
  }
  EXPECT_GT(regular, 400);
  double q[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, T[16], sols[6 * Ur5::max_solutions];
  Ur5::forward(q, T);
  const int n = Ur5::inverse(T, sols);
  rt::JointLimits narrow(6, {-kPi, kPi});
  narrow[0] = {1.0, 1.1};  // no solution has joint 1 there
  EXPECT_EQ(rt::nearest_solution(sols, n, 6, q, narrow).index, -1);
}

}  // namespace

namespace {

// Planar arms (issue 14, arms with fewer joints on their task rows): SCARA on vx vy vz wz and the
// planar 3R on vx vy wz. inverse() reads the position and one column's angle about z; the
// remaining entries of T are fixed by the arm. Tested as above on the robots' own lengths and on
// random ones (each length +-[0.03, 0.5] m), with the task Jacobian's sigma_min for the
// near-singular set and DLS on the task rows for the missing count.
#define KINEGEN_IK_PLANAR(TYPE, NS, PRISMATIC, READS_ALL, ROWS)                          \
  struct TYPE {                                                                          \
    static constexpr bool reads_all = READS_ALL; /* inverse() reads all of T */          \
    static constexpr int rows = ROWS;            /* the uncontrolled base axis, or -1 */ \
    using Robot = kinegen::robots::NS::spec::Robot;                                      \
    using Params = kinegen::robots::NS::Params;                                          \
    static constexpr int dof = kinegen::robots::NS::dof;                                 \
    static constexpr int prismatic = PRISMATIC;                                          \
    static constexpr int max_solutions = kinegen::robots::NS::max_ik_solutions;          \
    template <class S>                                                                   \
    static int inverse(const S* t, const Params& p, S* q) {                              \
      return kinegen::robots::NS::inverse(t, p, q);                                      \
    }                                                                                    \
    template <class S>                                                                   \
    static void forward(const S* q, const Params& p, S* t) {                             \
      kinegen::robots::NS::forward(q, p, t);                                             \
    }                                                                                    \
    template <class V>                                                                   \
    static void visit(Params& p, V v) {                                                  \
      kinegen::robots::NS::visit_params(p, v);                                           \
    }                                                                                    \
  };
KINEGEN_IK_PLANAR(PlanarScara, scara, 2, false, -1)
KINEGEN_IK_PLANAR(Planar3R, planar3r, -1, false, -1)
// A SCARA whose prismatic joint slides at 30 degrees to the vertical axes (issue 14).
KINEGEN_IK_PLANAR(SkewScara, ik_skew_scara, 2, false, -1)
// Five-joint arms on vx vy vz wx wy. ik_five_wrist (tool point off the wrist): inverse() solves
// the whole pose (the arm reaches a five-dimensional set of poses), DLS solutions on the task
// rows counted only where they reproduce the whole pose. ik_five_parallel and ik_five_wrist_rows:
// inverse() solves the controlled rows (position and the base z axis seen from the tool, T[2],
// T[6], T[10]); the target is forward(q) turned about the base z axis through its position by a
// random angle, and solutions are checked on those entries.
KINEGEN_IK_PLANAR(FiveWrist, ik_five_wrist, -1, true, -1)
KINEGEN_IK_PLANAR(FiveParallel, ik_five_parallel, -1, false, 2)
KINEGEN_IK_PLANAR(FiveWristRows, ik_five_wrist_rows, -1, false, 2)

// The error of F against T on the entries an arm controls: all of the pose, or (rows >= 0) the
// position and the row `rows` of the rotation.
template <class A>
double task_error(const double* F, const double* T) {
  if constexpr (A::rows < 0) {
    return pose_error(F, T);
  } else {
    double e = 0;
    for (int k = 12; k < 15; ++k) e = std::max(e, std::fabs(F[k] - T[k]));
    for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(F[4 * c + A::rows] - T[4 * c + A::rows]));
    return e;
  }
}

// T turned about the base axis `axis` through its position by t (the turn a rows arm does not
// control).
void turn_about_base(double* T, int axis, double t) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const double c = std::cos(t), s = std::sin(t);
  for (int col = 0; col < 3; ++col) {
    const double a = T[4 * col + i], b = T[4 * col + j];
    T[4 * col + i] = c * a - s * b;
    T[4 * col + j] = s * a + c * b;
  }
}
#undef KINEGEN_IK_PLANAR

template <class A>
double task_sigma_min(const typename A::Robot& r, const double* q) {
  double J[6 * A::dof];
  r.jacobian(q, J);
  const std::vector<int> rows = A::Robot::task_rows();
  Eigen::MatrixXd m(A::dof, A::dof);
  for (int i = 0; i < A::dof; ++i)
    for (int j = 0; j < A::dof; ++j) m(i, j) = J[6 * j + rows[static_cast<size_t>(i)]];
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
  return sv(A::dof - 1);
}

template <class A>
bool planar_contains(const double* sols, int n, const double* q, double tol) {
  for (int k = 0; k < n; ++k) {
    double d = 0;
    for (int j = 0; j < A::dof; ++j) {
      const double e = sols[A::dof * k + j] - q[j];
      d = std::max(d, j == A::prismatic ? std::fabs(e) : wrapped(e));
    }
    if (d <= tol) return true;
  }
  return false;
}

template <class A>
void random_q(std::mt19937_64& rng, double* q) {
  std::uniform_real_distribution<double> U(-kPi, kPi), stroke(0.0, 0.2);
  for (int j = 0; j < A::dof; ++j) q[j] = j == A::prismatic ? stroke(rng) : U(rng);
}

// The entries of T inverse() reads: the position (z only with the prismatic joint) and x, y of
// column 0 (both arms' tool x axis lies in the plane at q = 0); for a rows arm the position and
// the row `rows` of the rotation.
bool read_entry(int k, bool prismatic, int rows = -1) {
  if (rows >= 0) return k >= 12 || k == rows || k == 4 + rows || k == 8 + rows;
  return k == 0 || k == 1 || k == 12 || k == 13 || (prismatic && k == 14);
}

template <class A>
void planar_ikfast(const typename A::Robot& r, int samples, std::mt19937_64& rng, Tally& t) {
  for (int i = 0; i < samples; ++i) {
    double q[A::dof], T[16], F[16], sols[A::dof * A::max_solutions],
        other[A::dof * A::max_solutions];
    random_q<A>(rng, q);
    r.forward(q, T);
    if constexpr (A::rows >= 0)
      turn_about_base(T, A::rows, std::uniform_real_distribution<double>(-kPi, kPi)(rng));
    const int n = A::inverse(T, r.p, sols);
    ++t.samples;
    if (n > A::max_solutions) ++t.over_bound;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < A::dof; ++j)
        if (!std::isfinite(sols[A::dof * k + j])) ++t.nan;
      r.forward(sols + A::dof * k, F);
      const double e = task_error<A>(F, T);
      t.worst_pose = std::max(t.worst_pose, e);
      if (!(e <= 1e-10)) ++t.wrong;
    }
    // The entries not read change nothing.
    double U[16];
    if constexpr (A::reads_all)
      std::copy(T, T + 16, U);
    else
      for (int k = 0; k < 16; ++k)
        U[k] = read_entry(k, A::prismatic >= 0, A::rows) ? T[k] : T[k] + 0.37;
    const int m = A::inverse(U, r.p, other);
    if (m != n || !std::equal(sols, sols + A::dof * n, other)) ++t.wrong;
    const bool ok = planar_contains<A>(sols, n, q, 1e-9);
    if (task_sigma_min<A>(r, q) < 1e-6) {
      ++t.near_singular;
      if (!ok) ++t.near_singular_missed;
    } else if (ok) {
      ++t.found;
    } else {
      std::printf("missed q =");
      for (int j = 0; j < A::dof; ++j) std::printf(" %.17g", q[j]);
      std::printf(" (task sigma_min %.3g, %d solutions)\n", task_sigma_min<A>(r, q), n);
    }
  }
}

// Damped least squares on the controlled equations of a rows arm, independent of inverse() and
// of the runtime solver's pose error: the position and R(q)^T e_k - u (d(R^T e_k)/dq_j =
// R^T (e_k x w_j), w_j joint j's angular Jacobian column), from `start`; true where it reaches
// the entries to 1e-12.
template <class A>
bool rows_dls(const typename A::Robot& r, const double* T, double* q) {
  constexpr int n = A::dof, k = A::rows;
  double lambda = 1e-3;
  double F[16], J[6 * n];
  r.forward(q, F);
  double err = task_error<A>(F, T);
  for (int it = 0; it < 100 && err > 1e-12; ++it) {
    r.jacobian(q, J);
    Eigen::Matrix<double, 6, n> G;
    Eigen::Matrix<double, 6, 1> e;
    for (int i = 0; i < 3; ++i) e(i) = T[12 + i] - F[12 + i];
    for (int c = 0; c < 3; ++c) e(3 + c) = T[4 * c + k] - F[4 * c + k];
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d w(J[6 * j + 3], J[6 * j + 4], J[6 * j + 5]);
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k).cross(w);
      for (int i = 0; i < 3; ++i) G(i, j) = J[6 * j + i];
      for (int c = 0; c < 3; ++c)
        G(3 + c, j) = F[4 * c] * d(0) + F[4 * c + 1] * d(1) + F[4 * c + 2] * d(2);
    }
    const Eigen::Matrix<double, n, n> H =
        G.transpose() * G + lambda * Eigen::Matrix<double, n, n>::Identity();
    const Eigen::Matrix<double, n, 1> dq = H.ldlt().solve(G.transpose() * e);
    double y[n], Fy[16];
    for (int j = 0; j < n; ++j) y[j] = q[j] + dq(j);
    r.forward(y, Fy);
    const double ey = task_error<A>(Fy, T);
    if (ey < err) {
      std::copy(y, y + n, q);
      std::copy(Fy, Fy + 16, F);
      err = ey;
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10;
      if (lambda > 1e6) break;
    }
  }
  for (int j = 0; j < n; ++j) q[j] = std::remainder(q[j], 2 * kPi);
  return err <= 1e-12;
}

template <class A>
void planar_missing(const typename A::Robot& r, int poses, int starts, std::mt19937_64& rng,
                    MissingTally& m) {
  rt::IkOptions o;
  o.max_restarts = 0;
  const rt::IkSolver<typename A::Robot> dls(r, o);
  for (int i = 0; i < poses; ++i) {
    double q[A::dof], T[16], sols[A::dof * A::max_solutions];
    random_q<A>(rng, q);
    r.forward(q, T);
    if constexpr (A::rows >= 0)
      turn_about_base(T, A::rows, std::uniform_real_distribution<double>(-kPi, kPi)(rng));
    if (task_sigma_min<A>(r, q) < 1e-4) continue;
    ++m.poses;
    const int n = A::inverse(T, r.p, sols);
    m.returned += n;
    std::vector<double> found;
    for (int s = 0; s < starts; ++s) {
      double start[A::dof];
      random_q<A>(rng, start);
      if constexpr (A::rows >= 0) {
        if (!rows_dls<A>(r, T, start)) continue;
        const int distinct = static_cast<int>(found.size() / A::dof);
        if (planar_contains<A>(found.data(), distinct, start, 1e-6)) continue;
        found.insert(found.end(), start, start + A::dof);
        ++m.dls_distinct;
        if (!planar_contains<A>(sols, n, start, 1e-6)) ++m.missed;
        continue;
      }
      const rt::IkResult res = dls.solve(T, start);
      if (res.status != rt::IkStatus::converged) continue;
      if constexpr (A::reads_all) {
        double F[16];
        r.forward(res.q.data(), F);
        if (!(task_error<A>(F, T) <= 1e-8)) continue;
      }
      const int distinct = static_cast<int>(found.size() / A::dof);
      if (planar_contains<A>(found.data(), distinct, res.q.data(), 1e-6)) continue;
      found.insert(found.end(), res.q.begin(), res.q.begin() + A::dof);
      ++m.dls_distinct;
      if (!planar_contains<A>(sols, n, res.q.data(), 1e-6)) ++m.missed;
    }
    if (static_cast<int>(found.size()) / A::dof >= n) ++m.poses_all_found;
  }
}

template <class A>
void run_planar_own(const char* name, typename A::Robot& r, std::mt19937_64& rng) {
  Tally t;
  planar_ikfast<A>(r, 10000, rng, t);
  expect_clean(name, t);
  MissingTally m;
  planar_missing<A>(r, 200, kMissingStarts, rng, m);
  report_missing(name, m, kMissingStarts);
  EXPECT_EQ(m.missed, 0) << name;
  EXPECT_GE(m.poses, 190) << name;
  if (kMissingStarts >= 500) {
    EXPECT_GE(m.poses_all_found, m.poses * 9 / 10) << name;
  }
}

template <class A>
void run_planar_random(const char* name, typename A::Robot& r, std::mt19937_64& rng) {
  Tally rt_;
  MissingTally rm;
  for (int a = 0; a < 30; ++a) {
    A::visit(r.p, Randomize{rng});
    planar_ikfast<A>(r, 300, rng, rt_);
    planar_missing<A>(r, 4, kMissingStarts / 5, rng, rm);
  }
  const std::string random = std::string("30 random ") + name + " arms";
  expect_clean(random.c_str(), rt_);
  report_missing(random.c_str(), rm, kMissingStarts / 5);
  EXPECT_EQ(rm.missed, 0) << random;
}

// parts: 1 the arm's own parameters, 2 the 30 random arms, 3 both.
template <class A>
void run_planar(const char* name, int parts = 3) {
  std::mt19937_64 rng(24);
  typename A::Robot r;
  if (parts & 1) run_planar_own<A>(name, r, rng);
  if (parts & 2) run_planar_random<A>(name, r, rng);
}

TEST(IkClosedForm, PlanarScara) { run_planar<PlanarScara>("scara"); }
TEST(IkClosedForm, Planar3R) { run_planar<Planar3R>("planar3r"); }
// inverse<float> on the five-joint arms: right to float accuracy (checked in double).
template <class A>
void five_float(const char* name) {
  const typename A::Robot r;
  std::mt19937_64 rng(6);
  int total = 0;
  for (int i = 0; i < 200; ++i) {
    double qd[A::dof], Td[16], F[16], x[A::dof];
    float Tf[16], sf[A::dof * A::max_solutions];
    random_q<A>(rng, qd);
    r.forward(qd, Td);
    for (int k = 0; k < 16; ++k) Tf[k] = static_cast<float>(Td[k]);
    const int n = A::inverse(Tf, r.p, sf);
    total += n;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < A::dof; ++j) x[j] = sf[A::dof * k + j];
      r.forward(x, F);
      EXPECT_LE(task_error<A>(F, Td), 1e-4) << name;
    }
  }
  EXPECT_GT(total, 150) << name;
}
TEST(IkClosedForm, FiveJointFloat) {
  five_float<FiveWrist>("ik_five_wrist");
  five_float<FiveParallel>("ik_five_parallel");
  five_float<FiveWristRows>("ik_five_wrist_rows");
}
// The SCARA with the slanted prismatic joint: the IKFast-style figures on its own and 30 random
// arms, inverse<float>, and its singular poses (the elbow stretched or folded in the plane,
// where the two branches meet in one solution): found by bisection on the task Jacobian's
// determinant along joint 2, every solution right to 1e-10 and the pose's own q among them.
TEST(IkClosedForm, SkewScara) {
  run_planar<SkewScara>("ik_skew_scara");
  five_float<SkewScara>("ik_skew_scara");
  const SkewScara::Robot r;
  std::mt19937_64 rng(1414);
  auto det = [&](double* q, double q2) {
    q[1] = q2;
    double J[6 * 4];
    r.jacobian(q, J);
    const std::vector<int> rows = SkewScara::Robot::task_rows();
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m(i, j) = J[6 * j + rows[static_cast<size_t>(i)]];
    return m.determinant();
  };
  int checked = 0;
  for (int pose = 0; pose < 30; ++pose) {
    double q[4];
    random_q<SkewScara>(rng, q);
    const int grid = 64;
    for (int g = 0; g < grid; ++g) {
      double lo = -kPi + 2 * kPi * g / grid, hi = lo + 2 * kPi / grid;
      const double dlo = det(q, lo);
      if (!(dlo * det(q, hi) < 0)) continue;
      for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        const double mid = (lo + hi) / 2;
        (det(q, mid) * dlo > 0 ? lo : hi) = mid;
      }
      q[1] = (lo + hi) / 2;
      double T[16], F[16], sols[4 * SkewScara::max_solutions];
      r.forward(q, T);
      const int n = SkewScara::inverse(T, r.p, sols);
      EXPECT_GE(n, 1) << "pose " << pose;
      for (int k = 0; k < n; ++k) {
        r.forward(sols + 4 * k, F);
        EXPECT_LE(pose_error(F, T), 1e-10) << "pose " << pose;
      }
      // At the tangency the angle is fixed only to the square root of the rounding (1e4 eps
      // slack in trig(): about 2e-6 rad), the pose to second order.
      EXPECT_TRUE(planar_contains<SkewScara>(sols, n, q, 1e-5)) << "pose " << pose;
      EXPECT_LT(task_sigma_min<SkewScara>(r, q), 1e-6);
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);
  std::printf("ik_skew_scara: %d singular poses (elbow stretched or folded)\n", checked);
}
TEST(IkClosedForm, FiveJointWrist) { run_planar<FiveWrist>("ik_five_wrist", 1); }
TEST(IkClosedForm, FiveJointWristRandom) { run_planar<FiveWrist>("ik_five_wrist", 2); }
TEST(IkClosedForm, FiveJointParallel) { run_planar<FiveParallel>("ik_five_parallel", 1); }
TEST(IkClosedForm, FiveJointParallelRandom) { run_planar<FiveParallel>("ik_five_parallel", 2); }
TEST(IkClosedForm, FiveJointWristRows) { run_planar<FiveWristRows>("ik_five_wrist_rows", 1); }
TEST(IkClosedForm, FiveJointWristRowsRandom) { run_planar<FiveWristRows>("ik_five_wrist_rows", 2); }

// Singular poses of the rows arms, each a continuum, and the rule the header documents: joint
// `joint` (0-based), whose axis lines up with the base z axis through a point it leaves in place,
// turns the tool about that line, which the entries read do not see; inverse() returns the
// representative with that joint at 0. Set up by solving for one joint `by` (Newton on the
// direction of axis `axis` (0-based), or on the tool point's x, y with two joints).
template <class A>
double axis_tilt(const typename A::Robot& r, double* q, int axis) {
  double J[6 * A::dof];
  r.jacobian(q, J);
  return std::hypot(J[6 * axis + 3], J[6 * axis + 4]);
}

template <class A>
void expect_rows_rule(const typename A::Robot& r, const double* q, int joint, const char* what,
                      int& checked, bool others_kept = true) {
  ++checked;
  double T[16], F[16], sols[A::dof * A::max_solutions];
  r.forward(q, T);
  turn_about_base(T, 2, 0.7);
  const int n = A::inverse(T, r.p, sols);
  EXPECT_GE(n, 1) << what;
  for (int k = 0; k < n; ++k) {
    r.forward(sols + A::dof * k, F);
    EXPECT_LE(task_error<A>(F, T), 1e-10) << what;
  }
  double rep[A::dof];
  std::copy(q, q + A::dof, rep);
  rep[joint] = 0;
  bool ok = planar_contains<A>(sols, n, rep, 1e-7);
  // Where the other joints move with it: some solution has the joint at 0.
  for (int k = 0; k < n && !others_kept && !ok; ++k)
    ok = std::fabs(sols[A::dof * k + joint]) <= 1e-12;
  EXPECT_TRUE(ok) << what;
  if (!ok) {
    std::printf("%s: q =", what);
    for (int j = 0; j < A::dof; ++j) std::printf(" %.17g", q[j]);
    std::printf(", %d solutions:\n", n);
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < A::dof; ++j) std::printf(" %.12g", sols[A::dof * k + j]);
      std::printf("\n");
    }
  }
}

// Newton on joints b1, b2 until the axis of joint `axis` is along z (d w / d q_b = h_b x w).
template <class A>
bool align_axis(const typename A::Robot& r, double* q, int axis, int b1, int b2) {
  for (int it = 0; it < 60; ++it) {
    double J[6 * A::dof];
    r.jacobian(q, J);
    const Eigen::Vector3d w(J[6 * axis + 3], J[6 * axis + 4], J[6 * axis + 5]);
    if (std::hypot(w(0), w(1)) < 1e-15) return true;
    const Eigen::Vector3d h1(J[6 * b1 + 3], J[6 * b1 + 4], J[6 * b1 + 5]);
    if (b2 < 0) {  // w sweeps a circle about h1: the angle from z to it in the plane normal to h1
      const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
      q[b1] += std::atan2(h1.dot(w.cross(z)), w.dot(z) - h1.dot(w) * h1.dot(z));
      continue;
    }
    const Eigen::Vector3d h2(J[6 * b2 + 3], J[6 * b2 + 4], J[6 * b2 + 5]);
    const Eigen::Vector3d d1 = h1.cross(w), d2 = h2.cross(w);
    const Eigen::Vector3d target(0, 0, w(2) < 0 ? -1.0 : 1.0);
    Eigen::Matrix<double, 3, 2> G;
    G << d1, d2;
    const Eigen::Vector2d d = G.colPivHouseholderQr().solve(target - w);
    q[b1] += d(0);
    q[b2] += d(1);
  }
  return axis_tilt<A>(r, q, axis) < 1e-13;
}

// Newton on joints b1, b2 until the tool point is on the z axis.
template <class A>
bool tool_on_z(const typename A::Robot& r, double* q, int b1, int b2) {
  for (int it = 0; it < 60; ++it) {
    double T[16], J[6 * A::dof];
    r.forward(q, T);
    if (std::hypot(T[12], T[13]) < 1e-15) return true;
    r.jacobian(q, J);
    Eigen::Matrix2d G;
    G << J[6 * b1], J[6 * b2], J[6 * b1 + 1], J[6 * b2 + 1];
    const Eigen::Vector2d d = G.fullPivLu().solve(Eigen::Vector2d(-T[12], -T[13]));
    q[b1] += d(0);
    q[b2] += d(1);
  }
  double T[16];
  r.forward(q, T);
  return std::hypot(T[12], T[13]) < 1e-13;
}

TEST(IkClosedForm, FiveJointRowsSingular) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    {  // axes 4 and 5 meet at the tool point: axis 4 or axis 5 along z through it.
      const FiveWristRows::Robot r;
      double q[5];
      for (double& x : q) x = U(rng);
      if (align_axis<FiveWristRows>(r, q, 3, 2, -1))
        expect_rows_rule<FiveWristRows>(r, q, 3, "ik_five_wrist_rows, axis 4 along z", checked);
      else
        ADD_FAILURE() << "no alignment";
      for (double& x : q) x = U(rng);
      if (align_axis<FiveWristRows>(r, q, 4, 2, 3))
        expect_rows_rule<FiveWristRows>(r, q, 4, "ik_five_wrist_rows, axis 5 along z", checked);
      else
        ADD_FAILURE() << "no alignment";
      for (double& x : q) x = U(rng);
      if (tool_on_z<FiveWristRows>(r, q, 1, 2))
        expect_rows_rule<FiveWristRows>(r, q, 0, "ik_five_wrist_rows, tool point on axis 1",
                                        checked);
    }
    {  // joints 2-4 parallel: the tool point on axis 1.
      const FiveParallel::Robot r;
      double q[5];
      for (double& x : q) x = U(rng);
      if (tool_on_z<FiveParallel>(r, q, 1, 2))
        expect_rows_rule<FiveParallel>(r, q, 0, "ik_five_parallel, tool point on axis 1", checked);
      for (double& x : q) x = U(rng);
      if (align_axis<FiveParallel>(r, q, 4, 3, -1))
        expect_rows_rule<FiveParallel>(r, q, 4, "ik_five_parallel, axis 5 along z", checked, false);
      else
        ADD_FAILURE() << "no alignment";
    }
  }
  std::printf("rows arms: %d singular poses checked\n", checked);
  EXPECT_GE(checked, 50);
}

// Out of reach: no solution; the stretched elbow: one; float: right to float accuracy.
TEST(IkClosedForm, PlanarEdges) {
  const Planar3R::Robot r;
  double q[3] = {0.3, 0.0, -0.4}, T[16], sols[6];
  r.forward(q, T);
  EXPECT_EQ(Planar3R::inverse(T, r.p, sols), 1);
  EXPECT_TRUE(planar_contains<Planar3R>(sols, 1, q, 1e-6));
  T[12] += 2.0;
  EXPECT_EQ(Planar3R::inverse(T, r.p, sols), 0);
  const PlanarScara::Robot s;
  std::mt19937_64 rng(5);
  int total = 0;
  for (int i = 0; i < 200; ++i) {
    double qd[4], Td[16], F[16];
    float Tf[16], sf[8];
    random_q<PlanarScara>(rng, qd);
    s.forward(qd, Td);
    for (int k = 0; k < 16; ++k) Tf[k] = static_cast<float>(Td[k]);
    const int n = PlanarScara::inverse(Tf, s.p, sf);
    total += n;
    for (int k = 0; k < n; ++k) {
      double x[4];
      for (int j = 0; j < 4; ++j) x[j] = sf[4 * k + j];
      s.forward(x, F);
      EXPECT_LE(pose_error(F, Td), 1e-4);
    }
  }
  EXPECT_GT(total, 300);
}

}  // namespace
