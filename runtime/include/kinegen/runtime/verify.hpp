// Checks a generated robot against the reference (a DH table or a chain) at random
// configurations.
//
// A generated header exposes templates taking Params, so the caller binds them in a small traits
// struct; frames, det/task_rows and limits are optional and detected:
//
//   namespace r = kinegen::robots::puma560;
//   struct Puma560 {
//     static kinegen::runtime::DhTable table() { return r::table; }  // from puma560_spec.hpp
//     static void forward(const double* q, double* t) { r::forward(q, r::Params{}, t); }
//     static void jacobian(const double* q, double* j) { r::jacobian(q, r::Params{}, j); }
//     static void frames(const double* q, double* t) { r::frames(q, r::Params{}, t); }  // optional
//     static double det(const double* q) { return r::det_jacobian(q, r::Params{}); }    // optional
//     static std::vector<int> task_rows() {                                 // required with det
//       return {std::begin(r::task_rows), std::end(r::task_rows)};
//     }
//     // optional: static kinegen::runtime::JointLimits limits();
//   };
//   const auto report = kinegen::runtime::verify<Puma560>(1000, 42);
//
// A robot without a DH table (a URDF arm) gives `static kinegen::runtime::ChainTable chain()`
// (r::spec::chain) in place of table().
//
// Tests without a traits type fill a RobotFunctions with std::function callables instead.
//
// The table must describe the same robot at the same parameter values the traits bind (for
// generated robots: the spec table is emitted at the default Params).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <vector>

#include "kinegen/runtime/chain_table.hpp"
#include "kinegen/runtime/dh_table.hpp"
#include "kinegen/runtime/eigen.hpp"
#include "kinegen/runtime/reference.hpp"

namespace kinegen::runtime {

// Worst errors over all configurations. An error that is NaN stays NaN, so a generated function
// producing NaN can never look like a pass.
struct VerifyReport {
  int configurations = 0;
  double forward_max_abs_error = 0.0;  // all 16 entries of T_0^n, bottom row included
  double frames_max_abs_error = 0.0;   // every T_0^i; meaningful only if frames_checked
  double jacobian_max_abs_error = 0.0;
  // |det_gen - det_ref| / prod_j |col_j(task J)|. The Hadamard bound prod |col_j| >= |det| keeps
  // the measure meaningful near singularities, where |det_ref| -> 0 would inflate a plain
  // relative error; a wrong sign or factor still shows as O(|det| / bound). Only if det_checked.
  double det_max_rel_error = 0.0;
  // Generated J against central differences of the generated forward(): catches a J that is not
  // the derivative of its own FK even if the reference were wrong in the same way. Dominated by
  // the O(h^2) truncation and O(eps / h) rounding of the difference, i.e. ~1e-9 at h = 1e-6.
  double jacobian_fd_max_abs_error = 0.0;
  bool frames_checked = false;
  bool det_checked = false;

