// An error in a user's input, carrying where it is: file:line:column: message.
#pragma once

#include <stdexcept>
#include <string>

#include "spec/robot_spec.hpp"

namespace kinegen {

class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& file, SourcePos pos, const std::string& message)
      : std::runtime_error(format(file, pos, message)) {}

 private:
  static std::string format(const std::string& file, SourcePos pos, const std::string& message) {
    std::string where = file;
    if (pos.line > 0) where += ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column);
    return where + ": " + message;
  }
};

}  // namespace kinegen
