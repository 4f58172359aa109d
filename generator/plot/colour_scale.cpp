#include <algorithm>
#include <cmath>

#include "plot/colormap.hpp"
#include "plot/svg.hpp"
#include "plot/ticks.hpp"

namespace kinegen::plot {

double ColourScale::position(double v) const {
  if (!(hi > lo)) return 0.5;
  if (kind == Kind::Log) {
    const double l0 = std::log10(lo), l1 = std::log10(hi);
    return l1 > l0 ? (std::log10(v) - l0) / (l1 - l0) : 0.5;
  }
  return (v - lo) / (hi - lo);
}

double ColourScale::value_at(double p) const {
  if (kind == Kind::Log)
    return std::pow(10.0, std::log10(lo) + p * (std::log10(hi) - std::log10(lo)));
  return lo + p * (hi - lo);
}

Rgb ColourScale::colour(double v) const {
  if (!std::isfinite(v)) return {128, 128, 128};
  switch (kind) {
    case Kind::Diverging: {
      const double M = std::max(std::fabs(lo), std::fabs(hi));
      return diverging(M > 0 ? v / M : 0);
    }
    case Kind::Log:
      return viridis(1 - position(v));  // dark = ill-conditioned, as for the other measures
    case Kind::Linear:
      break;
  }
  return viridis(position(v));
}

std::vector<double> ColourScale::ticks(int target) const {
  std::vector<double> t;
  if (!(hi > lo)) return t;
  if (kind == Kind::Log) {
    const int k0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9)),
              k1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    const int decades = k1 - k0 + 1;
    const int every = std::max(1, (decades + target - 1) / std::max(1, target));
    for (int k = k0; k <= k1; ++k)
      if ((k - k0) % every == 0) t.push_back(std::pow(10.0, k));
    if (t.size() < 3)
      for (int k = k0 - 1; k <= k1; ++k)
        for (double m : {2.0, 5.0}) {
          const double v = m * std::pow(10.0, k);
          if (v > lo && v < hi) t.push_back(v);
        }
    std::sort(t.begin(), t.end());
    return t;
  }
  return ticks_with_step(lo, hi, nice_step(hi - lo, target));
}

ColourScale colour_scale(Measure m, double lo, double hi) {
  ColourScale s;
  s.lo = lo;
  s.hi = hi;
  s.kind = m == Measure::Det
               ? ColourScale::Kind::Diverging
               : (m == Measure::Condition ? ColourScale::Kind::Log : ColourScale::Kind::Linear);
  return s;
}

}  // namespace kinegen::plot
