// The convention-free form of a serial arm: a sequence of elementary transforms (Rx, Rz, Tx, Tz).
// Both DH conventions lower into it; nothing after lowering knows of DH.
#pragma once

#include <vector>

#include "symbolic/ring.hpp"

namespace kinegen {

struct ElementaryTransform {
  enum class Kind { Rx, Rz, Tx, Tz } kind;
  ex c = 1, s = 0;  // rotations: cos and sin of the angle
  ex length = 0;    // translations
  int joint = -1;   // the joint whose variable this transform carries, or -1
};

struct Chain {
  std::vector<ElementaryTransform> ops;
  std::vector<int> joint_op;  // per joint: index of the op that carries its variable
  std::vector<int> link_end;  // per joint: pose index (number of ops applied) of frame i
  int tool_pose() const { return static_cast<int>(ops.size()); }
};

Chain lower_to_chain(const RobotSpec& spec, Ring& ring);

}  // namespace kinegen
