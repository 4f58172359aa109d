// What every verb does before its own work: read the spec (its warnings on stderr) and run the
// analysis under the command line's limits.
#pragma once

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "analysis/budget.hpp"
#include "spec/robot_spec.hpp"

namespace kinegen::cli {

// --max-seconds (0: none) and --max-terms (0: the default) as the command line gives them.
struct Limits {
  double max_seconds = kDefaultMaxSeconds;
  long max_terms = 0;
};

// Parses --max-seconds / --max-terms at args[i] (moving i past the value); false for other options.
bool parse_limit_option(const std::vector<std::string>& args, size_t& i, Limits& limits);

// The spec's warnings (unused parameters, ...) go to stderr, even with --quiet: they point at
// typos.
RobotSpec read_spec(const std::string& path);

// analyze() under a hard deadline a little past --max-seconds: the budget checks stop it at the
// limit, the watchdog ends the process (status 3) if one GiNaC call runs on past it.
Analysis analyze_within_limits(const RobotSpec& spec, AnalysisOptions options,
                               const Limits& limits);

}  // namespace kinegen::cli
