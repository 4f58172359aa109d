// An error in a URDF file: "FILE:LINE: message" (tinyxml2 gives element lines, not columns).
#pragma once

#include <stdexcept>
#include <string>

namespace kinegen::urdf {

class UrdfError : public std::runtime_error {
 public:
  UrdfError(const std::string& file, int line, const std::string& message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message) {}
};

}  // namespace kinegen::urdf
