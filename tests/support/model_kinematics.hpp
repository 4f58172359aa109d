// Test support: FK (3x4) and J (6 x dof) of an arm model through the symbolic core, compiled once
// and evaluated at any q (the URDF import and convert tests compare it with KDL and the DH
// reference).
#pragma once

#include <utility>
#include <vector>

#include "model/arm_model.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_eval.hpp"
#include "symbolic/ring.hpp"

namespace kinegen::test {

struct ModelKinematics {
  ArmModel model;
  Ring ring;
  Chain chain;
  NumericEvaluator eval;
  std::vector<NumericEvaluator::Compiled> T, J;

  explicit ModelKinematics(ArmModel m)
      : model(std::move(m)), ring(model), chain(lower_to_chain(model, ring)), eval(ring) {
    const auto rel = poses_relative_to(ring, chain, 0);
    const Transform& tool = rel[chain.tool_pose()];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T.push_back(eval.compile(tool.R[r][c]));
      T.push_back(eval.compile(tool.p[r]));
    }
    const SymMatrix jac = base_jacobian(ring, chain);
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < model.dof(); ++j) J.push_back(eval.compile(jac[r][j]));
  }
  // Entry (r, c) of the 3x4 [R | p] at the evaluator's slots of q.
  double fk(const std::vector<double>& slots, int r, int c) const {
    return NumericEvaluator::eval(T[4 * r + c], slots);
  }
  double jac(const std::vector<double>& slots, int r, int j) const {
    return NumericEvaluator::eval(J[r * model.dof() + j], slots);
  }
};

}  // namespace kinegen::test
