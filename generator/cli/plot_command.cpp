// kinegen plot SPEC --x Q --y Q [...] -o FILE.svg
#include <cstdio>
#include <optional>

#include "analysis/analysis.hpp"
#include "cli/analysis_run.hpp"
#include "cli/atomic_file.hpp"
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
double joint_value(const std::string& text, const RobotSpec& spec, int j, const std::string& what) {
  const bool angle = spec.joints[j].type == JointType::Revolute;
  std::vector<std::string> warnings;
  try {
    const double v = read_joint_value(text, spec.joints[j].type, spec, what, &warnings);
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

const char* kPlotUsage =
    "usage: kinegen plot SPEC --x JOINT --y JOINT -o FILE.svg [options]\n"
    "  --fix q1=0,q2=-90deg      values of other joints, as in a spec (radians, 90deg, pi/2, "
    "3*pi/4,\n"
    "                            a parameter; prismatic: metres);\n"
    "                            unset joints are 0 (or mid-limits), moved to 30deg where 0 would "
    "make\n"
    "                            the whole view singular\n"
    "  --measure M               det (default where det J exists), abs_det, sigma_min (default\n"
    "                            otherwise), manipulability, condition (log scale)\n"
    "  --style S                 heatmap (default), contour, both\n"
    "  --resolution N[xM]        grid nodes per axis, 8..2000 (default 200)\n"
    "  --x-range LO:HI, --y-range LO:HI\n"
    "                            default: the joint's limits, else -pi..pi (prismatic: -1..1 m)\n"
    "  --csv FILE                also write the grid: x,y,value per node (radians / metres)\n"
    "  --timings                 phase timings on stderr\n"
    "  --max-seconds S, --max-terms N\n"
    "                            limits of the analysis, as for analyze (default 600 s, 200000)\n";

struct Args {
  std::string spec, output, csv, x, y, measure, style = "heatmap", resolution, x_range, y_range;
  std::vector<std::string> fix;
  bool timings = false, help = false;
  Limits limits;
};

Args parse(const std::vector<std::string>& args) {
  Args p;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    std::optional<std::string> inline_value;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      inline_value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
    }
    auto value = [&]() -> std::string {
      if (inline_value) return *inline_value;
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      p.help = true;
      return p;
    }
    if (a == "--x")
      p.x = value();
    else if (a == "--y")
      p.y = value();
    else if (a == "--fix")
      p.fix.push_back(value());
    else if (a == "--measure")
      p.measure = value();
    else if (a == "--style")
      p.style = value();
    else if (a == "--resolution")
      p.resolution = value();
    else if (a == "--x-range")
      p.x_range = value();
    else if (a == "--y-range")
      p.y_range = value();
    else if (a == "--csv")
      p.csv = value();
    else if (a == "-o" || a == "--output")
      p.output = value();
    else if (a == "--timings")
      p.timings = true;
    else if (!inline_value && parse_limit_option(args, i, p.limits)) {
    } else if (a == "--quiet" || a == "-q") {
    } else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option '" + a + "' for plot");
    else if (p.spec.empty())
      p.spec = a;
    else
      throw UsageError("more than one spec file given ('" + p.spec + "', '" + a + "')");
  }
  if (p.spec.empty()) throw UsageError("plot: no spec file given");
  if (p.x.empty() || p.y.empty())
    throw UsageError("plot needs --x JOINT and --y JOINT (the two joints to vary)");
  if (p.output.empty())
    throw UsageError("plot needs -o FILE.svg (kinegen plot --help lists the options)");
  return p;
}

}  // namespace

int plot(const std::vector<std::string>& args) {
  const Args p = parse(args);
  if (p.help) {
    std::fputs(kPlotUsage, stdout);
    return 0;
  }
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
    const RobotSpec spec = read_spec(p.spec);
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
