// The robots the evaluation benchmark measures, bound to one traits struct each so that every
// benchmark is a template over the robot. Shared by kinematics_bench.cpp and the SIMD batch
// translation units (which are compiled with other target flags and so must not instantiate the
// double-precision code themselves: they only get their configurations from configurations()).
#pragma once

#include <kinegen/robots/iiwa7.hpp>
#include <kinegen/robots/iiwa7_spec.hpp>
#include <kinegen/robots/puma560.hpp>
#include <kinegen/robots/puma560_spec.hpp>
#include <kinegen/robots/seed_rrrrrp.hpp>
#include <kinegen/robots/seed_rrrrrp_spec.hpp>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/dh_table.hpp>
#include <string>
#include <vector>

namespace kinegen::bench {

// Configurations are cycled through in this many (a power of two, >= 1024).
inline constexpr int kConfigs = 1024;

// kConfigs random configurations of a table, row-major (kConfigs x dof), within the spec's limits
// where it has them. Defined in bench_robots.cpp (plain flags), deterministic per table.
const std::vector<double>& configurations(const char* robot, const kinegen::runtime::DhTable& table,
                                          const bool* has_limits, const double (*limits)[2]);

#define KINEGEN_BENCH_ROBOT_COMMON(NAME)                                                         \
  static constexpr const char* name = #NAME;                                                     \
  static constexpr int dof = kinegen::robots::NAME::dof;                                         \
  using Params = kinegen::robots::NAME::Params;                                                  \
  static const kinegen::runtime::DhTable& table() { return kinegen::robots::NAME::spec::table; } \
  static const std::vector<double>& configs() {                                                  \
    return configurations(#NAME, kinegen::robots::NAME::spec::table,                             \
                          kinegen::robots::NAME::spec::has_limits,                               \
                          kinegen::robots::NAME::spec::limits);                                  \
  }                                                                                              \
  static std::vector<int> task_rows() {                                                          \
    return {std::begin(kinegen::robots::NAME::task_rows),                                        \
            std::end(kinegen::robots::NAME::task_rows)};                                         \
  }                                                                                              \
  template <class S>                                                                             \
  static void forward(const S* q, const Params& p, S* T) {                                       \
    kinegen::robots::NAME::forward(q, p, T);                                                     \
  }                                                                                              \
  template <class S>                                                                             \
  static void jacobian(const S* q, const Params& p, S* J) {                                      \
    kinegen::robots::NAME::jacobian(q, p, J);                                                    \
  }                                                                                              \
  template <class S>                                                                             \
  static void forward_and_jacobian(const S* q, const Params& p, S* T, S* J) {                    \
    kinegen::robots::NAME::forward_and_jacobian(q, p, T, J);                                     \
  }

#define KINEGEN_BENCH_ROBOT_SQUARE(NAME)                                            \
  struct NAME##_robot {                                                             \
    KINEGEN_BENCH_ROBOT_COMMON(NAME)                                                \
    static constexpr bool square = true;                                            \
    static constexpr int num_factors = kinegen::robots::NAME::num_singular_factors; \
    template <class S>                                                              \
    static S det_jacobian(const S* q, const Params& p) {                            \
      return kinegen::robots::NAME::det_jacobian(q, p);                             \
    }                                                                               \
    template <class S>                                                              \
    static void singular_factors(const S* q, const Params& p, S* f) {               \
      kinegen::robots::NAME::singular_factors(q, p, f);                             \
    }                                                                               \
  };

#define KINEGEN_BENCH_ROBOT_NONSQUARE(NAME)                      \
  struct NAME##_robot {                                          \
    KINEGEN_BENCH_ROBOT_COMMON(NAME)                             \
    static constexpr bool square = false;                        \
    static constexpr int num_factors = 0;                        \
    template <class S>                                           \
    static S det_jacobian(const S*, const Params&) {             \
      return S(0);                                               \
    }                                                            \
    template <class S>                                           \
    static void singular_factors(const S*, const Params&, S*) {} \
  };

KINEGEN_BENCH_ROBOT_SQUARE(seed_rrrrrp)
KINEGEN_BENCH_ROBOT_SQUARE(puma560)
KINEGEN_BENCH_ROBOT_SQUARE(ur5)
KINEGEN_BENCH_ROBOT_NONSQUARE(iiwa7)

#undef KINEGEN_BENCH_ROBOT_COMMON
#undef KINEGEN_BENCH_ROBOT_SQUARE
#undef KINEGEN_BENCH_ROBOT_NONSQUARE

// Applies F<Robot>() to every benchmarked robot, in report order.
template <template <class> class F>
void for_each_robot() {
  F<seed_rrrrrp_robot>{}();
  F<puma560_robot>{}();
  F<ur5_robot>{}();
  F<iiwa7_robot>{}();
}

}  // namespace kinegen::bench
