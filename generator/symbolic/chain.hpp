// The arm model's chain in the ring: each elementary motion (Rx Ry Rz Tx Ty Tz) with its cos and
// sin or its length as ring polynomials, a joint's variable folded in.
#pragma once

#include <vector>

#include "model/arm_model.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

struct ElementaryTransform {
  using Kind = ChainOp::Kind;
  Kind kind;
  ex c = 1, s = 0;  // rotations: cos and sin of the angle
  ex length = 0;    // translations
  int joint = -1;   // the joint whose variable this transform carries, or -1
  ex scale = 1;     // d(angle or length)/dq of that joint

  bool is_rotation() const { return kind == Kind::Rx || kind == Kind::Ry || kind == Kind::Rz; }
  int axis() const { return static_cast<int>(kind) % 3; }  // 0, 1, 2: x, y, z
};

struct Chain {
  std::vector<ElementaryTransform> ops;
  std::vector<int> joint_op;  // per joint: index of the first op that carries its variable
  std::vector<int> link_end;  // per joint: pose index (number of ops applied) of frame i
  int tool_pose() const { return static_cast<int>(ops.size()); }
  // The column of the pose before joint j's op that is the joint's axis (2 for DH joints: z).
  int joint_axis(int j) const { return ops[joint_op[j]].axis(); }
  bool prismatic(int j) const { return !ops[joint_op[j]].is_rotation(); }
};

Chain lower_to_chain(const ArmModel& model, Ring& ring);

}  // namespace kinegen
