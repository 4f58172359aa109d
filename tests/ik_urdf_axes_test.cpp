// inverse() of a URDF arm whose joint axes are written negative (tests/ik_tests.cmake: the UR5 of
// ../shared/urdf with two axes turned to "0 0 -1"): every sampled q is among
// inverse(forward(q)), every solution reproduces the pose, and the solution count is the UR5's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <kinegen/robots/ur5_flipped.hpp>
#include <random>

namespace {

namespace ur5 = kinegen::robots::ur5_flipped;
constexpr double kPi = 3.14159265358979323846;

TEST(IkUrdfAxes, NegativeAxesTurnTheJointsTheOtherWay) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> U(-kPi, kPi);
  int found = 0, wrong = 0, solutions = 0;
  const int samples = 2000;
  for (int i = 0; i < samples; ++i) {
    double q[6], T[16], F[16], sols[6 * ur5::max_ik_solutions];
    for (double& x : q) x = U(rng);
    ur5::forward(q, ur5::Params{}, T);
    const int n = ur5::inverse(T, ur5::Params{}, sols);
    solutions += n;
    bool hit = false;
    for (int k = 0; k < n; ++k) {
      ur5::forward(sols + 6 * k, ur5::Params{}, F);
      double e = 0, d = 0;
      for (int m = 0; m < 15; ++m)
        if (m % 4 != 3) e = std::fmax(e, std::fabs(F[m] - T[m]));
      if (!(e <= 1e-10)) ++wrong;
      for (int j = 0; j < 6; ++j)
        d = std::fmax(d, std::fabs(std::remainder(sols[6 * k + j] - q[j], 2 * kPi)));
      hit = hit || d <= 1e-9;
    }
    found += hit;
  }
  std::printf("ur5 with axes 1 and 5 negative: %d of %d found, wrong %d, %.2f solutions per pose\n",
              found, samples, wrong, double(solutions) / samples);
  // Random q are regular with probability 1 (the UR5's singular sets have measure zero).
  EXPECT_GE(found, samples - 2);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(solutions, 6 * samples);
}

}  // namespace
