// `analyze --plots DIR`: the analysis plots written as files.
#pragma once

#include <string>
#include <vector>

#include "analysis/analysis.hpp"

namespace kinegen {

// Creates DIR, then writes each SVG of analysis_plot_files atomically; returns the paths written.
std::vector<std::string> write_analysis_plots(Analysis& a, const std::string& dir);

}  // namespace kinegen