  // True if every checked error is <= tol, and the finite-difference one is <= fd_tol.
  bool within(double tol, double fd_tol) const {
    const auto le = [](double e, double t) { return e <= t; };  // false for NaN
    return le(forward_max_abs_error, tol) && le(jacobian_max_abs_error, tol) &&
           (!frames_checked || le(frames_max_abs_error, tol)) &&
           (!det_checked || le(det_max_rel_error, tol)) && le(jacobian_fd_max_abs_error, fd_tol);
  }
};

inline std::ostream& operator<<(std::ostream& os, const VerifyReport& r) {
  os << "configurations " << r.configurations << ", forward " << r.forward_max_abs_error;
  if (r.frames_checked) os << ", frames " << r.frames_max_abs_error;
  os << ", jacobian " << r.jacobian_max_abs_error;
  if (r.det_checked) os << ", det (rel) " << r.det_max_rel_error;
  return os << ", jacobian vs FD " << r.jacobian_fd_max_abs_error;
}

// The robot under test as callables with the generated layouts (column-major): forward writes 16
// values, frames 16 * dof, jacobian 6 * dof. Empty optional members are skipped.
struct RobotFunctions {
  DhTable table{};
  std::optional<ChainTable> chain;  // where set, the reference (and table is unused)
  std::function<void(const double* q, double* t)> forward;
  std::function<void(const double* q, double* j)> jacobian;
  std::function<void(const double* q, double* t)> frames;  // optional
  std::function<double(const double* q)> det;              // optional; needs task_rows
  std::vector<int> task_rows;                              // rows of J (0..5) that det spans
  JointLimits limits;  // optional; empty = random_configuration()'s defaults
};

inline constexpr double kDefaultFdStep = 1e-6;

namespace detail {

inline double max_abs_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
}

inline void keep_worst(double& worst, double error) {
  if (std::isnan(worst)) return;
  if (std::isnan(error) || error > worst) worst = error;
}

inline double hadamard_bound(const Eigen::MatrixXd& m) {
  double bound = 1.0;
  for (Eigen::Index j = 0; j < m.cols(); ++j) bound *= m.col(j).norm();
  return bound;
}

template <class Table>
VerifyReport verify_against(const Table& table, const RobotFunctions& robot, int n_configs,
                            std::uint64_t seed, double fd_step) {
  if (!robot.forward || !robot.jacobian) {
    throw std::invalid_argument("verify: forward and jacobian are required");
  }
  if (n_configs < 0) throw std::invalid_argument("verify: negative number of configurations");
  const int n = table.dof;
  if (robot.det && robot.task_rows.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument("verify: det needs a square task (task_rows.size() == dof)");
  }

  VerifyReport report;
  report.frames_checked = static_cast<bool>(robot.frames);
  report.det_checked = static_cast<bool>(robot.det);
  const auto generated_pose = [&robot](const double* x) { return eval_forward(robot.forward, x); };

  std::mt19937_64 rng(seed);
  for (int c = 0; c < n_configs; ++c) {
    const std::vector<double> q = random_configuration(table, rng, robot.limits);
    const double* x = q.data();

    detail::keep_worst(report.forward_max_abs_error,
                       detail::max_abs_difference(generated_pose(x), forward(table, x)));

    if (report.frames_checked) {
      const std::vector<Eigen::Matrix4d> gen = eval_frames(robot.frames, n, x);
      const std::vector<Eigen::Matrix4d> ref = frames(table, x);
      for (std::size_t i = 0; i < ref.size(); ++i) {
        detail::keep_worst(report.frames_max_abs_error, detail::max_abs_difference(gen[i], ref[i]));
      }
    }

    const Eigen::MatrixXd j_gen = eval_jacobian(robot.jacobian, n, x);
    detail::keep_worst(report.jacobian_max_abs_error,
                       detail::max_abs_difference(j_gen, jacobian(table, x)));
    detail::keep_worst(report.jacobian_fd_max_abs_error,
                       detail::max_abs_difference(
                           j_gen, finite_difference_jacobian(generated_pose, n, x, fd_step)));

    if (report.det_checked) {
      const Eigen::MatrixXd task = task_jacobian(table, x, robot.task_rows);
      const double bound = detail::hadamard_bound(task);
      // A zero column makes the bound 0 (and det_ref exactly 0): fall back to the absolute error.
      const double scale = bound > 0.0 ? bound : 1.0;
      detail::keep_worst(report.det_max_rel_error,
                         std::abs(robot.det(x) - determinant(task)) / scale);
    }
    ++report.configurations;
  }
  return report;
}

}  // namespace detail

inline VerifyReport verify(const RobotFunctions& robot, int n_configs, std::uint64_t seed,
                           double fd_step = kDefaultFdStep) {
  if (robot.chain) return detail::verify_against(*robot.chain, robot, n_configs, seed, fd_step);
  return detail::verify_against(robot.table, robot, n_configs, seed, fd_step);
}

// What a traits type must provide; see the example at the top of this file.
template <class R>
concept RobotTraits = (
                          requires {
                            { R::table() } -> std::convertible_to<DhTable>;
                          } ||
                          requires {
                            { R::chain() } -> std::convertible_to<ChainTable>;
                          }) &&
                      requires(const double* q, double* out) {
  R::forward(q, out);
  R::jacobian(q, out);
};

template <RobotTraits Robot>
VerifyReport verify(int n_configs, std::uint64_t seed, double fd_step = kDefaultFdStep) {
  RobotFunctions f;
  if constexpr (requires {
                  { Robot::table() } -> std::convertible_to<DhTable>;
                }) {
    f.table = Robot::table();
  } else {
    f.chain = Robot::chain();
  }
  f.forward = [](const double* q, double* t) { Robot::forward(q, t); };
  f.jacobian = [](const double* q, double* j) { Robot::jacobian(q, j); };
  if constexpr (requires(const double* q, double* out) { Robot::frames(q, out); }) {
    f.frames = [](const double* q, double* t) { Robot::frames(q, t); };
  }
  if constexpr (requires(const double* q) {
                  { Robot::det(q) } -> std::convertible_to<double>;
                }) {
    static_assert(
        requires {
          { Robot::task_rows() } -> std::convertible_to<std::vector<int>>;
        },
        "a robot traits type with det() must also provide std::vector<int> task_rows()");
    f.det = [](const double* q) { return static_cast<double>(Robot::det(q)); };
    f.task_rows = Robot::task_rows();
  }
  if constexpr (requires {
                  { Robot::limits() } -> std::convertible_to<JointLimits>;
                }) {
    f.limits = Robot::limits();
  }
  return verify(f, n_configs, seed, fd_step);
}

}  // namespace kinegen::runtime
