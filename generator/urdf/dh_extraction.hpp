// DH extraction (kinegen convert): the joint axes of an imported arm model at q = 0, as lines in
// the base link's frame, turned into a DH table (standard or modified) with a base frame (world to
// frame 0) and a tool frame (frame n to the tip link), the usual way: z_i along axis i, x_i along
// the common normal of axes i and i+1. Where that leaves a choice (parallel axes: d; coincident
// axes: x; intersecting axes: the sign of x; frames 0 and n), the choice is recorded. Values are
// exact where the URDF's are (Q(sqrt(2), sqrt(3))), long doubles where the geometry is not.
#pragma once

#include <string>
#include <vector>

#include "model/arm_model.hpp"
#include "urdf/dh_numbers.hpp"

namespace kinegen::urdf {

struct ExtractedRow {
  JointType type = JointType::Revolute;
  std::string name;
  std::optional<std::pair<double, double>> limits;
  Num a, d;
  Angle alpha, theta;
};

struct ExtractedFrame {
  std::array<Num, 3> xyz;
  std::array<Angle, 3> rpy;  // roll, pitch, yaw (URDF meaning)
};

struct DhExtraction {
  Convention convention = Convention::Standard;
  std::vector<ExtractedRow> rows;
  ExtractedFrame base, tool;
  std::vector<std::string> choices;  // the free choices made, in words, one line each
  bool exact = true;                 // false: some value was computed in long double
};

// Throws UrdfError (naming `model.file`) where the model has no DH table: a joint that moves
// more than one op (a URDF mimic joint).
DhExtraction extract_dh(const ArmModel& model, Convention convention);

}  // namespace kinegen::urdf
