// Reads a robot spec (YAML) into a RobotSpec, rejecting bad input with a SpecError.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "spec/robot_spec.hpp"

namespace kinegen {

// What the parser accepts at most; each limit's message says why it exists.
inline constexpr int kMaxJoints = 12;  // the symbolic determinant grows exponentially
inline constexpr std::size_t kMaxSpecBytes = 256 * 1024;  // real specs are a few kB
inline constexpr long kMaxSpecNodes = 20000;      // YAML nodes, aliases counted every time used
inline constexpr int kMaxSpecDepth = 32;          // nesting; a spec needs 4 levels
inline constexpr int kMaxSignificantDigits = 15;  // what a double holds exactly

// Throws SpecError (file:line:column, the field, what was found, what would be valid).
// Warnings (unused parameters) go to RobotSpec::warnings.
RobotSpec parse_robot_spec_file(const std::string& path);
RobotSpec parse_robot_spec_text(const std::string& text, const std::string& file_for_messages);

// Exact rational from a decimal literal such as "0.4318", "-1e-3", "12"; nullopt if not one, or
// if it is not finite, has more than kMaxSignificantDigits digits or lies outside 1e-12..1e6.
std::optional<GiNaC::numeric> parse_exact_decimal(const std::string& s);

}  // namespace kinegen
