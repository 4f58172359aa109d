// Distance to singularity, cheap enough to call every control cycle: the generated
// singular_factors() (the factors of det J, in `kinegen analyze` order) each divided by its
// link-length scale, so that 0 means on that singularity and ~1 means as far from it as the arm
// gets; and sigma_min of the task Jacobian, which sees every singularity, factored or not.
//
//   const kinegen::runtime::SingularityMonitor<Ur5> monitor;
//   const auto reading = monitor.read(q);  // reading.nearest_factor / nearest_name / sigma_min
//
// A factor's scale is the robot's singular_factor_scale(i) where it has one; otherwise the largest
// |f_i| over random configurations within the limits, measured once at construction. For a factor
// that is a length (UR5's a2*c2 + a3*c23 + d5*s234) that is the reach of the links it sums, for a
// bare sine it is 1, and a constant or parameter factor (a2) normalises to exactly 1, so it is
// never mistaken for a nearby singularity.
//
// Where the robot gives the factors' exact gradients (generated singular_factor_gradients()), the
// monitor also reports each factor's first-order joint-space distance |f_i| / |grad f_i|: how far
// q is from the set f_i = 0, in radians (metres for prismatic joints), to first order. Unlike the
// normalised value it needs no scale, and it is the step a planner must avoid.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "kinegen/runtime/dls.hpp"
#include "kinegen/runtime/robot.hpp"
#include "kinegen/runtime/sampling.hpp"

namespace kinegen::runtime {

struct SingularityReading {
  // Of the task Jacobian (rows task_rows()); in its mixed units (m/rad and 1/rad rows).
  double sigma_min = 0.0;
  int nearest_factor = -1;  // index into singular_factors(); -1 if the robot exposes none
  double nearest_distance = std::numeric_limits<double>::infinity();  // |f| / scale, >= 0
  std::string_view nearest_name;  // the factor's text (e.g. "s5") where the robot names it
  // The factor nearest in first-order joint-space distance |f| / |grad f| (rad, or m for
  // prismatic joints), where the robot gives singular_factor_gradients(); else -1 and infinity.
  int first_order_factor = -1;
  double first_order_distance = std::numeric_limits<double>::infinity();
};

// |f| / |g| for one factor value f and its gradient g (n values): 0 on the singular set, infinity
// for a factor that cannot vanish nearby (a constant: g = 0, f != 0).
inline double first_order_distance(double f, const double* g, int n) {
  double norm2 = 0.0;
  for (int j = 0; j < n; ++j) norm2 += g[j] * g[j];
  if (f == 0.0) return 0.0;
  return norm2 > 0.0 ? std::abs(f) / std::sqrt(norm2) : std::numeric_limits<double>::infinity();
}

template <KinematicRobot Robot>
class SingularityMonitor {
 public:
  static constexpr int num_factors = num_singular_factors_of<Robot>();

  explicit SingularityMonitor(Robot robot = Robot{}, int scale_samples = 2048,
                              std::uint64_t seed = 0x5eed5ca1e)
      : robot_(std::move(robot)), dof_(dof_of(robot_)), rows_(task_rows_of(robot_)) {
    measure_scales(scale_samples, seed);
  }

  // Signed f_i(q) / scale_i for every factor (num_factors values); the sign tells the side.
  void normalised_factors(const double* q, double* out) const {
    if constexpr (num_factors > 0) {
      robot_.singular_factors(q, out);
      for (int i = 0; i < num_factors; ++i) out[i] /= scales_[static_cast<std::size_t>(i)];
    }
  }

  // |f_i| / |grad f_i| for every factor (num_factors values; see first_order_distance()).
  void first_order_distances(const double* q,
                             double* out) const requires HasSingularFactorGradients<Robot> {
    std::array<double, (num_factors > 0 ? num_factors : 1)> f{};
    robot_.singular_factors(q, f.data());
    first_order_distances_at(q, f.data(), out);
  }

  // Factors plus sigma_min of J(q).
  SingularityReading read(const double* q) const {
    std::array<double, 6 * kMaxDof> j{};
    robot_.jacobian(q, j.data());
    return read(q, select_rows(j.data(), dof_, rows_));
  }

