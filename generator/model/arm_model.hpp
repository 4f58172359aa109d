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
// frame by a constant, to which scale * q adds when `joint` is set (a revolute joint on a rotation,
// a prismatic joint on a translation). Several ops may carry one joint (URDF mimic joints): J's
// column of the joint sums their contributions. A rotation's scale is 1 or -1 (an axis written
// negative, a mimic multiplier of -1): cos and sin of any other multiple of q are not polynomials
// in those of q.
struct ChainOp {
  enum class Kind { Rx, Ry, Rz, Tx, Ty, Tz } kind = Kind::Rz;
  AngleValue angle;    // rotations
  LengthValue length;  // translations
  int joint = -1;
  GiNaC::numeric scale = 1;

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

// A value of an imported description read as an exact special value (or within reach of one).
struct SnappedValue {
  std::string element;      // "joint 'elbow' origin rpy[0]"
  std::string written;      // as in the file
  std::string exact;        // "pi/2", "sqrt(2)/2"
  double difference = 0;    // written - exact
  std::string snap_option;  // near misses: the --snap that would snap it
  SourcePos pos;
};

// Where a model imported from a tree description (URDF) came from: the chain chosen in the tree.
struct ImportedChain {
  std::string base, tip;
  std::vector<std::string> folded_fixed;  // fixed joints on the chain, base to tip
  std::vector<std::string> climbed;       // fixed joints passed upward (base below the root path)
  std::vector<std::string> ignored_joints, ignored_links;  // off the chain
  std::vector<std::pair<std::string, std::string>> names;  // joint as written -> identifier
  std::vector<std::string> mimic;                          // "name = multiplier * master + offset"
  std::string robot_name_written;
  double snap_tolerance = 0;
  std::vector<SnappedValue> snapped, near_misses;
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
  std::optional<ImportedChain> imported;  // URDF arms
  std::string source_text;                // the description's bytes, for hashing
  std::vector<std::string> warnings;      // complete "FILE:LINE:COL: warning: ..." lines
  // Seven-joint arms: the joint (0-based) the generated inverse() takes as given (kinegen generate
  // --ik-free); -1: the generator's rule (ik/free_joint.hpp).
  int ik_free_joint = -1;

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
