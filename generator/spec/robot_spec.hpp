// The robot spec as the user wrote it (robots/*.yaml), with source positions for messages.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kinegen {

struct SourcePos {
  int line = 0;  // 1-based; 0 when unknown
  int column = 0;
};

// A length as written: an exact rational, or a (possibly negated) parameter.
struct LengthValue {
  GiNaC::numeric number = 0;  // used when param is empty
  std::string param;
  int sign = 1;
  SourcePos pos;
  bool is_zero() const { return param.empty() && number.is_zero(); }
};

// An angle as written. Exact multiples of pi (90deg, pi/2) are kept as such; any other number is
// an exact rational count of radians; a parameter angle refers to a parameter in radians.
struct AngleValue {
  enum class Kind { PiMultiple, Radians, Param } kind = Kind::PiMultiple;
  GiNaC::numeric number = 0;  // PiMultiple: angle / pi; Radians: the angle
  std::string param;
  int sign = 1;
  std::string text;  // as written, for messages and readable output
  SourcePos pos;
  bool is_zero() const { return kind != Kind::Param && number.is_zero(); }
};

enum class JointType { Revolute, Prismatic };
enum class Convention { Standard, Modified };

struct JointSpec {
  JointType type = JointType::Revolute;
  std::string name;  // default q1..qn
  LengthValue a, d;
  AngleValue alpha, theta;
  std::optional<std::pair<double, double>> limits;  // radians or metres
  SourcePos pos;
};

// A constant transform as written (`base:`, `tool:`): {xyz: [x, y, z], rpy: [roll, pitch, yaw]},
// the URDF origin's meaning: T = Trans(x, y, z) * Rz(yaw) * Ry(pitch) * Rx(roll). Lengths and
// angles in the spec's value grammar (exact numbers, parameter names, 90deg, pi/2).
struct FrameSpec {
  std::array<LengthValue, 3> xyz;
  std::array<AngleValue, 3> rpy;
  SourcePos pos;
};

struct ParameterSpec {
  std::string name;
  GiNaC::numeric value;  // exact
  SourcePos pos;
};

// The six rows of a spatial Jacobian, in the order the generated code stores them.
inline constexpr const char* kTaskRowNames[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};

struct RobotSpec {
  std::string file;  // path as given, for messages
  std::string name;
  Convention convention = Convention::Standard;
  std::vector<ParameterSpec> parameters;
  std::vector<JointSpec> joints;
  std::vector<int> task_rows;  // indices into kTaskRowNames, in the spec's order
  // World frame to the first joint's base frame, and last link frame to the tool point.
  std::optional<FrameSpec> base, tool;
  std::string source_text;     // the file's bytes, for hashing
  // Problems that do not stop the analysis (a parameter defined but never used, say), each a
  // complete line "FILE:LINE:COL: warning: ..."; the CLI prints them on stderr.
  std::vector<std::string> warnings;

  const ParameterSpec* find_parameter(const std::string& n) const {
    for (const auto& p : parameters)
      if (p.name == n) return &p;
    return nullptr;
  }
  int dof() const { return static_cast<int>(joints.size()); }
};

}  // namespace kinegen
