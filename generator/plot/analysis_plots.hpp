// Pictures of an analysis: `kinegen analyze --plots DIR` and `kinegen plot`.
#pragma once

#include <string>

#include "analysis/analysis.hpp"

namespace kinegen {

// One SVG per pair of joints that appear together in a factor of det J.
void write_analysis_plots(Analysis& a, const std::string& dir);

}  // namespace kinegen
