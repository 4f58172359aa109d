// Inverse kinematics of arms with a free joint (IKFast's convention: a seven-joint arm whose
// generated inverse(T, free, p, q) takes the free joint's value): the six-joint view of the arm
// the closed-form solvers work on, and a sweep over free values for planners. Scalar S: double,
// float.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "kinegen/runtime/ik_closed_form.hpp"
#include "kinegen/runtime/ik_select.hpp"

namespace kinegen::runtime {

// The arm with joint `free_joint` held at `value`, seen as a six-joint arm by the solver: its
// forward(), jacobian() and forward-from-trig insert the free joint, and the six-joint solutions
// become Dof-joint ones (the free joint's value as given, not wrapped). `solve(fk, jac, fk_trig,
// q6)` is the six-joint solver, writing at most Capacity solutions of six values at q6.
template <int Dof, int Capacity, class S, class Fk, class Jac, class FkTrig, class Solve>
int inverse_free_joint(const int* free_joints, const S* free, Fk fk, Jac jac, FkTrig fk_trig,
                       Solve solve, S* q) {
  static_assert(Dof == 7, "one free joint of a seven-joint arm");
  using std::cos;
  using std::sin;
  const int k = free_joints[0];
  const S fc = cos(free[0]), fs = sin(free[0]);
  auto full = [&](const S* x, S* y) {
    for (int j = 0, i = 0; j < Dof; ++j) y[j] = j == k ? free[0] : x[i++];
  };
  auto fk6 = [&](const S* x, S* F) {
    S y[Dof];
    full(x, y);
    fk(y, F);
  };
  auto jac6 = [&](const S* x, S* J) {
    S y[Dof], Jf[6 * Dof];
    full(x, y);
    jac(y, Jf);
    for (int j = 0, i = 0; j < Dof; ++j)
      if (j != k) {
        for (int r = 0; r < 6; ++r) J[6 * i + r] = Jf[6 * j + r];
        ++i;
      }
  };
  auto fk_trig6 = [&](const S* x, const S* qc, const S* qs, S* F) {
    S y[Dof], yc[Dof], ys[Dof];
    for (int j = 0, i = 0; j < Dof; ++j) {
      y[j] = j == k ? free[0] : x[i];
      yc[j] = j == k ? fc : qc[i];
      ys[j] = j == k ? fs : qs[i];
      if (j != k) ++i;
    }
    fk_trig(y, yc, ys, F);
  };
  S sub[6 * Capacity];
  const int n = solve(fk6, jac6, fk_trig6, sub);
  for (int i = 0; i < n; ++i) full(sub + 6 * i, q + Dof * i);
  return n;
}

// Evenly spaced values of a free joint: `count` of them from lo to hi, both ends included
// (count 1: the middle).
inline std::vector<double> free_joint_grid(double lo, double hi, int count) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i)
    v.push_back(count == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (count - 1));
  return v;
}

struct SweptSolution {
  std::vector<double> q;  // all joints, angles shifted by multiples of 2 pi towards the seed
  double distance = 0;    // Euclidean, to the seed
  double free_value = 0;  // the free joint's value it was solved at
};

// For planners: every solution of a pose over the free joint's values `grid`, nearest to `seed`
// first. `inverse(free, q)` is the generated inverse() at that pose (free: one value; q: room for
// max_solutions * dof values). Each solution is moved by 2 pi towards the seed within `limits`
// and dropped where that leaves it outside them, as nearest_solution() does.
template <class Inverse>
std::vector<SweptSolution> sweep_free_joint(Inverse inverse, int dof, int max_solutions,
                                            const double* seed, const std::vector<double>& grid,
                                            const JointLimits& limits = {},
                                            const bool* revolute = nullptr) {
  std::vector<SweptSolution> out;
  std::vector<double> q(static_cast<std::size_t>(max_solutions * dof));
  for (double f : grid) {
    const int n = inverse(&f, q.data());
    for (int i = 0; i < n; ++i) {
      SelectedSolution s = nearest_solution(q.data() + i * dof, 1, dof, seed, limits, revolute);
      if (s.index < 0) continue;
      out.push_back({std::move(s.q), s.distance, f});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const SweptSolution& a, const SweptSolution& b) {
    return a.distance < b.distance;
  });
  return out;
}

// The same over `count` values spanning the free joint's limits (lo, hi).
template <class Inverse>
std::vector<SweptSolution> sweep_free_joint(Inverse inverse, int dof, int max_solutions,
                                            const double* seed, int free_joint, int count,
                                            const JointLimits& limits,
                                            const bool* revolute = nullptr) {
  const auto& l = limits.at(static_cast<std::size_t>(free_joint));
  return sweep_free_joint(inverse, dof, max_solutions, seed,
                          free_joint_grid(l.first, l.second, count), limits, revolute);
}

}  // namespace kinegen::runtime
