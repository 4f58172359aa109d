// The URDF route against the YAML route for one arm, side by side in one run: importing
// ../shared/urdf/ur5.urdf (base_link -> tool0) and analysing it, against parsing robots/ur5.yaml
// and analysing it. The analysis is the whole of `kinegen analyze` (det J factored, singular
// conditions, rank drops, blocks), without process start-up or output. Issue 13 asks the URDF
// route to cost at most 1.2x; bench/RESULTS.md records the ratio of the medians.
//   kinegen_urdf_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "analysis/analysis.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_parser.hpp"
#include "urdf/urdf_model.hpp"

namespace {

kinegen::AnalysisOptions quiet() {
  kinegen::AnalysisOptions o;
  o.quiet = true;
  return o;
}

void BM_AnalyzeYaml(benchmark::State& state) {
  const std::string path = KINEGEN_ROBOTS_DIR "/ur5.yaml";
  for (auto _ : state) {
    const kinegen::Analysis a =
        kinegen::analyze(kinegen::dh_arm_model(kinegen::parse_robot_spec_file(path)), quiet());
    benchmark::DoNotOptimize(a.conditions.data());
  }
}

void BM_ImportAndAnalyzeUrdf(benchmark::State& state) {
  const std::string path = KINEGEN_SHARED_URDF_DIR "/ur5.urdf";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("no " + path + " (../shared beside the checkout)").c_str());
    return;
  }
  const kinegen::urdf::UrdfOptions options{"base_link", "tool0", "", 1e-9};
  for (auto _ : state) {
    const kinegen::Analysis a =
        kinegen::analyze(kinegen::urdf::urdf_arm_model(path, options), quiet());
    benchmark::DoNotOptimize(a.conditions.data());
  }
}

}  // namespace

BENCHMARK(BM_AnalyzeYaml)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImportAndAnalyzeUrdf)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
