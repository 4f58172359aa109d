// The command line of each verb (CLI11): `--opt value` and `--opt=value` alike, `VERB --help`,
// and a UsageError (status 2) naming the option for anything unknown or malformed. What the
// values mean is checked by the verbs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/analysis_run.hpp"

namespace kinegen::cli {

struct AnalyzeArgs {
  ImportArgs import;
  std::string spec, output, format = "text", plots_dir, ik_free;
  bool quiet = false, frames = false, timings = false, velocities = false, second_order = false;
  Limits limits;
};

struct GenerateArgs {
  ImportArgs import;
  std::string spec, output, ik_free;
  bool quiet = false, timings = false;
  Limits limits;
};

struct PlotArgs {
  ImportArgs import;
  std::string spec, output, csv, x, y, measure, style = "heatmap", resolution, x_range, y_range;
  std::vector<std::string> fix;
  bool timings = false;
  Limits limits;
};

struct ConvertArgs {
  ImportArgs import;
  std::string spec, output, convention = "standard";
  bool quiet = false;
};

// nullopt: --help was asked for and printed on stdout (status 0). Throws UsageError.
std::optional<AnalyzeArgs> parse_analyze_args(const std::vector<std::string>& args);
std::optional<GenerateArgs> parse_generate_args(const std::vector<std::string>& args);
std::optional<PlotArgs> parse_plot_args(const std::vector<std::string>& args);
std::optional<ConvertArgs> parse_convert_args(const std::vector<std::string>& args);

}  // namespace kinegen::cli
