// The generated free-joint inverse() of seven-joint arms (IKFast's convention) tested as IKFast
// tests its solvers: for random q within the limits, inverse(forward(q), q_free) contains q
// (modulo 2 pi), every returned solution reproduces the pose, and no solution the numeric DLS
// solver finds with the free joint held (from many random starts) is absent; on robots/iiwa7.yaml,
// the Franka Panda of robots/urdf and 30 random S-R-S arms (tests/robots/ik_srs.yaml with random
// lengths, elbow offsets and signs). Then the singular poses and the runtime's sweep.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <kinegen/robots/iiwa7.hpp>
#include <kinegen/robots/iiwa7_spec.hpp>
#include <kinegen/robots/ik_free_general.hpp>
#include <kinegen/robots/ik_free_general_spec.hpp>
#include <kinegen/robots/ik_srs.hpp>
#include <kinegen/robots/ik_srs_spec.hpp>
#include <kinegen/robots/panda_arm.hpp>
#include <kinegen/robots/panda_arm_spec.hpp>
#include <kinegen/runtime/ik.hpp>
#include <kinegen/runtime/ik_free_joint.hpp>
#include <random>
#include <vector>

namespace {

namespace rt = kinegen::runtime;
constexpr double kPi = 3.14159265358979323846;

#define KINEGEN_FREE_ARM(TYPE, NS)                                              \
  struct TYPE {                                                                 \
    static inline kinegen::robots::NS::Params params{};                         \
    static constexpr int dof = kinegen::robots::NS::dof;                        \
    static constexpr int free = kinegen::robots::NS::ik_free_joints[0];         \
    static constexpr int max_solutions = kinegen::robots::NS::max_ik_solutions; \
    static void forward(const double* q, double* t) {                           \
      kinegen::robots::NS::forward(q, params, t);                               \
    }                                                                           \
    static void jacobian(const double* q, double* j) {                          \
      kinegen::robots::NS::jacobian(q, params, j);                              \
    }                                                                           \
    template <class S>                                                          \
    static int inverse(const S* t, const S* f, S* q) {                          \
      return kinegen::robots::NS::inverse(t, f, params, q);                     \
    }                                                                           \
    static rt::JointLimits limits() {                                           \
      return rt::spec_joint_limits(dof, kinegen::robots::NS::spec::has_limits,  \
                                   kinegen::robots::NS::spec::limits);          \
    }                                                                           \
  };
KINEGEN_FREE_ARM(Iiwa, iiwa7)
KINEGEN_FREE_ARM(Panda, panda_arm)
KINEGEN_FREE_ARM(Srs, ik_srs)
KINEGEN_FREE_ARM(FreeGeneral, ik_free_general)
#undef KINEGEN_FREE_ARM

// The generator's rule: joint 3 on both S-R-S arms (the elbow joint 4 would fix the shoulder-wrist
// distance), joint 4 on the Panda (its wrist axes do not meet; its shoulder axes 1-3 do).
static_assert(Iiwa::free == 2 && Iiwa::dof == 7 && Iiwa::max_solutions == 8);
static_assert(Srs::free == 2 && Panda::free == 3);
// tests/robots/ik_free_general: no joint leaves a closed form, so the middle joint 4 and the
// general 6R path on the other six (up to 16 solutions).
static_assert(FreeGeneral::free == 3 && FreeGeneral::max_solutions == 16);

// The six other joints as an arm of their own, the free joint held at `value`: the DLS solver's
// view for the independent count.
template <class A>
struct Held {
  static inline double value = 0;
  static void full(const double* x, double* y) {
    for (int j = 0, i = 0; j < 7; ++j) y[j] = j == A::free ? value : x[i++];
  }
  static rt::DhTable table() {
    static const rt::DhRow rows[6] = {};  // joint types only: all revolute
    return rt::make_table(rt::Convention::Standard, rows);
  }
  static void forward(const double* x, double* t) {
    double y[7];
    full(x, y);
    A::forward(y, t);
  }
  static void jacobian(const double* x, double* j) {
    double y[7], J[42];
    full(x, y);
    A::jacobian(y, J);
    for (int c = 0, i = 0; c < 7; ++c)
      if (c != A::free) {
        for (int r = 0; r < 6; ++r) j[6 * i + r] = J[6 * c + r];
        ++i;
      }
  }
};

double wrapped(double a) { return std::fabs(std::remainder(a, 2 * kPi)); }

double pose_error(const double* a, const double* b) {
  double e = 0;
  for (int k = 0; k < 15; ++k)
    if (k % 4 != 3) e = std::max(e, std::fabs(a[k] - b[k]));
  return e;
}

// The six other joints' Jacobian's smallest singular value at q.
template <class A>
double sigma_min(const double* q) {
  double x[6], J[36];
  for (int j = 0, i = 0; j < 7; ++j)
    if (j != A::free) x[i++] = q[j];
  Held<A>::value = q[A::free];
  Held<A>::jacobian(x, J);
  const Eigen::Map<const Eigen::Matrix<double, 6, 6>> m(J);
  return Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>>(m).singularValues()(5);
}

bool contains(const double* sols, int n, int dof, const double* q, double tol) {
  for (int k = 0; k < n; ++k) {
    double d = 0;
    for (int j = 0; j < dof; ++j) d = std::max(d, wrapped(sols[dof * k + j] - q[j]));
    if (d <= tol) return true;
  }
  return false;
}

// q within the limits where the arm has them (the random arms: [-pi, pi]).
template <class A>
void draw(double* q, std::mt19937_64& rng, bool limited) {
  const rt::JointLimits l = A::limits();
  for (int j = 0; j < 7; ++j) {
    const double lo = limited ? l[j].first : -kPi, hi = limited ? l[j].second : kPi;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
}

struct Tally {
  int samples = 0, found = 0, near_singular = 0, near_singular_missed = 0, wrong = 0, nan = 0;
  int over_bound = 0, free_changed = 0;
  double worst_pose = 0;
};

template <class A>
void ikfast(int samples, std::mt19937_64& rng, bool limited, Tally& t) {
  for (int i = 0; i < samples; ++i) {
    double q[7], T[16], F[16];
    std::vector<double> sols(7 * A::max_solutions);
    draw<A>(q, rng, limited);
    A::forward(q, T);
    const int n = A::inverse(T, q + A::free, sols.data());
    ++t.samples;
    if (n > A::max_solutions) ++t.over_bound;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < 7; ++j)
        if (!std::isfinite(sols[7 * k + j])) ++t.nan;
      if (sols[7 * k + A::free] != q[A::free]) ++t.free_changed;
      A::forward(sols.data() + 7 * k, F);
      const double e = pose_error(F, T);
      t.worst_pose = std::max(t.worst_pose, e);
      if (!(e <= 1e-10)) ++t.wrong;
    }
    const bool ok = contains(sols.data(), n, 7, q, 1e-9);
    if (sigma_min<A>(q) < 1e-6) {
      ++t.near_singular;
      if (!ok) ++t.near_singular_missed;
    } else if (ok) {
      ++t.found;
    } else {
      std::printf("missed q = %.17g %.17g %.17g %.17g %.17g %.17g %.17g (%d solutions)\n", q[0],
                  q[1], q[2], q[3], q[4], q[5], q[6], n);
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
  EXPECT_EQ(t.free_changed, 0) << what;
}

struct MissingTally {
  int poses = 0, dls_distinct = 0, returned = 0, missed = 0, poses_all_found = 0;
};

// Per pose the distinct converged solutions of DLS on the six other joints (free joint held at
// the pose's value) from `starts` random starts; each must be among inverse()'s.
template <class A>
void missing(int poses, int starts, std::mt19937_64& rng, bool limited, MissingTally& m) {
  rt::IkOptions o;
  o.max_restarts = 0;
  const rt::IkSolver<Held<A>> dls(Held<A>{}, o);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  for (int i = 0; i < poses; ++i) {
    double q[7], T[16];
    draw<A>(q, rng, limited);
    if (sigma_min<A>(q) < 1e-4) continue;
    A::forward(q, T);
    ++m.poses;
    std::vector<double> sols(7 * A::max_solutions), found;
    const int n = A::inverse(T, q + A::free, sols.data());
    m.returned += n;
    Held<A>::value = q[A::free];
    for (int s = 0; s < starts; ++s) {
      double start[6];
      for (double& x : start) x = U(rng);
      const rt::IkResult r = dls.solve(T, start);
      if (r.status != rt::IkStatus::converged) continue;
      double full[7];
      Held<A>::full(r.q.data(), full);
      const int distinct = static_cast<int>(found.size() / 7);
      if (contains(found.data(), distinct, 7, full, 1e-6)) continue;
      found.insert(found.end(), full, full + 7);
      ++m.dls_distinct;
      if (!contains(sols.data(), n, 7, full, 1e-6)) ++m.missed;
    }
    if (static_cast<int>(found.size() / 7) >= n) ++m.poses_all_found;
  }
}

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

// all_found: the percentage of poses on which DLS must find every solution inverse() returns, for
// the count to be independent (the Panda's eight solutions draw 500 DLS starts less evenly: it
// finds all of them on about 84% of the poses).
template <class A>
void run_robot(const char* name, int samples, int poses, int all_found) {
  std::mt19937_64 rng(15);
  Tally t;
  ikfast<A>(samples, rng, true, t);
  expect_clean(name, t);
  MissingTally m;
  missing<A>(poses, kMissingStarts, rng, true, m);
  report_missing(name, m, kMissingStarts);
  EXPECT_EQ(m.missed, 0) << name;
  EXPECT_GE(m.poses, poses * 3 / 4) << name;
  if (kMissingStarts >= 500) {
    EXPECT_GE(m.poses_all_found * 100, m.poses * all_found) << name;
  }
}

TEST(IkFreeJoint, Iiwa7) { run_robot<Iiwa>("iiwa7 (q3 free)", 10000, 200, 90); }
// 100 poses: the Panda's DLS count costs twice the iiwa's per pose.
TEST(IkFreeJoint, Panda) { run_robot<Panda>("panda_arm (joint 4 free)", 10000, 100, 80); }

// The general 6R path in the free joint's value (its emitted equations written in the free
// angle's cosine and sine).
TEST(IkFreeJoint, GeneralArm) {
  run_robot<FreeGeneral>("ik_free_general (joint 4 free, general 6R)", 2000, 60, 80);
}

// Random S-R-S arms: every length and elbow offset from +-[0.03, 0.5] m, random signs.
TEST(IkFreeJoint, RandomSrsArms) {
  std::mt19937_64 rng(15);
  Tally t;
  MissingTally m;
  const int starts = kMissingStarts / 5, arms = 30;
  for (int a = 0; a < arms; ++a) {
    Srs::params = {};
    kinegen::robots::ik_srs::visit_params(Srs::params, [&](const char* name, double& v) {
      (void)name;
      v = (std::bernoulli_distribution(0.5)(rng) ? -1 : 1) *
          std::uniform_real_distribution<double>(0.03, 0.5)(rng);
    });
    ikfast<Srs>(300, rng, false, t);
    missing<Srs>(4, starts, rng, false, m);
  }
  Srs::params = {};
  expect_clean("random S-R-S arms (joint 3 free)", t);
  report_missing("random S-R-S arms", m, starts);
  EXPECT_EQ(m.missed, 0);
  EXPECT_GT(m.dls_distinct, arms);
}

// Every returned solution reproduces T, keeps the free value, none is NaN, no two are the same.
template <class A>
int check_solutions(const double* T, double free, std::vector<double>& sols) {
  sols.assign(7 * A::max_solutions, 0.0);
  const int n = A::inverse(T, &free, sols.data());
  EXPECT_LE(n, A::max_solutions);
  for (int k = 0; k < n; ++k) {
    double F[16];
    for (int j = 0; j < 7; ++j) EXPECT_TRUE(std::isfinite(sols[7 * k + j]));
    EXPECT_EQ(sols[7 * k + A::free], free);
    A::forward(sols.data() + 7 * k, F);
    EXPECT_LE(pose_error(F, T), 1e-10) << "solution " << k;
    for (int i = 0; i < k; ++i) {
      double d = 0;
      for (int j = 0; j < 7; ++j) d = std::max(d, wrapped(sols[7 * k + j] - sols[7 * i + j]));
      EXPECT_GT(d, 1e-7) << "solutions " << i << " and " << k << " are the same";
    }
  }
  return n;
}

// The documented rule at the wrist singularity (q6 = 0: the axes of q5 and q7 line up): q5 is 0
// and q7 takes the whole turn.
TEST(IkFreeJoint, IiwaWristSingularity) {
  const double q[7] = {0.3, -0.5, 0.4, 0.9, 0.7, 0.0, -0.2};
  double T[16];
  Iiwa::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Iiwa>(T, q[2], sols);
  int singular = 0;
  for (int k = 0; k < n; ++k)
    if (wrapped(sols[7 * k + 5]) < 1e-9) {
      ++singular;
      EXPECT_EQ(sols[7 * k + 4], 0.0);
    }
  EXPECT_GE(singular, 1);
  const double rep[7] = {q[0], q[1], q[2], q[3], 0.0, 0.0, q[4] + q[6]};
  EXPECT_TRUE(contains(sols.data(), n, 7, rep, 1e-9));
}

// The elbow stretched out (q4 = 0): the two elbow branches meet and give one solution per
// shoulder and wrist branch; q itself is among them.
TEST(IkFreeJoint, IiwaElbowStretched) {
  const double q[7] = {0.3, -0.5, 0.4, 0.0, 0.7, 0.6, -0.2};
  double T[16];
  Iiwa::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Iiwa>(T, q[2], sols);
  EXPECT_GE(n, 1);
  EXPECT_TRUE(contains(sols.data(), n, 7, q, 1e-6));
}

// The shoulder singularity (q2 = q4 = 0: the wrist centre on axis 1): the rule puts q1 at 0.
TEST(IkFreeJoint, IiwaShoulderSingularity) {
  const double q[7] = {0.7, 0.0, 0.4, 0.0, 0.3, 0.5, -0.2};
  double T[16];
  Iiwa::forward(q, T);
  std::vector<double> sols;
  const int n = check_solutions<Iiwa>(T, q[2], sols);
  EXPECT_GE(n, 1);
  int rule = 0;
  for (int k = 0; k < n; ++k) rule += sols[7 * k] == 0.0;
  EXPECT_GE(rule, 1);
}

// A position beyond the arm's reach: no solution, no NaN.
TEST(IkFreeJoint, OutOfReach) {
  double T[16];
  const double q[7] = {0.1, 0.2, 0.3, 0.0, 0.4, 0.5, 0.6};
  Iiwa::forward(q, T);
  T[12] += 1.5;  // beyond the arm's reach
  std::vector<double> sols;
  EXPECT_EQ(check_solutions<Iiwa>(T, 0.3, sols), 0);
}

// inverse<float> on the iiwa: its solutions reproduce the pose to float round-off.
TEST(IkFreeJoint, Float) {
  const double q[7] = {0.3, -0.5, 0.4, 0.9, 0.7, 0.8, -0.2};
  double T[16];
  Iiwa::forward(q, T);
  float Tf[16], sols[7 * Iiwa::max_solutions];
  for (int k = 0; k < 16; ++k) Tf[k] = static_cast<float>(T[k]);
  const float f = 0.4f;
  const int n = Iiwa::inverse(Tf, &f, sols);
  EXPECT_GE(n, 1);
  for (int k = 0; k < n; ++k) {
    double x[7], F[16];
    for (int j = 0; j < 7; ++j) x[j] = sols[7 * k + j];
    Iiwa::forward(x, F);
    EXPECT_LE(pose_error(F, T), 1e-4);
  }
}

// The sweep: every solution over the grid, nearest to the seed first, within the limits, each
// reproducing the pose; with the seed's own free value in the grid the seed comes first.
TEST(IkFreeJoint, SweepNearestFirst) {
  const double q[7] = {0.3, -0.5, 0.4, 0.9, 0.7, 0.8, -0.2};
  double T[16];
  Iiwa::forward(q, T);
  std::vector<double> grid = rt::free_joint_grid(-1.0, 1.0, 9);
  grid.push_back(q[2]);
  auto inv = [&](const double* f, double* s) { return Iiwa::inverse(T, f, s); };
  const rt::JointLimits limits = Iiwa::limits();
  const auto all = rt::sweep_free_joint(inv, 7, Iiwa::max_solutions, q, grid, limits);
  ASSERT_GE(all.size(), grid.size());
  EXPECT_LE(all.front().distance, 1e-9);
  EXPECT_EQ(all.front().free_value, q[2]);
  for (size_t i = 0; i < all.size(); ++i) {
    double F[16];
    Iiwa::forward(all[i].q.data(), F);
    EXPECT_LE(pose_error(F, T), 1e-10);
    for (int j = 0; j < 7; ++j) {
      EXPECT_GE(all[i].q[j], limits[j].first);
      EXPECT_LE(all[i].q[j], limits[j].second);
    }
    if (i) {
      EXPECT_GE(all[i].distance, all[i - 1].distance);
    }
  }
  // Over the free joint's limits by count: the grid's ends are the limits.
  const auto by_count = rt::sweep_free_joint(inv, 7, Iiwa::max_solutions, q, 2, 5, limits);
  EXPECT_FALSE(by_count.empty());
  for (const auto& s : by_count)
    EXPECT_TRUE(std::fabs(std::fabs(s.free_value) - limits[2].second) < 1e-12 ||
                std::fabs(s.free_value) < limits[2].second);
}

}  // namespace
