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

// --ik-free: a joint's name, or q1..qN by position (the default names); status 2 naming the
// choices otherwise.
void set_ik_free(ArmModel& spec, const std::string& joint) {
  if (joint.empty()) return;
  if (spec.dof() != 7 || spec.task_rows.size() != 6)
    throw UsageError("--ik-free applies to arms of seven joints on six task rows; " + spec.name +
                     " has " + std::to_string(spec.dof()) + " joints and " +
                     std::to_string(spec.task_rows.size()) + " task rows");
  std::string names;
  for (int j = 0; j < spec.dof(); ++j) {
    if (spec.joints[j].name == joint || joint == "q" + std::to_string(j + 1)) {
      spec.ik_free_joint = j;
      return;
    }
    names += (j ? ", " : "") + spec.joints[j].name;
  }
  throw UsageError("--ik-free: unknown joint '" + joint + "'; the joints of " + spec.name +
                   " are " + names + " (or q1..q7 by position)");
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
  set_ik_free(spec, p.ik_free);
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
  set_ik_free(spec, p.ik_free);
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
