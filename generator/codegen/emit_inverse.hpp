// Emits inverse() and max_ik_solutions into an arm's generated header, where derive_ik() finds a
// closed form (nothing otherwise, so those headers keep their bytes).
#pragma once

#include <string>

#include "analysis/analysis.hpp"

namespace kinegen {

struct InverseCode {
  std::string includes;  // #include lines the code needs beyond <cmath>
  std::string code;      // namespace-scope declarations, empty if the arm has no closed form
};

InverseCode emit_inverse(const Analysis& a);

}  // namespace kinegen
