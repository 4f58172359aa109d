// Writes random arms of tests/support/random_arm.hpp as spec files, for checks that run outside
// C++ (the team's contract checker): write_random_arms DIR SEED...
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/random_arm.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: write_random_arms DIR SEED...\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (int i = 2; i < argc; ++i) {
    const std::string seed = argv[i];
    std::ofstream out(dir / ("random_" + seed + ".yaml"), std::ios::binary);
    out << kinegen::test::random_arm_spec(std::strtoull(seed.c_str(), nullptr, 10));
    if (!out) return 1;
  }
  return 0;
}
