// Test support: random serial arms, as spec text, for property tests of the symbolic core beyond
// the robots in robots/. Deterministic in the seed (only the engine's raw output is used, not the
// standard distributions, whose results differ between standard libraries).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace kinegen::test {

// 3 to 6 joints, standard or modified DH, about one joint in five prismatic; twists multiples of
// 90 degrees; lengths zero, numbers or named parameters; a square task of n rows.
// odd_twists: 3 or 4 joints only, with twists such as 30deg and 0.7 rad as well (their
// determinants grow far faster: six such joints take longer than a unit test should wait).
inline std::string random_arm_spec(uint64_t seed, bool odd_twists = false) {
  std::mt19937_64 rng(seed);
  auto pick = [&](uint64_t n) { return static_cast<int>(rng() % n); };
  const int n = odd_twists ? 3 + pick(2) : 3 + pick(4);
  std::string params, joints;
  auto length = [&](const std::string& name) -> std::string {
    const int kind = pick(10);
    if (kind < 3) return "0";
    const std::string value = "0." + std::to_string(10 + pick(80));
    if (kind < 7) return value;
    params += "  " + name + ": " + value + "\n";
    return name;
  };
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = pick(5) == 0;
    const char* twist[] = {"0", "90deg", "-90deg", "180deg", "30deg", "0.7", "-2*pi/3"};
    const std::string a = length("a" + std::to_string(i));
    const std::string alpha = twist[pick(odd_twists ? 7 : 4)];
    const std::string d = prismatic ? "0" : length("d" + std::to_string(i));
    const std::string theta = pick(4) == 0 ? "90deg" : "0";
    joints += "  - {type: " + std::string(prismatic ? "prismatic" : "revolute") + ", a: " + a +
              ", alpha: " + alpha + ", d: " + d + ", theta: " + theta +
              (prismatic ? ", limits: [0.05, 0.5]" : "") + "}\n";
  }
  // Positioning first (n <= 3: n of vx, vy, vz), then orientation rows: tasks a designer would
  // choose, and less often singular everywhere than any n rows.
  const char* rows[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::vector<int> linear{0, 1, 2}, angular{3, 4, 5};
  for (int i = 2; i > 0; --i) {
    std::swap(linear[i], linear[pick(i + 1)]);
    std::swap(angular[i], angular[pick(i + 1)]);
  }
  std::vector<bool> chosen(6, false);
  for (int i = 0; i < n; ++i) chosen[i < 3 ? linear[i] : angular[i - 3]] = true;
  std::string task;
  for (int r = 0; r < 6; ++r)
    if (chosen[r]) task += std::string(task.empty() ? "" : ", ") + rows[r];
  return "name: random_" + std::string(odd_twists ? "odd_" : "") + std::to_string(seed) +
         "\nconvention: " + (pick(2) ? "standard" : "modified") + "\n" +
         (params.empty() ? "" : "parameters:\n" + params) + "joints:\n" + joints + "task_rows: [" +
         task + "]\n";
}

// 3 or 4 joints whose twists and joint offsets are parameters as well (alpha: tw1, theta: -th2,
// one parameter possibly shared by several joints with either sign), for the tests that set
// Params at run time (issue 19). Joint 1's twist and one joint's offset are always parameters.
inline std::string random_angle_param_arm_spec(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto pick = [&](uint64_t n) { return static_cast<int>(rng() % n); };
  auto value = [&] { return "0." + std::to_string(10 + pick(80)); };
  const int n = 3 + pick(2);
  const bool modified = pick(2);
  std::string params, joints;
  std::vector<std::string> twists, offsets;  // parameters defined so far
  auto angle = [&](std::vector<std::string>& defined, const std::string& name, bool param) {
    if (!param) {
      const char* fixed[] = {"0", "90deg", "-90deg"};
      return std::string(fixed[pick(3)]);
    }
    const std::string sign = pick(2) ? "" : "-";
    if (!defined.empty() && pick(2)) return sign + defined[pick(defined.size())];
    params += "  " + name + ": " + value() + "\n";
    defined.push_back(name);
    return sign + name;
  };
  auto length = [&](const std::string& name) -> std::string {
    const int kind = pick(10);
    if (kind < 3) return "0";
    if (kind < 6) return value();
    params += "  " + name + ": " + value() + "\n";
    return name;
  };
  const int offset_joint = pick(n);
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i + 1);
    const bool prismatic = i > 0 && pick(5) == 0;
    const std::string a = length("a" + k);
    const std::string alpha = angle(twists, "tw" + k, i == 0 || pick(2));
    const std::string d = prismatic ? "0" : length("d" + k);
    const std::string theta = angle(offsets, "th" + k, i == offset_joint || pick(3) == 0);
    joints += "  - {type: " + std::string(prismatic ? "prismatic" : "revolute") + ", a: " + a +
              ", alpha: " + alpha + ", d: " + d + ", theta: " + theta +
              (prismatic ? ", limits: [0.05, 0.5]" : "") + "}\n";
  }
  // Position rows first, as in random_arm_spec: a task a designer would choose.
  const char* rows[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::string task;
  for (int r = 0; r < n; ++r) task += std::string(r ? ", " : "") + rows[r];
  return "name: random_angles_" + std::to_string(seed) +
         "\nconvention: " + (modified ? "modified" : "standard") + "\nparameters:\n" + params +
         "joints:\n" + joints + "task_rows: [" + task + "]\n";
}

