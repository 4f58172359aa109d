#include "plot/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace kinegen::plot {

namespace {

using Stop = std::array<uint8_t, 3>;

template <size_t N>
Rgb interpolate(const std::array<Stop, N>& stops, double t) {
  if (!(t >= 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double x = t * (N - 1);
  const size_t i = std::min(static_cast<size_t>(x), N - 2);
  const double f = x - static_cast<double>(i);
  auto mix = [&](int k) {
    return static_cast<uint8_t>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  };
  return {mix(0), mix(1), mix(2)};
}

// viridis at t = k/9 (matplotlib's map; the ten colours R's viridis(10) gives).
constexpr std::array<Stop, 10> kViridis{{{0x44, 0x01, 0x54},
                                         {0x48, 0x28, 0x78},
                                         {0x3e, 0x4a, 0x89},
                                         {0x31, 0x68, 0x8e},
                                         {0x26, 0x82, 0x8e},
                                         {0x1f, 0x9e, 0x89},
                                         {0x35, 0xb7, 0x79},
                                         {0x6d, 0xcd, 0x59},
                                         {0xb4, 0xde, 0x2c},
                                         {0xfd, 0xe7, 0x25}}};

// ColorBrewer RdBu (11 classes), from blue (-1) through white (0) to red (+1).
constexpr std::array<Stop, 11> kRdBu{{{0x05, 0x30, 0x61},
                                      {0x21, 0x66, 0xac},
                                      {0x43, 0x93, 0xc3},
                                      {0x92, 0xc5, 0xde},
                                      {0xd1, 0xe5, 0xf0},
                                      {0xf7, 0xf7, 0xf7},
                                      {0xfd, 0xdb, 0xc7},
                                      {0xf4, 0xa5, 0x82},
                                      {0xd6, 0x60, 0x4d},
                                      {0xb2, 0x18, 0x2b},
                                      {0x67, 0x00, 0x1f}}};

}  // namespace

std::string Rgb::hex() const {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

Rgb viridis(double t) { return interpolate(kViridis, t); }

Rgb diverging(double t) { return interpolate(kRdBu, 0.5 * (t + 1)); }

}  // namespace kinegen::plot
