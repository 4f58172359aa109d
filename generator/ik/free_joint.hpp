// Inverse kinematics of a seven-joint arm with one free joint (IKFast's convention): the free
// joint held at a value the caller gives, the other six form a six-joint arm whose model is the
// seven-joint model with the free joint's variable replaced by a parameter. That model goes
// through the same family detection as any six-joint arm, so a closed form (or, later, the general
// 6R path) for it is a closed form for the seven-joint arm at every value of the free joint.
#pragma once

#include <memory>
#include <string>

#include "ik/ik_method.hpp"

namespace kinegen {

// The parameter that stands for the free joint's variable in the six-joint model (an angle for a
// revolute free joint, a length for a prismatic one). Its prefix is reserved for generated names.
inline constexpr const char* kFreeJointParameter = "kg_free";

struct FreeJointArm {
  ArmModel model;  // six joints; the free joint's ops carry kFreeJointParameter
  std::unique_ptr<Ring> ring;
  Chain chain;
};

// The six-joint model of `model` (seven joints) with joint `free` (0-based) fixed.
std::unique_ptr<FreeJointArm> free_joint_arm(const ArmModel& model, int free);

// For seven joints on six task rows: the free joint is model.ik_free_joint where set (the CLI's
// --ik-free), otherwise the first of the joints ordered by their distance from the middle joint
// (ties: the lower index) whose remaining six are a closed-form family of generic rank 6. For
// the KUKA iiwa (S-R-S) that is joint 3, IKFast users' usual choice: the middle joint 4 fixes the
// shoulder-wrist distance (rank 5), joints 3 and 5 are next, 3 first.
IkMethod derive_free_joint_ik(const ArmModel& model);

}  // namespace kinegen
