// Test support: the random arms of random_arm.hpp with joint limits on most joints, for property
// tests of samples and singular sets against the limits. Deterministic in the seed (the engine's
// raw output only, as there).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "support/random_arm.hpp"

namespace kinegen::test {

// Revolute limits: none, common ranges (+-170deg, [0, 180deg] with 0 and pi on its ends), ranges
// that leave out 0 and pi or +-pi/2 ([0.2, 3.0], [1.0, 2.0], [-3.0, -0.5]) and arbitrary narrow
// ones; prismatic limits of either sign, some leaving out zero extension.
inline std::string random_limited_arm_spec(uint64_t seed) {
  const std::string base = random_arm_spec(seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  auto pick = [&](uint64_t n) { return static_cast<int>(rng() % n); };
  auto revolute_limits = [&]() -> std::string {
    const char* fixed[] = {"[-170deg, 170deg]", "[0, 180deg]",  "[0.2, 3.0]",
                           "[1.0, 2.0]",        "[-3.0, -0.5]", "[-pi/2, pi/2]"};
    const int k = pick(9);
    if (k < 2) return "";
    if (k < 8) return fixed[k - 2];
    const double lo = -3.0 + 0.01 * pick(500), width = 0.1 + 0.01 * pick(300);
    return "[" + std::to_string(lo) + ", " + std::to_string(lo + width) + "]";
  };
  auto prismatic_limits = [&]() -> std::string {
    const char* fixed[] = {"[0.05, 0.5]", "[0, 0.2]", "[0.2, 1.0]", "[-0.3, -0.1]", "[-0.2, 0.2]"};
    return fixed[pick(5)];
  };
  std::string out;
  size_t pos = 0;
  while (pos < base.size()) {
    size_t end = base.find('\n', pos);
    if (end == std::string::npos) end = base.size();
    std::string line = base.substr(pos, end - pos);
    pos = end + 1;
    if (line.rfind("  - {type: ", 0) == 0) {
      const std::string prismatic_default = ", limits: [0.05, 0.5]";
      if (const size_t p = line.find(prismatic_default); p != std::string::npos) {
        line.replace(p, prismatic_default.size(), ", limits: " + prismatic_limits());
      } else if (const std::string l = revolute_limits(); !l.empty()) {
        line.insert(line.size() - 1, ", limits: " + l);
      }
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace kinegen::test
