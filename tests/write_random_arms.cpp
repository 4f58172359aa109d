// Writes random arms of tests/support/random_arm.hpp as spec files, for checks that run outside
// C++ (the team's contract checker) and for the generated-code tests of arms with angle
// parameters: write_random_arms [--angle-params] DIR SEED... (a seed "uN" writes the unusual
// arm N of tests/support/unusual_arm.hpp as unusual_N.yaml).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/random_arm.hpp"
#include "support/unusual_arm.hpp"

int main(int argc, char** argv) {
  const bool angle_params = argc > 1 && std::string(argv[1]) == "--angle-params";
  const int first = angle_params ? 2 : 1;
  if (argc < first + 2) {
    std::fprintf(stderr, "usage: write_random_arms [--angle-params] DIR SEED...\n");
    return 2;
  }
  const std::filesystem::path dir = argv[first];
  std::filesystem::create_directories(dir);
  for (int i = first + 1; i < argc; ++i) {
    const std::string seed = argv[i];
    const bool unusual = seed[0] == 'u';
    const uint64_t s = std::strtoull(seed.c_str() + (unusual ? 1 : 0), nullptr, 10);
    const std::string name = unusual        ? "unusual_" + seed.substr(1)
                             : angle_params ? "random_angles_" + seed
                                            : "random_" + seed;
    std::ofstream out(dir / (name + ".yaml"), std::ios::binary);
    out << (unusual        ? kinegen::test::unusual_arm_spec(s)
            : angle_params ? kinegen::test::random_angle_param_arm_spec(s)
                           : kinegen::test::random_arm_spec(s));
    if (!out) return 1;
  }
  return 0;
}
