#include "plot/ticks.hpp"

#include <algorithm>
#include <cmath>

namespace kinegen::plot {

double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-12)) return m * p;
  return 10 * p;
}

std::vector<double> ticks_with_step(double lo, double hi, double step) {
  std::vector<double> t;
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    double v = k * step;
    if (std::fabs(v) < eps) v = 0;
    t.push_back(v);
  }
  return t;
}

}  // namespace kinegen::plot
