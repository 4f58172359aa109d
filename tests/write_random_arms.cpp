// Writes random arms of tests/support/random_arm.hpp as spec files, for checks that run outside
// C++ (the team's contract checker) and for the generated-code tests of arms with angle
// parameters: write_random_arms [--angle-params] DIR SEED... (a seed "uN" writes the unusual
// arm N of tests/support/unusual_arm.hpp as unusual_N.yaml). With --urdf, the random URDFs of
// tests/support/random_urdf.hpp instead: random_urdf_N.urdf, and its tip link in
// random_urdf_N.tip (for kinegen generate --tip).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/random_arm.hpp"
#include "support/random_urdf.hpp"
#include "support/unusual_arm.hpp"

int main(int argc, char** argv) {
  const bool angle_params = argc > 1 && std::string(argv[1]) == "--angle-params";
  const bool urdf = argc > 1 && std::string(argv[1]) == "--urdf";
  const int first = angle_params || urdf ? 2 : 1;
  if (argc < first + 2) {
    std::fprintf(stderr, "usage: write_random_arms [--angle-params | --urdf] DIR SEED...\n");
    return 2;
  }
  const std::filesystem::path dir = argv[first];
  std::filesystem::create_directories(dir);
  for (int i = first + 1; i < argc; ++i) {
    const std::string seed = argv[i];
    if (urdf) {
      const kinegen::test::RandomUrdf r = kinegen::test::random_urdf(
          static_cast<unsigned>(std::strtoul(seed.c_str(), nullptr, 10)));
      std::ofstream(dir / ("random_urdf_" + seed + ".urdf"), std::ios::binary) << r.text;
      std::ofstream tip(dir / ("random_urdf_" + seed + ".tip"), std::ios::binary);
      tip << r.tip;
      if (!tip) return 1;
      continue;
    }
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
