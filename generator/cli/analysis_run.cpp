#include "cli/analysis_run.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/commands.hpp"
#include "spec/spec_parser.hpp"

namespace kinegen::cli {

namespace {

double number_arg(const std::string& opt, const std::string& v) {
  try {
    size_t used = 0;
    double x = std::stod(v, &used);
    if (used == v.size() && x >= 0) return x;
  } catch (const std::exception&) {
  }
  throw UsageError(opt + " needs a non-negative number; found '" + v + "'");
}

}  // namespace

bool parse_limit_option(const std::vector<std::string>& args, size_t& i, Limits& limits) {
  const std::string& a = args[i];
  if (a != "--max-seconds" && a != "--max-terms") return false;
  if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
  const double x = number_arg(a, args[++i]);
  if (a == "--max-seconds")
    limits.max_seconds = x;
  else
    limits.max_terms = static_cast<long>(x);
  return true;
}

RobotSpec read_spec(const std::string& path) {
  RobotSpec spec = parse_robot_spec_file(path);
  for (const auto& w : spec.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  return spec;
}

Analysis analyze_within_limits(const RobotSpec& spec, AnalysisOptions options,
                               const Limits& limits) {
  options.max_seconds = limits.max_seconds;
  options.max_terms = limits.max_terms;
  Watchdog watchdog(limits.max_seconds, std::max(1.0, 0.1 * limits.max_seconds), 3);
  return analyze(spec, options);
}

}  // namespace kinegen::cli
