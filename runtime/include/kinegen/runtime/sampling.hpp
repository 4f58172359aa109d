// Random joint configurations for randomized checks.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kinegen/runtime/chain_table.hpp"
#include "kinegen/runtime/dh_table.hpp"

namespace kinegen::runtime {

// One (lo, hi) pair per joint.
using JointLimits = std::vector<std::pair<double, double>>;

namespace detail {

// std::uniform_real_distribution's algorithm is left to the standard library, so the same seed
// would give different configurations under libstdc++ and libc++; mt19937_64's output is fixed
// by the standard, and mapping its top 53 bits by hand keeps a failing seed reproducible anywhere.
inline double unit_interval(std::mt19937_64& rng) {
  return std::ldexp(static_cast<double>(rng() >> 11), -53);  // [0, 1)
}

}  // namespace detail

// The type of joint i, whichever form the reference table has.
inline JointType joint_type(const DhTable& table, int i) { return table.rows[i].type; }
inline JointType joint_type(const ChainTable& chain, int i) { return chain.joint_types[i]; }

namespace detail {

template <class Table>
std::vector<double> random_configuration(const Table& table, std::mt19937_64& rng,
                                         const JointLimits& limits) {
  if (table.dof < 0) throw std::invalid_argument("random_configuration: negative dof");
  if (!limits.empty() && limits.size() != static_cast<std::size_t>(table.dof)) {
    throw std::invalid_argument("random_configuration: need one (lo, hi) pair per joint");
  }
  std::vector<double> q(static_cast<std::size_t>(table.dof));
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double u = detail::unit_interval(rng);
    if (!limits.empty()) {
      const auto [lo, hi] = limits[i];
      if (!(lo <= hi)) throw std::invalid_argument("random_configuration: limit with lo > hi");
      q[i] = lo + (hi - lo) * u;
    } else if (joint_type(table, static_cast<int>(i)) == JointType::Revolute) {
      q[i] = std::numbers::pi - 2.0 * std::numbers::pi * u;  // u in [0,1) maps onto (-pi, pi]
    } else {
      q[i] = 0.05 + 0.45 * u;
    }
  }
  return q;
}

}  // namespace detail

// Without limits: revolute uniform in (-pi, pi], prismatic uniform in [0.05, 0.5) (positive and
// away from 0, where a prismatic stroke is usually singular or physically meaningless).
// With limits (one pair per joint, lo <= hi): uniform in [lo, hi) for every joint.
inline std::vector<double> random_configuration(const DhTable& table, std::mt19937_64& rng,
                                                const JointLimits& limits = {}) {
  return detail::random_configuration(table, rng, limits);
}

inline std::vector<double> random_configuration(const ChainTable& chain, std::mt19937_64& rng,
                                                const JointLimits& limits = {}) {
  return detail::random_configuration(chain, rng, limits);
}

}  // namespace kinegen::runtime
