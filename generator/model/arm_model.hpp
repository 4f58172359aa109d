// The neutral model of a serial arm that every front end lowers into (DH specs today, URDF next):
// joints, exact named parameters, and a chain of elementary motions that is not tied to any
// convention, between a base (world) frame and a tool point. Ring, lower_to_chain and everything
// after them take this model and nothing of the description it came from.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/values.hpp"

namespace kinegen {

// One elementary motion: a rotation about or a translation along a coordinate axis of the current
// frame by a constant, to which a joint's variable adds when `joint` is set (a revolute joint on a
// rotation, a prismatic joint on a translation).
struct ChainOp {
  enum class Kind { Rx, Ry, Rz, Tx, Ty, Tz } kind = Kind::Rz;
  AngleValue angle;    // rotations
  LengthValue length;  // translations
  int joint = -1;

  bool is_rotation() const { return kind == Kind::Rx || kind == Kind::Ry || kind == Kind::Rz; }
  int axis() const { return static_cast<int>(kind) % 3; }  // 0, 1, 2: x, y, z
};

struct ModelJoint {
  JointType type = JointType::Revolute;
  std::string name;
  std::optional<std::pair<double, double>> limits;  // radians or metres
  SourcePos pos;
};

// The DH table a model was lowered from, kept for what is about the description and not the
// arm: the reports' "standard DH" line and the numeric reference table the generated *_spec.hpp
// gives the runtime (an independent implementation checks the generated code against it).
struct DhRow {
  JointType type = JointType::Revolute;
  LengthValue a, d;
  AngleValue alpha, theta;
};
struct DhOrigin {
  Convention convention = Convention::Standard;
  std::vector<DhRow> rows;
  std::optional<FrameSpec> base, tool;
};

struct ArmModel {
  std::string file;  // path as given, for messages
  std::string name;
  std::vector<ParameterSpec> parameters;
  std::vector<ModelJoint> joints;
  // World frame to tool point: the base transform's ops, each joint's ops, the tool's.
  std::vector<ChainOp> ops;
  std::vector<int> link_end;   // per joint: the number of ops applied at its link frame
  std::vector<int> task_rows;  // indices into vx vy vz wx wy wz, in the description's order
  std::optional<DhOrigin> dh;
  std::string source_text;            // the description's bytes, for hashing
  std::vector<std::string> warnings;  // complete "FILE:LINE:COL: warning: ..." lines

  const ParameterSpec* find_parameter(const std::string& n) const {
    for (const auto& p : parameters)
      if (p.name == n) return &p;
    return nullptr;
  }
  int dof() const { return static_cast<int>(joints.size()); }
};

// The ops of a constant frame {xyz, rpy}: Tx Ty Tz, then Rz(yaw) Ry(pitch) Rx(roll), without the
// zero ones (a frame of all zeros adds nothing).
std::vector<ChainOp> frame_ops(const FrameSpec& f);

}  // namespace kinegen
