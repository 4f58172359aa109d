// What the runtime's solvers (ik.hpp, singularity_monitor.hpp, resolved_rate.hpp) need from a
// robot, and the small fixed-capacity matrix types they share.
//
// A robot is any object with the generated layouts bound to its parameters; a traits struct with
// static members works as well as an object holding run-time Params:
//
//   namespace r = kinegen::robots::ur5;
//   struct Ur5 {
//     static kinegen::runtime::DhTable table() { return r::spec::table; }  // joint types only
//     static void forward(const double* q, double* t) { r::forward(q, r::Params{}, t); }
//     static void jacobian(const double* q, double* j) { r::jacobian(q, r::Params{}, j); }
//     // optional, detected:
//     static kinegen::runtime::JointLimits limits() {  // +-infinity where a joint is free
//       return kinegen::runtime::spec_joint_limits(r::dof, r::spec::has_limits, r::spec::limits);
//     }
//     static std::vector<int> task_rows() {
//       return {r::task_rows, r::task_rows + r::num_task_rows};
//     }
//     static constexpr int num_singular_factors = r::num_singular_factors;
//     static void singular_factors(const double* q, double* f) {
//       r::singular_factors(q, r::Params{}, f);
//     }
//     static std::string_view singular_factor_name(int i);  // e.g. "s5"
//     static double singular_factor_scale(int i);           // link-length scale of factor i
//     static void singular_factor_gradients(const double* q, double* g);  // factors x dof
//     static void jacobian_hessian(const double* q, double* h);           // 6 x dof x dof
//   };
//
// A robot without a DH table gives chain() (a kinegen::runtime::ChainTable, as a URDF arm's
// generated spec does) in place of table().
// The kinematics come from forward() and jacobian() only; table() is used for joint types (to
// sample restarts and wrap revolute angles), never for kinematics, so it may be the spec table at
// the default parameters even when forward() binds others.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "kinegen/runtime/chain_table.hpp"
#include "kinegen/runtime/dh_table.hpp"
#include "kinegen/runtime/sampling.hpp"

namespace kinegen::runtime {

// Fixed capacities keep every per-iteration matrix on the stack: a solver called once per control
// cycle must not allocate.
inline constexpr int kMaxDof = 16;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;
using TaskJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;
using Twist = Eigen::Matrix<double, 6, 1>;  // vx vy vz wx wy wz, base frame, tool origin

// The reference table of a robot: a DH table (table()) or, for arms a DH table does not describe
// as written (URDF arms), a chain of elementary steps (chain()); either gives the joint types.
template <class R>
concept HasDhTable = requires(const R& r) {
  { r.table() } -> std::convertible_to<DhTable>;
};
template <class R>
concept HasChainTable = requires(const R& r) {
  { r.chain() } -> std::convertible_to<ChainTable>;
};

template <class R>
concept KinematicRobot = (HasDhTable<R> || HasChainTable<R>)&&requires(const R& r, const double* q,
                                                                       double* out) {
  r.forward(q, out);
  r.jacobian(q, out);
};

template <class R>
concept HasSingularFactors = KinematicRobot<R> && requires(const R& r, const double* q, double* f) {
  { R::num_singular_factors } -> std::convertible_to<int>;
  r.singular_factors(q, f);
};

// The exact gradients of those factors (generated singular_factor_gradients(): factors x dof,
// factor i's at grad_f + dof * i), for the first-order distance |f| / |grad f|.
template <class R>
concept HasSingularFactorGradients = HasSingularFactors<R> &&
    requires(const R& r, const double* q, double* g) {
  r.singular_factor_gradients(q, g);
};

// dJ/dq_k for every k (generated jacobian_hessian(): 6 x dof x dof, dJ/dq_k at H + 6 * dof * k),
// for the manipulability gradient.
template <class R>
concept HasJacobianHessian = KinematicRobot<R> && requires(const R& r, const double* q, double* h) {
  r.jacobian_hessian(q, h);
};

// Generated spec arrays -> limits, +-infinity where the spec gives none.
inline JointLimits spec_joint_limits(int dof, const bool* has_limits, const double (*limits)[2]) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  JointLimits out;
  for (int i = 0; i < dof; ++i) {
    out.emplace_back(has_limits[i] ? std::make_pair(limits[i][0], limits[i][1])
                                   : std::make_pair(-inf, inf));
  }
  return out;
}

