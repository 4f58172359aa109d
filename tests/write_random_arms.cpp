// Writes the random arms of tests/support/random_arm.hpp as spec files, for checks that run
// outside C++ (the team's contract checker): write_random_arms DIR FIRST_SEED COUNT
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/random_arm.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: write_random_arms DIR FIRST_SEED COUNT\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const unsigned long first = std::strtoul(argv[2], nullptr, 10);
  const unsigned long count = std::strtoul(argv[3], nullptr, 10);
  for (unsigned long seed = first; seed < first + count; ++seed) {
    std::ofstream out(dir / ("random_" + std::to_string(seed) + ".yaml"), std::ios::binary);
    out << kinegen::test::random_arm_spec(seed);
    if (!out) return 1;
  }
  return 0;
}
