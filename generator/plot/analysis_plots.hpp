// Pictures of an analysis: `kinegen analyze --plots DIR` and `kinegen plot`.
#pragma once

#include <map>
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

// One SVG per pair above, as path (DIR/<robot>_<x>_<y>.svg) to content; det J where it exists,
// else sigma_min. Nothing is written here: the command line writes the files.
std::map<std::string, std::string> analysis_plot_files(Analysis& a, const std::string& dir);

}  // namespace kinegen
