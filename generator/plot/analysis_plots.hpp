// Pictures of an analysis: `kinegen analyze --plots DIR` and `kinegen plot`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "analysis/analysis.hpp"

namespace kinegen {

// The pairs of joints (x < y) that `analyze --plots` draws. Square arms with a factored det J:
// the pairs of joints that appear together in a factor, the pairs of joints of two different
// one-joint factors, and for a joint of a factor still without a picture, that joint with its
// neighbour. det J identically zero or J not square (no factors): every pair of joints that
// change the singular values of J (numerically, at random configurations: a joint that only
// turns the whole arm about the base axis does not).
std::vector<std::pair<int, int>> analysis_plot_pairs(Analysis& a);

// One SVG per pair above, named <robot>_<x>_<y>.svg; det J where it exists, else sigma_min.
// Returns the paths written.
std::vector<std::string> write_analysis_plots(Analysis& a, const std::string& dir);

}  // namespace kinegen