// 7 or 8 joints (redundant: the rank-drop search over C(n, 6) minors), otherwise as
// random_arm_spec: twists multiples of 90 degrees, about one joint in five prismatic, lengths
// zero, numbers or named parameters; every task row.
inline std::string random_redundant_arm_spec(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto pick = [&](uint64_t n) { return static_cast<int>(rng() % n); };
  const int n = 7 + pick(2);
  std::string params, joints;
  auto length = [&](const std::string& name) -> std::string {
    const int kind = pick(10);
    if (kind < 3) return "0";
    const std::string value = "0." + std::to_string(10 + pick(80));
    if (kind < 7) return value;
    params += "  " + name + ": " + value + "\n";
    return name;
  };
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = pick(5) == 0;
    const char* twist[] = {"0", "90deg", "-90deg", "180deg"};
    const std::string a = length("a" + std::to_string(i));
    const std::string alpha = twist[pick(4)];
    const std::string d = prismatic ? "0" : length("d" + std::to_string(i));
    joints += "  - {type: " + std::string(prismatic ? "prismatic" : "revolute") + ", a: " + a +
              ", alpha: " + alpha + ", d: " + d + ", theta: 0}\n";
  }
  return "name: random_redundant_" + std::to_string(seed) +
         "\nconvention: " + (pick(2) ? "standard" : "modified") + "\n" +
         (params.empty() ? "" : "parameters:\n" + params) + "joints:\n" + joints;
}

// The kinds of arm of bench/analysis_scaling.sh (its Python writer draws other numbers): all
// joints revolute, standard DH, every non-zero length a named parameter; "right": twists 0 or
// +-90deg, some a_i and d_i zero; "odd": twists from 30deg, 60deg, 0.7 rad, 90deg and 0, some
// lengths zero; "offset": every a_i and d_i non-zero, 90deg twists; "symbolic": every twist a
// parameter too.
inline std::string scaling_arm_spec(const std::string& style, int n, uint64_t seed) {
  std::mt19937_64 rng(seed * 1000 + static_cast<uint64_t>(n));
  auto pick = [&](uint64_t k) { return static_cast<int>(rng() % k); };
  auto value = [&] { return "0." + std::to_string(100 + pick(400)); };
  std::string params, joints;
  for (int i = 1; i <= n; ++i) {
    std::string row[2];
    for (int k = 0; k < 2; ++k) {
      const std::string name = std::string(k ? "d" : "a") + std::to_string(i);
      if ((style == "right" || style == "odd") && pick(10) < 4) {
        row[k] = "0";
      } else {
        params += "  " + name + ": " + value() + "\n";
        row[k] = name;
      }
    }
    std::string alpha;
    if (style == "right") {
      const char* t[] = {"90deg", "-90deg", "0"};
      alpha = t[pick(3)];
    } else if (style == "odd") {
      const char* t[] = {"30deg", "60deg", "0.7", "90deg", "0"};
      alpha = t[pick(5)];
    } else if (style == "offset") {
      alpha = "90deg";
    } else {
      alpha = "tw" + std::to_string(i);
      params +=
          "  " + alpha + ": 0." + std::to_string(3 + pick(11)) + std::to_string(pick(10)) + "\n";
    }
    joints += "  - {type: revolute, a: " + row[0] + ", alpha: " + alpha + ", d: " + row[1] +
              ", theta: 0}\n";
  }
  return "name: " + style + std::to_string(n) + "_" + std::to_string(seed) +
         "\nconvention: standard\nparameters:\n" + params + "joints:\n" + joints;
}

}  // namespace kinegen::test
