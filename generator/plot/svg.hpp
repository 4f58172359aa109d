// Rendering a computed plot as a self-contained SVG (no scripts, no external files or fonts; the
// heat map is an embedded PNG), and the small formatting helpers it uses.
#pragma once

#include <string>
#include <vector>

#include "plot/colormap.hpp"
#include "plot/plot.hpp"

namespace kinegen::plot {

// How values map to colours and to positions along the colour bar.
struct ColourScale {
  enum class Kind { Linear, Diverging, Log } kind = Kind::Linear;
  double lo = 0, hi = 1;
  double position(double v) const;  // 0 (lo) .. 1 (hi)
  double value_at(double p) const;
  Rgb colour(double v) const;
  std::vector<double> ticks(int target) const;  // inside [lo, hi]
};
ColourScale colour_scale(Measure m, double lo, double hi);

std::string format_number(double v, int digits = 4);    // 0.0123, 1.2e−5, with a real minus sign
std::string format_joint_value(double v, JointType t);  // "−90°", "0.1 m"
std::string xml_escape(const std::string& s);

struct SvgText {
  std::string title, subtitle, detail, measure_label;
};
std::string render_svg(const PlotResult& r, const ArmModel& spec, Style style, const SvgText& text);

}  // namespace kinegen::plot
