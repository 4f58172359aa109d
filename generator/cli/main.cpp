// kinegen: verbs analyze, generate, plot and convert. Exit codes: 0 success, 2 bad input or usage,
// 1 internal or output error, 3 analysis stopped at --max-seconds / --max-terms.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli/atomic_file.hpp"
#include "cli/commands.hpp"
#include "spec/spec_error.hpp"
#include "symbolic/budget.hpp"
#include "urdf/urdf_error.hpp"
#include "version.hpp"

namespace {

const char* kUsage =
    "usage:\n"
    "  kinegen analyze SPEC [--format text|markdown|latex|json] [--frames] [--velocities] "
    "[--quiet]\n"
    "                  [-o FILE] [--plots DIR] [--timings] [--max-seconds S] [--max-terms N]\n"
    "                  [--second-order]\n"
    "  kinegen generate SPEC -o DIR [--quiet] [--max-seconds S] [--max-terms N]\n"
    "  kinegen plot SPEC --x Q --y Q [--fix q1=0,q2=-90deg] [--measure M] [--style S] -o FILE.svg\n"
    "  kinegen convert URDF [-o FILE.yaml] [--convention standard|modified] [--quiet]\n"
    "  kinegen analyze|generate|plot --help    the options of one command (and convert --help)\n"
    "  SPEC may be a URDF file (*.urdf) for analyze and plot: [--base LINK] [--tip LINK]\n"
    "                  [--name NAME] [--snap TOL] (convert takes these too)\n"
    "  kinegen --version\n"
    "exit status: 0 success, 1 internal error or output not writable, 2 bad input or usage,\n"
    "  3 analysis stopped at --max-seconds or --max-terms (the message says what to simplify)\n"
    "limits: --max-seconds S  seconds of analysis, default 600, 0 for no limit\n"
    "        --max-terms N    terms per intermediate expression, a whole number from 1 to\n"
    "                         1000000000, default 200000 (there is no unlimited setting)\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("kinegen %s\n", kinegen::kKinegenVersion);
    return 0;
  }
  kinegen::install_output_signal_cleanup();
  try {
    const std::string verb = args[0];
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (verb == "analyze") return kinegen::cli::analyze(rest);
    if (verb == "generate") return kinegen::cli::generate(rest);
    if (verb == "plot") return kinegen::cli::plot(rest);
    if (verb == "convert") return kinegen::cli::convert(rest);
    std::fprintf(stderr, "kinegen: unknown command '%s'\n%s", verb.c_str(), kUsage);
    return 2;
  } catch (const kinegen::cli::UsageError& e) {
    std::fprintf(stderr, "kinegen: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const kinegen::urdf::UrdfError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const kinegen::SpecError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const kinegen::AnalysisLimitError& e) {
    std::fprintf(stderr, "kinegen: %s\n", e.what());
    return 3;
  } catch (const kinegen::OutputError& e) {
    std::fprintf(stderr, "kinegen: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinegen: internal error: %s\n", e.what());
    return 1;
  }
}
