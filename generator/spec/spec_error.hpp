// An error in a user's input, carrying where it is: file:line:column: message.
#pragma once

#include <stdexcept>
#include <string>

#include "spec/robot_spec.hpp"

namespace kinegen {

// "FILE:LINE:COL: message", or "FILE: message" when the position is unknown.
inline std::string spec_diagnostic(const std::string& file, SourcePos pos,
                                   const std::string& message) {
  std::string where = file;
  if (pos.line > 0) where += ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column);
  return where + ": " + message;
}

class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& file, SourcePos pos, const std::string& message)
      : std::runtime_error(spec_diagnostic(file, pos, message)) {}
};

}  // namespace kinegen
