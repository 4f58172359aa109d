// Test support: random arms with the constants that break naive exactness (45deg twists whose
// cos and sin are equal, 120deg, 0.7 rad, twists of 1e-6 and 5e-7 rad that make two axes almost
// but not quite coincide) and task rows as random subsets in random order. Deterministic in the
// seed (only the engine's raw output is used).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace kinegen::test {

inline const std::vector<std::string>& unusual_angles() {
  static const std::vector<std::string> a = {"0",      "45deg",  "-45deg", "90deg",  "-90deg",
                                             "135deg", "180deg", "30deg",  "-30deg", "60deg",
                                             "-60deg", "120deg", "0.7",    "1e-6",   "5e-7"};
  return a;
}

struct UnusualArmOptions {
  int min_joints = 3, max_joints = 7;
  bool angle_parameters = false;  // some twists and offsets as named parameters (radians)
};

inline std::string unusual_arm_spec(uint64_t seed, UnusualArmOptions o = {}) {
  std::mt19937_64 rng(seed);
  auto pick = [&](uint64_t n) { return static_cast<int>(rng() % n); };
  const int n = o.min_joints + pick(static_cast<uint64_t>(o.max_joints - o.min_joints + 1));
  std::string params, joints;
  auto length = [&](const std::string& name) -> std::string {
    const int kind = pick(10);
    if (kind < 3) return "0";
    const std::string value = "0." + std::to_string(10 + pick(80));
    if (kind < 8) return value;
    params += "  " + name + ": " + value + "\n";
    return name;
  };
  auto angle = [&](const std::string& name) -> std::string {
    if (o.angle_parameters && pick(4) == 0) {
      params += "  " + name + ": 0." + std::to_string(10 + pick(80)) + "\n";
      return pick(2) ? name : "-" + name;
    }
    // About three unusual constants per arm: with one on every joint, a 7-joint arm's symbolic
    // Jacobian alone takes a minute, longer than a unit test should wait.
    const auto& a = unusual_angles();
    if (static_cast<int>(pick(static_cast<uint64_t>(2 * n))) < 3) return a[pick(a.size())];
    const char* right[] = {"0", "90deg", "-90deg", "180deg"};
    return right[pick(4)];
  };
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = pick(5) == 0;
    const std::string a = length("a" + std::to_string(i));
    const std::string alpha = angle("tw" + std::to_string(i));
    const std::string d = prismatic ? "0" : length("d" + std::to_string(i));
    const std::string theta = pick(2) ? "0" : angle("th" + std::to_string(i));
    joints += "  - {type: " + std::string(prismatic ? "prismatic" : "revolute") + ", a: " + a +
              ", alpha: " + alpha + ", d: " + d + ", theta: " + theta + "}\n";
  }
  // A random subset of the six rows in random order: as many as joints (a square task) two times
  // in three, else any other non-empty size.
  std::vector<int> order{0, 1, 2, 3, 4, 5};
  for (int i = 5; i > 0; --i) std::swap(order[i], order[pick(i + 1)]);
  int rows = n <= 6 && pick(3) != 0 ? n : 1 + pick(6);
  const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::string task;
  for (int i = 0; i < rows; ++i) task += std::string(i ? ", " : "") + names[order[i]];
  return "name: unusual_" + std::to_string(seed) +
         "\nconvention: " + (pick(2) ? "standard" : "modified") + "\n" +
         (params.empty() ? "" : "parameters:\n" + params) + "joints:\n" + joints + "task_rows: [" +
         task + "]\n";
}

}  // namespace kinegen::test