  // For a caller that already has the task Jacobian this cycle (rows task_rows()).
  SingularityReading read(const double* q, const TaskJacobian& task_jacobian) const {
    SingularityReading reading = nearest(q);
    reading.sigma_min = sigma_min(task_jacobian);
    return reading;
  }

  // Only the factors: no Jacobian, no SVD. The factors are evaluated once for both measures.
  SingularityReading nearest(const double* q) const {
    SingularityReading reading;
    if constexpr (num_factors > 0) {
      std::array<double, num_factors> f{}, d{};
      robot_.singular_factors(q, f.data());
      for (std::size_t i = 0; i < f.size(); ++i) d[i] = std::abs(f[i]) / scales_[i];
      std::tie(reading.nearest_factor, reading.nearest_distance) = smallest(d);
      if (reading.nearest_factor >= 0) reading.nearest_name = name(reading.nearest_factor);
      if constexpr (HasSingularFactorGradients<Robot>) {
        first_order_distances_at(q, f.data(), d.data());
        std::tie(reading.first_order_factor, reading.first_order_distance) = smallest(d);
      }
    }
    return reading;
  }

  double scale(int i) const {
    if (i < 0 || i >= num_factors) throw std::out_of_range("SingularityMonitor: no such factor");
    return scales_[static_cast<std::size_t>(i)];
  }

  std::string_view name(int i) const {
    if constexpr (requires {
                    { robot_.singular_factor_name(i) } -> std::convertible_to<std::string_view>;
                  }) {
      return robot_.singular_factor_name(i);
    } else {
      return {};
    }
  }

  const Robot& robot() const { return robot_; }
  const std::vector<int>& task_rows() const { return rows_; }

 private:
  // From the factors' values f at q: only their gradients are evaluated here.
  void first_order_distances_at(const double* q, const double* f,
                                double* out) const requires HasSingularFactorGradients<Robot> {
    std::array<double, (num_factors > 0 ? num_factors : 1) * kMaxDof> g{};
    robot_.singular_factor_gradients(q, g.data());
    for (int i = 0; i < num_factors; ++i) {
      out[i] = first_order_distance(f[i], g.data() + static_cast<std::ptrdiff_t>(dof_) * i, dof_);
    }
  }

  // The index of the smallest value and the value: (-1, infinity) if none is finite.
  template <std::size_t N>
  static std::pair<int, double> smallest(const std::array<double, N>& v) {
    std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < N; ++i) {
      if (v[i] < best.second) best = {static_cast<int>(i), v[i]};
    }
    return best;
  }

  void measure_scales(int samples, std::uint64_t seed) {
    if constexpr (num_factors > 0) {
      scales_.fill(0.0);
      if constexpr (requires(int i) {
                      { robot_.singular_factor_scale(i) } -> std::convertible_to<double>;
                    }) {
        for (int i = 0; i < num_factors; ++i) {
          scales_[static_cast<std::size_t>(i)] = std::abs(robot_.singular_factor_scale(i));
        }
      } else {
        const auto table = reference_table_of(robot_);
        const JointLimits ranges = sampling_ranges(table, joint_limits_of(robot_));
        std::mt19937_64 rng(seed);
        std::array<double, num_factors> f{};
        for (int k = 0; k < samples; ++k) {
          const std::vector<double> q = random_configuration(table, rng, ranges);
          robot_.singular_factors(q.data(), f.data());
          for (std::size_t i = 0; i < f.size(); ++i) {
            if (std::isfinite(f[i])) scales_[i] = std::max(scales_[i], std::abs(f[i]));
          }
        }
      }
      // A factor that is zero everywhere we looked has no scale to speak of; 1 keeps it at 0.
      for (double& s : scales_) {
        if (!(s > 0.0) || !std::isfinite(s)) s = 1.0;
      }
    }
  }

  Robot robot_;
  int dof_;
  std::vector<int> rows_;
  std::array<double, (num_factors > 0 ? num_factors : 1)> scales_{};
};

}  // namespace kinegen::runtime
