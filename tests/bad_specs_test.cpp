// The bad-spec catalogue through the real kinegen binary: for every tests/bad_specs/NAME.expected,
// `kinegen generate tests/bad_specs/NAME.yaml -o DIR` (run from the source root) exits with
// status 2, the first line of stderr is exactly NAME.expected's first line, and DIR stays empty.
// NAME.yaml may be missing (the missing-file case) or a directory (the directory case). Cases
// that cannot be committed as files (unreadable, oversized) are built here.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_run.hpp"
#include "support/slow_spec.hpp"

namespace kinegen::test {
namespace {

const fs::path kSource = KINEGEN_SOURCE_DIR;
const fs::path kCatalogue = kSource / "tests" / "bad_specs";
const auto quote = shell_quote;

std::vector<std::string> catalogue() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCatalogue))
    if (e.path().extension() == ".expected") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BadSpec : public ::testing::TestWithParam<std::string> {};

TEST_P(BadSpec, ExitsWithStatus2TheExpectedMessageAndNoOutput) {
  const std::string name = GetParam();
  const std::string expected = first_line(read_file(kCatalogue / (name + ".expected")));
  ASSERT_FALSE(expected.empty()) << name << ".expected is empty";
  TempDir out;
  const CliResult r = run_kinegen("generate " + quote("tests/bad_specs/" + name + ".yaml") +
                                  " -o " + quote((out.path / "gen").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(first_line(r.err), expected);
  EXPECT_TRUE(out.empty()) << "kinegen created output for a bad spec";
  // analyze agrees, and writes no report.
  const CliResult a = run_kinegen("analyze --quiet " + quote("tests/bad_specs/" + name + ".yaml") +
                                  " -o " + quote((out.path / "report.txt").string()));
  EXPECT_EQ(a.status, 2);
  EXPECT_EQ(first_line(a.err), expected);
  EXPECT_TRUE(out.empty());
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadSpec, ::testing::ValuesIn(catalogue()),
                         [](const auto& info) { return info.param; });

TEST(BadSpecCatalogue, HasAtLeastFortyCasesEachWithAnExplanation) {
  const auto names = catalogue();
  EXPECT_GE(names.size(), 40u);
  for (const auto& n : names) {
    const fs::path spec = kCatalogue / (n + ".yaml");
    if (fs::is_regular_file(spec) && n != "empty" && n != "utf16" && n != "nul_byte") {
      EXPECT_EQ(read_file(spec).rfind("# bad spec:", 0), 0u)
          << n << ".yaml should say what is wrong with it";
    }
  }
}

const char* kGood =
    "name: arm\nparameters:\n  a2: 0.4\njoints:\n"
    "  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}\n"
    "  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}\n";

TEST(BadSpecBuilt, UnreadableFile) {
  const std::string prefix = unprivileged_prefix();
  if (prefix == "-")
    GTEST_SKIP() << "running as root without setpriv: cannot make a file unreadable";
  TempDir dir;
  fs::permissions(dir.path, fs::perms::all);  // 0777: the unprivileged user may enter and write
  const fs::path spec = dir.path / "unreadable.yaml";
  std::ofstream(spec) << kGood;
  fs::permissions(spec, fs::perms::none);
  const CliResult r =
      run_kinegen("generate " + quote(spec.string()) + " -o " + quote((dir.path / "gen").string()),
                  kSource, prefix);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(
      first_line(r.err),
      spec.string() + ": cannot open the robot spec: permission denied (the file is not readable)");
  EXPECT_FALSE(fs::exists(dir.path / "gen"));
}

TEST(BadSpecBuilt, OversizedFileIsRefusedBeforeParsing) {
  TempDir dir;
  const fs::path spec = dir.path / "huge.yaml";
  {
    std::ofstream out(spec);
    out << kGood << "description: >\n";
    for (int i = 0; i < 10000; ++i) out << "  0123456789012345678901234567890123456789\n";
  }
  const auto bytes = fs::file_size(spec);
  const CliResult r =
      run_kinegen("generate " + quote(spec.string()) + " -o " + quote((dir.path / "gen").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(first_line(r.err),
            spec.string() + ": the file is " + std::to_string(bytes) +
                " bytes; a robot spec may be at most 262144 bytes (real ones are a "
                "few kB): is this the right file?");
  EXPECT_FALSE(fs::exists(dir.path / "gen"));
}

TEST(BadSpecBuilt, EndlessInputIsRefusedBeforeParsing) {
  TempDir dir;
  const CliResult r = run_kinegen("generate /dev/zero -o " + quote((dir.path / "gen").string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(first_line(r.err).rfind("/dev/zero: the file is ", 0), 0u) << r.err;
  EXPECT_TRUE(dir.empty());
}

TEST(SpecWarnings, UnusedParameterIsAWarningNotAnError) {
  TempDir dir;
  const fs::path spec = dir.path / "warn.yaml";
  std::ofstream(spec) << "name: warn\nparameters:\n  a2: 0.4\n  L9: 0.1\njoints:\n"
                         "  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}\n";
  const CliResult r = run_kinegen("analyze --quiet " + quote(spec.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(first_line(r.err),
            spec.string() + ":4:3: warning: parameter 'L9' is defined but not used by any joint");
  // generate prints it too, and still writes its files.
  const CliResult g = run_kinegen("generate --quiet " + quote(spec.string()) + " -o " +
                                  quote((dir.path / "gen").string()));
  EXPECT_EQ(g.status, 0) << g.err;
  EXPECT_EQ(first_line(g.err), first_line(r.err));
  EXPECT_TRUE(fs::exists(dir.path / "gen" / "kinegen" / "robots" / "warn.hpp"));
}

// 'alpha: 90' is 90 radians; the CLI prints the parser's warning and goes on.
TEST(SpecWarnings, PlainNumberOfMoreThanATurnSuggestsDegrees) {
  TempDir dir;
  const fs::path spec = dir.path / "ninety.yaml";
  std::ofstream(spec) << "name: ninety\njoints:\n"
                         "  - {type: revolute, a: 0, alpha: 90, d: 0, theta: 0}\n"
                         "  - {type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0}\n";
  const CliResult r = run_kinegen("analyze --quiet " + quote(spec.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(first_line(r.err), spec.string() +
                                   ":3:35: warning: joint 1: 'alpha' is 90 radians, more than a "
                                   "full turn (plain numbers are radians): if you mean degrees, "
                                   "write '90deg'");
}

TEST(AnalysisLimits, MaxTermsStopsWithStatus3AndSaysWhatToDo) {
  TempDir dir;
  // The PUMA 560's determinant minors reach 15 terms or so.
  const CliResult r = run_kinegen("generate --quiet --max-terms 10 robots/puma560.yaml -o " +
                                  quote((dir.path / "gen").string()));
  EXPECT_EQ(r.status, 3) << r.err;
  const std::string line = first_line(r.err);
  EXPECT_EQ(
      line.rfind(
          "kinegen: analysis stopped in phase 'determinant': an intermediate expression has ", 0),
      0u)
      << line;
  EXPECT_NE(line.find("more than --max-terms 10"), std::string::npos) << line;
  EXPECT_NE(line.find("give link parameters numeric values"), std::string::npos) << line;
  EXPECT_NE(line.find("task_rows"), std::string::npos) << line;
  EXPECT_FALSE(fs::exists(dir.path / "gen"));
}

// The numbers in a limit message that come from the run (seconds, terms) or from the symbolic core
// (the phase), replaced by N and P, so that the rest of the line is compared exactly.
std::string normalise_limit_line(const std::string& line) {
  std::string s = std::regex_replace(line, std::regex("after [0-9]+\\.[0-9] s"), "after N s");
  s = std::regex_replace(s, std::regex("has [0-9]+ terms"), "has N terms");
  return std::regex_replace(s, std::regex("in phase '[^']*'"), "in phase 'P'");
}

// What the slow spec is told: it names lengths, has two odd twists (tw, -tw) and six rows.
const std::string kSlowSpecAdvice =
    "the symbolic expressions of this spec grow too large: give link parameters numeric values in "
    "the joints instead of parameter names (a1, d1, a2, d2, ...: each name is one more symbol), "
    "write twists and offsets as multiples of 90deg where the arm has them (2 distinct angles "
    "here are not: each brings its own sine and cosine symbols or square roots), choose fewer "
    "task_rows (e.g. "
    "task_rows: [vx, vy, vz]) so that J is smaller, or raise the limit (--max-seconds)";

// The stop comes within a second of --max-seconds, whether a budget check sees the limit between
// steps or the watchdog ends one uninterruptible GiNaC call (factor() on this arm runs for many
// seconds). It used to come up to 10% of the limit late (a minute at the default).
TEST(AnalysisLimits, MaxSecondsStopsWithinASecondOfTheLimit) {
  TempDir dir;
  const fs::path spec = dir.path / "large.yaml";
  std::ofstream(spec) << slow_symbolic_6r_spec("large");
  for (const char* limit : {"1", "3"}) {
    // What starting and ending a process costs on this machine now (a sanitized build on a loaded
    // machine takes most of a second): not part of how late the limit stops the analysis.
    const auto s0 = std::chrono::steady_clock::now();
    (void)run_kinegen("--version");
    const double startup =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    const auto t0 = std::chrono::steady_clock::now();
    const CliResult r =
        run_kinegen("generate --quiet --max-seconds " + std::string(limit) + " " +
                    quote(spec.string()) + " -o " + quote((dir.path / "gen").string()));
    const double late =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
        std::stod(limit) - startup;
    EXPECT_EQ(r.status, 3) << r.err;
    const std::string line = normalise_limit_line(first_line(r.err));
    const std::string limit_text = std::string(limit) + ".0";
    EXPECT_TRUE(line == "kinegen: analysis stopped after N s in phase 'P' (--max-seconds " +
                            limit_text + "): " + kSlowSpecAdvice ||
                line ==
                    "kinegen: analysis stopped after N s, inside one long computation "
                    "(--max-seconds " +
                        limit_text + "): " + kSlowSpecAdvice)
        << line;
    EXPECT_LT(late, 1.5) << "--max-seconds " << limit;  // functional bound, not a benchmark
    EXPECT_FALSE(fs::exists(dir.path / "gen"));
  }
}

// A spec with no parameters, three task rows and right angles is not told to make parameters
// numeric or to choose fewer task rows: there is nothing of either.
TEST(AnalysisLimits, AdviceFitsASpecWithoutParametersAndThreeTaskRows) {
  TempDir dir;
  const fs::path spec = dir.path / "numeric.yaml";
  std::ofstream(spec) << "name: numeric\njoints:\n"
                         "  - {type: revolute, a: 0.11, alpha: 90deg, d: 0.35, theta: 0}\n"
                         "  - {type: revolute, a: 0.43, alpha: -90deg, d: 0.13, theta: 0}\n"
                         "  - {type: revolute, a: 0.07, alpha: 90deg, d: 0.09, theta: 0}\n"
                         "  - {type: revolute, a: 0.05, alpha: -90deg, d: 0.41, theta: 0}\n"
                         "  - {type: revolute, a: 0.03, alpha: 90deg, d: 0.06, theta: 0}\n"
                         "  - {type: revolute, a: 0.02, alpha: -90deg, d: 0.08, theta: 0}\n"
                         "task_rows: [vx, vy, vz]\n";
  const CliResult r = run_kinegen("analyze --quiet --max-terms 3 " + quote(spec.string()));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(normalise_limit_line(first_line(r.err)),
            "kinegen: analysis stopped in phase 'P': an intermediate expression has N terms, more "
            "than --max-terms 3: the symbolic expressions of this spec grow too large, and it has "
            "nothing to simplify (no named lengths, no angles other than multiples of 90deg, at "
            "most three task rows): raise the limit (--max-terms)");
}

// --max-terms 0 had no documented meaning (it silently meant the default); there is no unlimited
// setting, so it is refused, as are fractions.
TEST(AnalysisLimits, MaxTermsZeroIsRefused) {
  for (const char* v : {"0", "-5", "2.5", "many", "1e10"}) {
    const CliResult r =
        run_kinegen("analyze --quiet --max-terms " + std::string(v) + " robots/planar3r.yaml");
    EXPECT_EQ(r.status, 2) << v;
    EXPECT_EQ(first_line(r.err),
              "kinegen: --max-terms needs a whole number of terms from 1 to 1000000000 (default "
              "200000; there is no unlimited setting); found '" +
                  std::string(v) + "'");
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(run_kinegen("analyze --quiet --max-terms 1e6 robots/planar3r.yaml").status, 0);
  const CliResult help = run_kinegen("--help");
  EXPECT_NE(help.out.find("--max-terms N    terms per intermediate expression, a whole number "
                          "from 1 to\n                         1000000000, default 200000 (there "
                          "is no unlimited setting)"),
            std::string::npos)
      << help.out;
}

TEST(AnalysisLimits, UsageDocumentsStatus3) {
  const CliResult r = run_kinegen("");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("3 analysis stopped at --max-seconds or --max-terms"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace kinegen::test
