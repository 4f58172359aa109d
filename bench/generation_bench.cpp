// Generation time, in process (no start-up, no file writes): parse, every analysis phase, and
// emission of the generated C++, repeated and reported as medians, one JSON object per spec on
// stdout. bench/generation_bench.py drives it and writes the tables of bench/RESULTS.md.
//
//   kinegen_generation_bench [--reps N] [--fkj-only] [--max-seconds S] [--emit-dir DIR] SPEC...
//
// --fkj-only: only what forward/jacobian code needs (lowering + frames, Jacobian, emission), for
// the n-joint scaling table where the full analysis of a 12-joint chain is not the point.
// --emit-dir: also write the generated headers of the last repetition there.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "analysis/analysis.hpp"
#include "codegen/emit_robot.hpp"
#include "spec/dh_model.hpp"
#include "spec/spec_parser.hpp"
#include "symbolic/chain.hpp"
#include "symbolic/kinematics.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Samples {
  std::vector<std::string> order;  // phase names in first-seen order
  std::map<std::string, std::vector<double>> ms;
  void add(const std::string& name, double v) {
    if (!ms.count(name)) order.push_back(name);
    ms[name].push_back(v);
  }
};

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  bool fkj_only = false;
  double max_seconds = 0;
  std::string emit_dir;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--reps")
      reps = std::max(1, std::atoi(value().c_str()));
    else if (a == "--fkj-only")
      fkj_only = true;
    else if (a == "--max-seconds")
      max_seconds = std::atof(value().c_str());
    else if (a == "--emit-dir")
      emit_dir = value();
    else
      specs.push_back(a);
  }
  if (specs.empty()) {
    std::fprintf(stderr,
                 "usage: %s [--reps N] [--fkj-only] [--max-seconds S] [--emit-dir DIR] SPEC...\n",
                 argv[0]);
    return 2;
  }
  int status = 0;
  for (const std::string& path : specs) {
    Samples s;
    std::string error;
    std::map<std::string, std::string> files;
    for (int r = 0; r < reps && error.empty(); ++r) {
      try {
        const double c0 = cpu_ms();
        const auto t0 = Clock::now();
        kinegen::RobotSpec spec = kinegen::parse_robot_spec_file(path);
        s.add("parse", ms_since(t0));
        kinegen::Analysis a;
        if (fkj_only) {
          a.model = kinegen::dh_arm_model(spec);
          a.ring = std::make_unique<kinegen::Ring>(a.model);
          auto t = Clock::now();
          a.chain = kinegen::lower_to_chain(a.model, *a.ring);
          a.frames = kinegen::link_frames(*a.ring, a.chain);
          s.add("forward kinematics", ms_since(t));
          t = Clock::now();
          a.jacobian = kinegen::base_jacobian(*a.ring, a.chain);
          s.add("Jacobian", ms_since(t));
          a.square = false;
        } else {
          kinegen::AnalysisOptions opt;
          opt.quiet = true;
          opt.max_seconds = max_seconds;
          a = kinegen::analyze(kinegen::dh_arm_model(spec), opt);
          for (const auto& [phase, seconds] : a.timings) s.add(phase, seconds * 1e3);
        }
        const auto te = Clock::now();
        files = kinegen::emit_robot_files(a);
        s.add("emission", ms_since(te));
        s.add("total", ms_since(t0));
        s.add("total cpu", cpu_ms() - c0);
      } catch (const std::exception& e) {
        error = e.what();
        status = 1;
      }
    }
    if (!emit_dir.empty() && error.empty())
      for (const auto& [rel, content] : files) {
        const std::filesystem::path out = std::filesystem::path(emit_dir) / rel;
        std::filesystem::create_directories(out.parent_path());
        std::ofstream(out) << content;
      }
    std::string line = "{\"spec\": " + json_string(path) + ", \"reps\": " + std::to_string(reps);
    if (!error.empty()) line += ", \"error\": " + json_string(error);
    line += ", \"median_ms\": {";
    for (size_t k = 0; k < s.order.size(); ++k) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.4f", median(s.ms[s.order[k]]));
      line += (k ? ", " : "") + json_string(s.order[k]) + ": " + buf;
    }
    line += "}}";
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  return status;
}
