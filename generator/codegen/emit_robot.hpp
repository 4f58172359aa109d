// Emits the generated C++ for one analysed robot: kinegen/robots/<name>.hpp and <name>_spec.hpp.
#pragma once

#include <map>
#include <string>

#include "analysis/analysis.hpp"

namespace kinegen {

// Relative path -> file content. Same spec -> same bytes.
std::map<std::string, std::string> emit_robot_files(Analysis& a);

}  // namespace kinegen
