#include "cli/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analysis/analysis.hpp"
#include "cli/analysis_run.hpp"
#include "cli/atomic_file.hpp"
#include "cli/command_line.hpp"
#include "cli/plot_output.hpp"
#include "codegen/emit_robot.hpp"
#include "report/report.hpp"

namespace kinegen::cli {

namespace {

template <class Args>
AnalysisOptions options_of(const Args& p) {
  AnalysisOptions o;
  o.quiet = p.quiet;
  o.print_timings = p.timings;
  return o;
}

}  // namespace

int analyze(const std::vector<std::string>& args) {
  const auto parsed = parse_analyze_args(args);
  if (!parsed) return 0;  // --help
  const AnalyzeArgs& p = *parsed;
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
  ArmModel spec = read_model(p.spec, p.import);
  Analysis a = analyze_within_limits(spec, options_of(p), p.limits);
  std::string out = render_report(a, f, {p.frames, p.velocities, p.second_order});
  if (!p.plots_dir.empty()) write_analysis_plots(a, p.plots_dir);
  if (p.output.empty())
    std::fwrite(out.data(), 1, out.size(), stdout);
  else
    write_file_atomically(p.output, out);
  return 0;
}

int generate(const std::vector<std::string>& args) {
  const auto parsed = parse_generate_args(args);
  if (!parsed) return 0;  // --help
  const GenerateArgs& p = *parsed;
  if (p.output.empty()) throw UsageError("generate needs -o DIR");
  ArmModel spec = read_model(p.spec, p.import);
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
