// Axis and colour-bar ticks at round steps (1, 2, 2.5, 5 times a power of ten).
#pragma once

#include <vector>

namespace kinegen::plot {

// The round step nearest above range / target.
double nice_step(double range, int target);
// Multiples of `step` in [lo, hi] (ends included to round-off; -0 written as 0).
std::vector<double> ticks_with_step(double lo, double hi, double step);

}  // namespace kinegen::plot
