// Choosing among the solutions a generated inverse() returns: the one nearest to a reference
// configuration (a robot's current q), within the joint limits, with each revolute angle moved by
// the multiple of 2 pi that brings it nearest to the reference inside its limits (inverse()
// returns angles in [-pi, pi]; a joint with limits +-2 pi reaches each pose twice).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "kinegen/runtime/sampling.hpp"

namespace kinegen::runtime {

struct SelectedSolution {
  int index = -1;         // into the solutions; -1: none within the limits
  std::vector<double> q;  // that solution, angles shifted by multiples of 2 pi
  double distance = std::numeric_limits<double>::infinity();  // Euclidean, to q_ref
};

// solutions: n solutions of dof values each (solution i at solutions + i * dof); limits: one
// (low, high) per joint, +-infinity where free (empty: all free); revolute: which joints' values
// are angles (nullptr: all).
inline SelectedSolution nearest_solution(const double* solutions, int n, int dof,
                                         const double* q_ref, const JointLimits& limits = {},
                                         const bool* revolute = nullptr) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  SelectedSolution best;
  std::vector<double> x(static_cast<std::size_t>(dof));
  for (int i = 0; i < n; ++i) {
    double d2 = 0;
    bool inside = true;
    for (int j = 0; j < dof && inside; ++j) {
      const double a = solutions[i * dof + j];
      const double lo = limits.empty() ? -INFINITY : limits[static_cast<std::size_t>(j)].first;
      const double hi = limits.empty() ? INFINITY : limits[static_cast<std::size_t>(j)].second;
      double v = a;
      if (!revolute || revolute[j]) {
        double k = std::nearbyint((q_ref[j] - a) / two_pi);
        if (std::isfinite(lo)) k = std::fmax(k, std::ceil((lo - a) / two_pi));
        if (std::isfinite(hi)) k = std::fmin(k, std::floor((hi - a) / two_pi));
        v = a + k * two_pi;
      }
      inside = v >= lo && v <= hi;
      x[static_cast<std::size_t>(j)] = v;
      d2 += (v - q_ref[j]) * (v - q_ref[j]);
    }
    if (inside && std::sqrt(d2) < best.distance) {
      best.index = i;
      best.q = x;
      best.distance = std::sqrt(d2);
    }
  }
  return best;
}

}  // namespace kinegen::runtime
