// Robot traits over the committed generated headers, for the IK, monitor and resolved-rate tests.
#pragma once

#include <iterator>
#include <kinegen/robots/iiwa7.hpp>
#include <kinegen/robots/iiwa7_spec.hpp>
#include <kinegen/robots/planar3r.hpp>
#include <kinegen/robots/planar3r_spec.hpp>
#include <kinegen/robots/puma560.hpp>
#include <kinegen/robots/puma560_spec.hpp>
#include <kinegen/robots/rx90.hpp>
#include <kinegen/robots/rx90_spec.hpp>
#include <kinegen/robots/scara.hpp>
#include <kinegen/robots/scara_spec.hpp>
#include <kinegen/robots/seed_rrrrrp.hpp>
#include <kinegen/robots/seed_rrrrrp_spec.hpp>
#include <kinegen/robots/seed_rrrrrr.hpp>
#include <kinegen/robots/seed_rrrrrr_spec.hpp>
#include <kinegen/robots/stanford.hpp>
#include <kinegen/robots/stanford_spec.hpp>
#include <kinegen/robots/ur5.hpp>
#include <kinegen/robots/ur5_spec.hpp>
#include <kinegen/runtime/robot.hpp>
#include <string_view>
#include <vector>

namespace kinegen::test::ik {

// The part every generated robot has.
#define KINEGEN_IK_ROBOT_COMMON(NAME)                                                        \
  static constexpr std::string_view name = #NAME;                                            \
  static constexpr int dof = kinegen::robots::NAME::dof;                                     \
  static kinegen::runtime::DhTable table() { return kinegen::robots::NAME::spec::table; }    \
  static void forward(const double* q, double* t) {                                          \
    kinegen::robots::NAME::forward(q, kinegen::robots::NAME::Params{}, t);                   \
  }                                                                                          \
  static void jacobian(const double* q, double* j) {                                         \
    kinegen::robots::NAME::jacobian(q, kinegen::robots::NAME::Params{}, j);                  \
  }                                                                                          \
  static kinegen::runtime::JointLimits limits() {                                            \
    return kinegen::runtime::spec_joint_limits(dof, kinegen::robots::NAME::spec::has_limits, \
                                               kinegen::robots::NAME::spec::limits);         \
  }                                                                                          \
  static std::vector<int> task_rows() {                                                      \
    return {std::begin(kinegen::robots::NAME::task_rows),                                    \
            std::end(kinegen::robots::NAME::task_rows)};                                     \
  }

// Square-task robots also have det J's factors, named as `kinegen analyze` prints them.
#define KINEGEN_IK_ROBOT_FACTORS(NAME)                                                     \
  static constexpr int num_singular_factors = kinegen::robots::NAME::num_singular_factors; \
  static void singular_factors(const double* q, double* f) {                               \
    kinegen::robots::NAME::singular_factors(q, kinegen::robots::NAME::Params{}, f);        \
  }                                                                                        \
  static std::string_view singular_factor_name(int i) {                                    \
    return kinegen::robots::NAME::singular_factor_name(i);                                 \
  }

struct Iiwa7 {
  KINEGEN_IK_ROBOT_COMMON(iiwa7)
};
struct Planar3r {
  KINEGEN_IK_ROBOT_COMMON(planar3r)
  KINEGEN_IK_ROBOT_FACTORS(planar3r)
};
struct Puma560 {
  KINEGEN_IK_ROBOT_COMMON(puma560)
  KINEGEN_IK_ROBOT_FACTORS(puma560)
};
struct Rx90 {
  KINEGEN_IK_ROBOT_COMMON(rx90)
  KINEGEN_IK_ROBOT_FACTORS(rx90)
};
struct Scara {
  KINEGEN_IK_ROBOT_COMMON(scara)
  KINEGEN_IK_ROBOT_FACTORS(scara)
};
// The seed arms are singular everywhere (det J == 0 identically): no factors to name.
struct SeedRrrrrp {
  KINEGEN_IK_ROBOT_COMMON(seed_rrrrrp)
};
struct SeedRrrrrr {
  KINEGEN_IK_ROBOT_COMMON(seed_rrrrrr)
};
struct Stanford {
  KINEGEN_IK_ROBOT_COMMON(stanford)
  KINEGEN_IK_ROBOT_FACTORS(stanford)
};
struct Ur5 {
  KINEGEN_IK_ROBOT_COMMON(ur5)
  KINEGEN_IK_ROBOT_FACTORS(ur5)
};

#undef KINEGEN_IK_ROBOT_COMMON
#undef KINEGEN_IK_ROBOT_FACTORS

}  // namespace kinegen::test::ik
