// The exact values a robot is made of, as its description wrote them: lengths, angles, parameters,
// with source positions for messages. Shared by the front ends (DH specs, URDF) and the arm model.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <string>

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
// an exact rational count of radians; a parameter angle refers to a parameter in radians. A
// constant angle is known exactly only by its text (atan2(3/5,4/5) turning z onto a URDF axis):
// its cos and sin are a pair of their own in the ring, `radians` its value for numbers only.
struct AngleValue {
  enum class Kind { PiMultiple, Radians, Param, Constant } kind = Kind::PiMultiple;
  GiNaC::numeric number = 0;  // PiMultiple: angle / pi; Radians: the angle
  std::string param;
  int sign = 1;
  std::string text;  // as written, for messages and readable output
  SourcePos pos;
  double radians = 0;  // Constant: the angle (sign not applied)
  bool is_zero() const { return kind != Kind::Param && kind != Kind::Constant && number.is_zero(); }
};

enum class JointType { Revolute, Prismatic };
enum class Convention { Standard, Modified };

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

}  // namespace kinegen
