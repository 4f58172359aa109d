#include "cli/analysis_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/atomic_file.hpp"
#include "cli/commands.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_parser.hpp"
#include "urdf/urdf_model.hpp"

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

bool valid_robot_name(const std::string& n) {
  if (n.empty() || n.size() > 64 || n[0] < 'a' || n[0] > 'z') return false;
  for (char c : n)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return n.find("__") == std::string::npos;
}

}  // namespace

bool parse_limit_option(const std::vector<std::string>& args, size_t& i, Limits& limits) {
  const std::string& a = args[i];
  if (a != "--max-seconds" && a != "--max-terms") return false;
  if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
  if (a == "--max-seconds") {
    limits.max_seconds = number_arg(a, args[++i]);
    return true;
  }
  // A whole number of terms: there is no "no limit" (a million-term GiNaC expression takes
  // gigabytes), so 0 is refused rather than given a meaning; the cap keeps the cast exact.
  const std::string& v = args[++i];
  try {
    size_t used = 0;
    const double x = std::stod(v, &used);  // 1e6 is fine too
    if (used == v.size() && x >= 1 && x <= static_cast<double>(kMaxTermsLimit) &&
        x == std::floor(x)) {
      limits.max_terms = static_cast<long>(x);
      return true;
    }
  } catch (const std::exception&) {
  }
  throw UsageError("--max-terms needs a whole number of terms from 1 to " +
                   std::to_string(kMaxTermsLimit) + " (default " +
                   std::to_string(kDefaultMaxTerms) + "; there is no unlimited setting); found '" +
                   v + "'");
}

ArmModel read_model(const std::string& path, const ImportArgs& import) {
  if (urdf::is_urdf_path(path)) {
    urdf::UrdfOptions o{import.base, import.tip, import.name, 1e-9};
    if (!import.snap.empty()) o.snap = number_arg("--snap", import.snap);
    if (!import.name.empty() && !valid_robot_name(import.name))
      throw UsageError(
          "--name must match [a-z][a-z0-9_]* (it names a C++ namespace and files); "
          "found '" +
          import.name + "'");
    ArmModel m = urdf::urdf_arm_model(path, o);
    for (const auto& w : m.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    return m;
  }
  if (import.given())
    throw UsageError("--base, --tip, --name and --snap apply to URDF files (*.urdf) only");
  const RobotSpec spec = parse_robot_spec_file(path);
  for (const auto& w : spec.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  return dh_arm_model(spec);
}

Analysis analyze_within_limits(const ArmModel& spec, AnalysisOptions options,
                               const Limits& limits) {
  options.max_seconds = limits.max_seconds;
  options.max_terms = limits.max_terms;
  // The budget checks stop the analysis at the limit between steps; the watchdog ends the process
  // a quarter of a second later if one uninterruptible step (a GiNaC factor() call can take
  // minutes) is still running, so that the stop is never more than that late.
  Watchdog watchdog(limits.max_seconds, kWatchdogGraceSeconds, 3, budget_advice(spec),
                    remove_output_temporary);
  return analyze(spec, options);
}

}  // namespace kinegen::cli
