// What every verb does before its own work: read the spec (its warnings on stderr) and run the
// analysis under the command line's limits.
#pragma once

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "cli/watchdog.hpp"
#include "model/arm_model.hpp"
#include "symbolic/budget.hpp"
#include "symbolic/budget_advice.hpp"

namespace kinegen::cli {

// The largest --max-terms accepted: far past what fits in memory, and exact as a long.
inline constexpr long kMaxTermsLimit = 1000000000;

// --max-seconds (0: none) and --max-terms (0 here: not given, the default; the option itself
// must be at least 1) as the command line gives them.
struct Limits {
  double max_seconds = kDefaultMaxSeconds;
  long max_terms = 0;
};

// Parses --max-seconds / --max-terms at args[i] (moving i past the value); false for other options.
bool parse_limit_option(const std::vector<std::string>& args, size_t& i, Limits& limits);

// How to read a URDF (--base, --tip, --name, --snap); empty: the defaults.
struct ImportArgs {
  std::string base, tip, name, snap;
  bool given() const { return !base.empty() || !tip.empty() || !name.empty() || !snap.empty(); }
};

// The robot description at `path` (a YAML robot spec, or a URDF file: *.urdf) as an arm model.
// The description's warnings (unused parameters, near misses of snapping, ...) go to stderr, even
// with --quiet: they point at typos.
ArmModel read_model(const std::string& path, const ImportArgs& import = {});

// How long after --max-seconds the watchdog ends a run that the budget checks have not stopped.
inline constexpr double kWatchdogGraceSeconds = 0.25;

// analyze() under a hard deadline a little past --max-seconds: the budget checks stop it at the
// limit, the watchdog ends the process (status 3) if one GiNaC call runs on past it.
Analysis analyze_within_limits(const ArmModel& model, AnalysisOptions options,
                               const Limits& limits);

}  // namespace kinegen::cli
