// Reads a robot spec (YAML) into a RobotSpec, rejecting bad input with a SpecError.
#pragma once

#include <string>

#include "spec/robot_spec.hpp"

namespace kinegen {

// Throws SpecError (file:line:column, the field, what was found, what would be valid).
RobotSpec parse_robot_spec_file(const std::string& path);
RobotSpec parse_robot_spec_text(const std::string& text, const std::string& file_for_messages);

// Exact rational from a decimal literal such as "0.4318", "-1e-3", "12"; nullopt if not one.
std::optional<GiNaC::numeric> parse_exact_decimal(const std::string& s);

}  // namespace kinegen
