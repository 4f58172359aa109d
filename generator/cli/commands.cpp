#include "cli/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analysis/analysis.hpp"
#include "cli/analysis_run.hpp"
#include "cli/atomic_file.hpp"
#include "cli/plot_output.hpp"
#include "codegen/emit_robot.hpp"
#include "report/report.hpp"

namespace kinegen::cli {

namespace {

struct Parsed {
  std::string spec, output, format = "text", plots_dir;
  bool quiet = false, frames = false, timings = false, velocities = false;
  Limits limits;
};

Parsed parse_args(const std::vector<std::string>& args, bool allow_format) {
  Parsed p;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--quiet" || a == "-q")
      p.quiet = true;
    else if (allow_format && a == "--frames")
      p.frames = true;
    else if (allow_format && a == "--velocities")
      p.velocities = true;
    else if (allow_format && a == "--format")
      p.format = value();
    else if (allow_format && a == "--plots")
      p.plots_dir = value();
    else if (a == "--timings")
      p.timings = true;
    else if (parse_limit_option(args, i, p.limits)) {
    } else if (allow_format && a.rfind("--format=", 0) == 0)
      p.format = a.substr(9);
    else if (a == "-o" || a == "--output")
      p.output = value();
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option '" + a + "'");
    else if (p.spec.empty())
      p.spec = a;
    else
      throw UsageError("more than one spec file given ('" + p.spec + "', '" + a + "')");
  }
  if (p.spec.empty()) throw UsageError("no spec file given");
  return p;
}

AnalysisOptions options_of(const Parsed& p) {
  AnalysisOptions o;
  o.quiet = p.quiet;
  o.print_timings = p.timings;
  return o;
}

}  // namespace

int analyze(const std::vector<std::string>& args) {
  Parsed p = parse_args(args, true);
  ReportFormat f;
  if (p.format == "text")
    f = ReportFormat::Text;
  else if (p.format == "markdown" || p.format == "md")
    f = ReportFormat::Markdown;
  else if (p.format == "latex")
    f = ReportFormat::Latex;
  else if (p.format == "json")
    f = ReportFormat::Json;
  else
    throw UsageError("--format must be text, markdown, latex or json; found '" + p.format + "'");
  ArmModel spec = read_model(p.spec);
  Analysis a = analyze_within_limits(spec, options_of(p), p.limits);
  std::string out = render_report(a, f, {p.frames, p.velocities});
  if (!p.plots_dir.empty()) write_analysis_plots(a, p.plots_dir);
  if (p.output.empty())
    std::fwrite(out.data(), 1, out.size(), stdout);
  else
    write_file_atomically(p.output, out);
  return 0;
}

int generate(const std::vector<std::string>& args) {
  Parsed p = parse_args(args, false);
  if (p.output.empty()) throw UsageError("generate needs -o DIR");
  ArmModel spec = read_model(p.spec);
  Analysis a = analyze_within_limits(spec, options_of(p), p.limits);
  auto files = emit_robot_files(a);
  // Everything is rendered before anything is written; each file is renamed into place whole.
  namespace fs = std::filesystem;
  for (auto& [rel, content] : files) {
    fs::path path = fs::path(p.output) / rel;
    create_output_directories(path.parent_path().string(), "-o");
    write_file_atomically(path.string(), content);
  }
  return 0;
}

}  // namespace kinegen::cli
