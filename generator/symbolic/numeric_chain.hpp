// Numeric forward kinematics and geometric Jacobian of an arm model in long double, by the one
// chain algorithm (chain_algorithm.hpp) over the model's ops: for comparing two models of one arm
// (kinegen convert's residual), not for the analysis (which is exact).
#pragma once

#include <array>
#include <vector>

#include "model/arm_model.hpp"

namespace kinegen {

struct NumericKinematics {
  std::array<std::array<long double, 4>, 3> T{};  // rows of [R p], world frame, tool point
  std::vector<std::array<long double, 6>> J;      // per joint: vx vy vz wx wy wz
};

// At configuration q (radians, metres), parameters at their values.
NumericKinematics numeric_kinematics(const ArmModel& model, const std::vector<double>& q);

// Max |difference| of FK entries and of J entries between two models of the same joints, over
// `count` configurations drawn with `seed` (revolute in [-pi, pi), prismatic in [-0.5, 0.5)).
struct Residual {
  long double fk = 0, jacobian = 0;
  int count = 0;
  unsigned seed = 0;
};
Residual model_residual(const ArmModel& a, const ArmModel& b, int count, unsigned seed);

}  // namespace kinegen
