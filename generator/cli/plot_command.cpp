// kinegen plot SPEC --x Q --y Q [...] -o FILE.svg: checks the values of the options and plots.
#include <cstdio>
#include <optional>

#include "analysis/analysis.hpp"
#include "cli/analysis_run.hpp"
#include "cli/atomic_file.hpp"
#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "plot/plot.hpp"
#include "spec/value_grammar.hpp"

namespace kinegen::cli {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep)
      out.push_back(cur), cur.clear();
    else
      cur += c;
  }
  out.push_back(cur);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

int positive_int(const std::string& opt, const std::string& v, int lo, int hi) {
  try {
    size_t used = 0;
    const long x = std::stol(v, &used);
    if (used == v.size() && x >= lo && x <= hi) return static_cast<int>(x);
  } catch (const std::exception&) {
  }
  throw UsageError(opt + " needs a whole number from " + std::to_string(lo) + " to " +
                   std::to_string(hi) + "; found '" + v + "'");
}

// A joint position in the spec's value grammar (what a spec's `limits` take), so that a value
// written in a spec can be pasted on the command line and back.
double joint_value(const std::string& text, const ArmModel& spec, int j, const std::string& what) {
  const bool angle = spec.joints[j].type == JointType::Revolute;
  std::vector<std::string> warnings;
  try {
    const double v = read_joint_value(text, spec.joints[j].type, spec.parameters, what, &warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "kinegen: %s\n", w.c_str());
    return v;
  } catch (const ValueError& e) {
    if (!e.generic()) throw UsageError(e.what());
    std::string names;
    for (const auto& p : spec.parameters) names += (names.empty() ? "" : ", ") + p.name;
    throw UsageError(what + ": '" + trim(text) + "' is not " + (angle ? "an angle" : "a length") +
                     "; write " +
                     (angle ? "radians (1.57), degrees (90deg) or a multiple of pi (pi/2, 3*pi/4)"
                            : "metres (0.1)") +
                     (names.empty() ? "" : ", or a parameter of the spec (" + names + ")"));
  }
}

}  // namespace

int plot(const std::vector<std::string>& args) {
  const auto parsed = parse_plot_args(args);
  if (!parsed) return 0;  // --help
  const PlotArgs& p = *parsed;
  try {
    // Everything about the arguments is checked before the analysis runs.
    plot::PlotRequest req;
    req.measure = p.measure.empty() ? std::nullopt : std::optional(plot::parse_measure(p.measure));
    req.style = plot::parse_style(p.style);
    if (!p.resolution.empty()) {
      const auto parts = split(p.resolution, 'x');
      if (parts.size() > 2)
        throw UsageError("--resolution takes N or NxM; found '" + p.resolution + "'");
      req.nx = positive_int("--resolution", parts[0], 8, 2000);
      req.ny = parts.size() == 2 ? positive_int("--resolution", parts[1], 8, 2000) : req.nx;
    }
    const ArmModel spec = read_model(p.spec, p.import);
    req.x = plot::find_joint(spec, p.x, "--x");
    req.y = plot::find_joint(spec, p.y, "--y");
    if (req.x == req.y)
      throw UsageError("--x and --y both name " + p.x + "; plot two different joints");
    req.fixed.resize(spec.dof());
    for (const auto& list : p.fix)
      for (const auto& item : split(list, ',')) {
        const std::string it = trim(item);
        if (it.empty()) continue;
        const auto eq = it.find('=');
        if (eq == std::string::npos)
          throw UsageError("--fix takes JOINT=VALUE items; found '" + it + "'");
        const std::string name = trim(it.substr(0, eq));
        const int j = plot::find_joint(spec, name, "--fix");
        if (j == req.x || j == req.y)
          throw UsageError("--fix " + name + ": " + name + " is plotted (--" +
                           (j == req.x ? "x" : "y") + "); it cannot also be fixed");
        if (req.fixed[j]) throw UsageError("--fix gives " + name + " twice");
        const double val = joint_value(it.substr(eq + 1), spec, j, "--fix " + name);
        const auto& lim = spec.joints[j].limits;
        if (lim && (val < lim->first - 1e-12 || val > lim->second + 1e-12))
          std::fprintf(stderr,
                       "kinegen: warning: --fix %s is outside the joint's limits [%g, %g]\n",
                       it.c_str(), lim->first, lim->second);
        req.fixed[j] = val;
      }
    auto range = [&](const std::string& text, int j,
                     const std::string& opt) -> std::optional<std::pair<double, double>> {
      if (text.empty()) return std::nullopt;
      const auto parts = split(text, ':');
      if (parts.size() != 2)
        throw UsageError(opt + " takes LO:HI (e.g. -90deg:90deg); found '" + text + "'");
      const double lo = joint_value(parts[0], spec, j, opt);
      const double hi = joint_value(parts[1], spec, j, opt);
      if (!(hi > lo)) throw UsageError(opt + " needs LO < HI; found '" + text + "'");
      return std::make_pair(lo, hi);
    };
    req.x_range = range(p.x_range, req.x, "--x-range");
    req.y_range = range(p.y_range, req.y, "--y-range");
    req.csv = !p.csv.empty();

    AnalysisOptions opt;
    opt.quiet = true;
    Analysis a = analyze_within_limits(spec, opt, p.limits);
    const plot::PlotResult r = plot::make_plot(a, req);
    if (!r.moved_note.empty()) std::fprintf(stderr, "kinegen: note: %s\n", r.moved_note.c_str());
    write_file_atomically(p.output, r.svg);
    if (req.csv) write_file_atomically(p.csv, r.csv);
    if (p.timings) {
      for (const auto& [phase, seconds] : a.timings)
        std::fprintf(stderr, "kinegen: analysis %-18s %9.3f ms\n", phase.c_str(), seconds * 1e3);
      for (const auto& [phase, seconds] : r.timings)
        std::fprintf(stderr, "kinegen: plot     %-18s %9.3f ms\n", phase.c_str(), seconds * 1e3);
    }
  } catch (const plot::PlotError& e) {
    throw UsageError(e.what());
  }
  return 0;
}

}  // namespace kinegen::cli
