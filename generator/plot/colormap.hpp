// Colour maps for the plots: viridis (sequential, perceptually uniform, readable in grey) and
// ColorBrewer RdBu (diverging, white at zero) for the signed det J.
#pragma once

#include <cstdint>
#include <string>

namespace kinegen::plot {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  std::string hex() const;  // "#rrggbb"
};

Rgb viridis(double t);    // t in [0, 1]; clamped
Rgb diverging(double t);  // t in [-1, 1]: blue (negative), white (0), red (positive); clamped

}  // namespace kinegen::plot
