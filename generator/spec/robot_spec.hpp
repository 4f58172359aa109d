// The robot spec as the user wrote it (robots/*.yaml), with source positions for messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/values.hpp"

namespace kinegen {

struct JointSpec {
  JointType type = JointType::Revolute;
  std::string name;  // default q1..qn
  LengthValue a, d;
  AngleValue alpha, theta;
  std::optional<std::pair<double, double>> limits;  // radians or metres
  SourcePos pos;
};

struct RobotSpec {
  std::string file;  // path as given, for messages
  std::string name;
  Convention convention = Convention::Standard;
  std::vector<ParameterSpec> parameters;
  std::vector<JointSpec> joints;
  std::vector<int> task_rows;  // indices into kTaskRowNames, in the spec's order
  // World frame to the first joint's base frame, and last link frame to the tool point.
  std::optional<FrameSpec> base, tool;
  std::string source_text;  // the file's bytes, for hashing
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
