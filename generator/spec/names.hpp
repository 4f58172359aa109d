// Names in a spec: joint and parameter names become C++ identifiers in the generated code and
// words in the printed formulas, so they must not clash with either; the robot's name names a
// C++ namespace and files.
#pragma once

#include <string>

namespace kinegen::spec_detail {

// What is wrong with a joint or parameter name, as a complete message starting with `what`, or ""
// when the name is fine. joint_index: the joint it names (0-based), or negative for a parameter;
// q<k> may name only joint k.
std::string name_problem(const std::string& name, const std::string& what, int joint_index);

// What is wrong with the robot's name (`name:`), or "".
std::string robot_name_problem(const std::string& name);

}  // namespace kinegen::spec_detail