// table() where the robot has one, else chain().
template <KinematicRobot R>
auto reference_table_of(const R& robot) {
  if constexpr (HasDhTable<R>) {
    return DhTable(robot.table());
  } else {
    return ChainTable(robot.chain());
  }
}

template <KinematicRobot R>
int dof_of(const R& robot) {
  const int n = reference_table_of(robot).dof;
  if (n < 1 || n > kMaxDof) throw std::invalid_argument("robot: dof must be in 1..kMaxDof");
  return n;
}

template <KinematicRobot R>
JointLimits joint_limits_of(const R& robot) {
  const int n = dof_of(robot);
  JointLimits limits;
  if constexpr (requires {
                  { robot.limits() } -> std::convertible_to<JointLimits>;
                }) {
    limits = robot.limits();
  }
  if (limits.empty()) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    limits.assign(static_cast<std::size_t>(n), {-inf, inf});
  }
  if (limits.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument("robot: limits() must give one (lo, hi) pair per joint");
  }
  for (const auto& [lo, hi] : limits) {
    if (!(lo <= hi)) throw std::invalid_argument("robot: a joint limit has lo > hi");
  }
  return limits;
}

// Rows of the geometric Jacobian the robot's task controls (all six unless it says otherwise).
template <KinematicRobot R>
std::vector<int> task_rows_of(const R& robot) {
  std::vector<int> rows{0, 1, 2, 3, 4, 5};
  if constexpr (requires {
                  { robot.task_rows() } -> std::convertible_to<std::vector<int>>;
                }) {
    rows = robot.task_rows();
  }
  for (int r : rows) {
    if (r < 0 || r > 5) throw std::invalid_argument("robot: task row outside 0..5");
  }
  return rows;
}

template <KinematicRobot R>
constexpr int num_singular_factors_of() {
  if constexpr (HasSingularFactors<R>) {
    return R::num_singular_factors;
  } else {
    return 0;
  }
}

// Finite sampling ranges for restarts: the limits where they are finite, else the defaults of
// random_configuration() clipped to whichever bound is finite.
namespace detail {

template <class Table>
JointLimits sampling_ranges(const Table& table, const JointLimits& limits) {
  JointLimits ranges;
  for (int i = 0; i < table.dof; ++i) {
    const auto [lo, hi] = limits[static_cast<std::size_t>(i)];
    if (std::isfinite(lo) && std::isfinite(hi)) {
      ranges.emplace_back(lo, hi);
      continue;
    }
    const bool revolute = joint_type(table, i) == JointType::Revolute;
    const double dlo = revolute ? -std::numbers::pi : 0.05;
    const double dhi = revolute ? std::numbers::pi : 0.5;
    double a = std::clamp(dlo, lo, hi), b = std::clamp(dhi, lo, hi);
    if (a == b) {  // the default range lies beyond the one finite bound
      if (std::isfinite(lo)) {
        b = a + (dhi - dlo);
      } else {
        a = b - (dhi - dlo);
      }
    }
    ranges.emplace_back(a, b);
  }
  return ranges;
}

}  // namespace detail

inline JointLimits sampling_ranges(const DhTable& table, const JointLimits& limits) {
  return detail::sampling_ranges(table, limits);
}

inline JointLimits sampling_ranges(const ChainTable& chain, const JointLimits& limits) {
  return detail::sampling_ranges(chain, limits);
}

// Rows `rows` of the column-major 6 x dof array j.
inline TaskJacobian select_rows(const double* j, int dof, const std::vector<int>& rows) {
  TaskJacobian out(static_cast<Eigen::Index>(rows.size()), dof);
  for (int c = 0; c < dof; ++c) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      out(static_cast<Eigen::Index>(k), c) = j[6 * c + rows[k]];
    }
  }
  return out;
}

}  // namespace kinegen::runtime
