// Writes random arms of tests/support/random_arm.hpp as spec files, for checks that run outside
// C++ (the team's contract checker): write_random_arms DIR SEED... (a seed "uN" writes the
// unusual arm N of tests/support/unusual_arm.hpp as unusual_N.yaml).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/random_arm.hpp"
#include "support/unusual_arm.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: write_random_arms DIR SEED...\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (int i = 2; i < argc; ++i) {
    const std::string seed = argv[i];
    const bool unusual = seed[0] == 'u';
    const uint64_t n = std::strtoull(seed.c_str() + (unusual ? 1 : 0), nullptr, 10);
    std::ofstream out(dir / ((unusual ? "unusual_" + seed.substr(1) : "random_" + seed) + ".yaml"),
                      std::ios::binary);
    out << (unusual ? kinegen::test::unusual_arm_spec(n) : kinegen::test::random_arm_spec(n));
    if (!out) return 1;
  }
  return 0;
}
