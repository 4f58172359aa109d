// `kinegen plot` and `kinegen analyze --plots` as a user runs them: files written, and every kind
// of bad input refused with exit status 2 and a message that says what is wrong.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli_run.hpp"
#include "support/robots.hpp"
#include "support/slow_spec.hpp"

namespace kinegen::test {
namespace {

namespace fs = std::filesystem;

TEST(PlotCli, WritesSvgAndCsv) {
  TempDir t;
  const fs::path svg = t.path / "ur5.svg", csv = t.path / "ur5.csv";
  const CliResult r =
      run_kinegen("plot " + robot_path("ur5") +
                  " --x q3 --y q5 --fix q1=0,q2=-90deg,q4=0,q6=0 --resolution 50 -o " +
                  svg.string() + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string s = read_file(svg);
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_NE(s.find("ur5: det J over q3 and q5"), std::string::npos);
  EXPECT_NE(s.find("q2 = −90°"), std::string::npos);
  const std::string c = read_file(csv);
  EXPECT_EQ(c.substr(0, c.find('\n')), "q3_rad,q5_rad,det");
  EXPECT_EQ(std::count(c.begin(), c.end(), '\n'), 1 + 50 * 50);
  // Same input, same bytes.
  const fs::path svg2 = t.path / "again.svg";
  ASSERT_EQ(run_kinegen("plot " + robot_path("ur5") +
                        " --x q3 --y q5 --fix q1=0,q2=-90deg,q4=0,q6=0 --resolution 50 -o " +
                        svg2.string())
                .status,
            0);
  EXPECT_EQ(read_file(svg2), s);
  // The second example of the issue.
  const fs::path contour = t.path / "contour.svg";
  ASSERT_EQ(run_kinegen("plot " + robot_path("ur5") +
                        " --x q2 --y q3 --measure sigma_min --style contour --resolution 60 -o " +
                        contour.string())
                .status,
            0);
  EXPECT_NE(read_file(contour).find("class=\"contour\""), std::string::npos);
}

TEST(PlotCli, BadInputExitsTwoWithAClearMessage) {
  TempDir t;
  const std::string out = " -o " + (t.path / "x.svg").string();
  const std::string ur5 = robot_path("ur5");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"plot " + ur5 + " --x q7 --y q3" + out,
       "unknown joint 'q7' in --x; the joints of ur5 are q1, q2, q3, q4, q5, q6"},
      {"plot " + ur5 + " --x q3 --y theta" + out, "unknown joint 'theta' in --y"},
      {"plot " + ur5 + " --x q3 --y q3" + out, "--x and --y both name q3"},
      {"plot " + ur5 + " --x q3" + out, "plot needs --x JOINT and --y JOINT"},
      {"plot " + ur5 + " --x q3 --y q5", "plot needs -o FILE.svg"},
      {"plot --x q3 --y q5" + out, "no spec file given"},
      {"plot " + ur5 + " --x q3 --y q5 --measure volume" + out,
       "--measure must be det, abs_det, sigma_min"},
      {"plot " + ur5 + " --x q3 --y q5 --style 3d" + out,
       "--style must be heatmap, contour or both"},
      {"plot " + ur5 + " --x q3 --y q5 --resolution 3" + out,
       "--resolution needs a whole number from 8 to 2000"},
      {"plot " + ur5 + " --x q3 --y q5 --resolution lots" + out,
       "--resolution needs a whole number"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q9=0" + out, "unknown joint 'q9' in --fix"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q3=0" + out,
       "q3 is plotted (--x); it cannot also be fixed"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=ninety" + out,
       "--fix q2: 'ninety' is not an angle"},
      // --fix takes the spec's value grammar, and rejects what a spec rejects, for its reason.
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=1.5rad" + out,
       "kinegen: --fix q2 is '1.5rad', but plain numbers are already radians: write '1.5'"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=90°" + out,
       "kinegen: --fix q2 has an unknown angle unit '°' in '90°'; write degrees as '90deg'"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=3pi/4" + out, "found '3pi/4' (write '3*pi')"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=pi/0" + out, "--fix q2: division by zero"},
      {"plot " + ur5 + " --x q3 --y q5 --x-range 0:1rad" + out, "--x-range is '1rad'"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2" + out, "--fix takes JOINT=VALUE items"},
      {"plot " + ur5 + " --x q3 --y q5 --fix q2=0,q2=1" + out, "--fix gives q2 twice"},
      {"plot " + ur5 + " --x q3 --y q5 --x-range 1:0" + out, "--x-range needs LO < HI"},
      {"plot " + ur5 + " --x q3 --y q5 --y-range 0" + out, "--y-range takes LO:HI"},
      {"plot " + ur5 + " --x q3 --y q5 --frobnicate" + out, "unknown option '--frobnicate'"},
      {"plot " + robot_path("seed_rrrrrp") + " --x q3 --y q5 --measure det" + out,
       "det J is identically zero for seed_rrrrrp"},
      {"plot " + robot_path("iiwa7") + " --x q2 --y q4 --measure det" + out,
       "needs a square Jacobian"},
      {"plot /nonexistent/robot.yaml --x q1 --y q2" + out, "/nonexistent/robot.yaml"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_kinegen(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(t.path / "x.svg"));
  const CliResult det =
      run_kinegen("plot " + robot_path("seed_rrrrrp") + " --x q3 --y q5 --measure det" + out);
  EXPECT_NE(det.err.find("--measure sigma_min"), std::string::npos);
  EXPECT_NE(det.err.find("--measure manipulability"), std::string::npos);
}

TEST(PlotCli, AnalyzeWritesOnePicturePerPair) {
  TempDir t;
  const fs::path seed = t.path / "seed", ur5 = t.path / "ur5";
  ASSERT_EQ(
      run_kinegen("analyze --quiet " + robot_path("seed_rrrrrp") + " --plots " + seed.string())
          .status,
      0);
  // The paper's two views of its arm.
  for (const char* f : {"seed_rrrrrp_q3_q5.svg", "seed_rrrrrp_q3_q4.svg"}) {
    ASSERT_TRUE(fs::exists(seed / f)) << f;
    EXPECT_NE(read_file(seed / f).find("σ₅(J)"), std::string::npos)
        << "det J = 0: the measure is sigma_5";
  }
  EXPECT_FALSE(fs::exists(seed / "seed_rrrrrp_q1_q2.svg"));
  ASSERT_EQ(run_kinegen("analyze --quiet " + robot_path("ur5") + " --plots " + ur5.string()).status,
            0);
  for (const char* f : {"ur5_q2_q3.svg", "ur5_q2_q4.svg", "ur5_q3_q4.svg", "ur5_q3_q5.svg"}) {
    ASSERT_TRUE(fs::exists(ur5 / f)) << f;
    const std::string s = read_file(ur5 / f);
    EXPECT_NE(s.find("det J over"), std::string::npos);
    EXPECT_EQ(s.find("the whole view is singular"), std::string::npos)
        << f << ": fixed joints were not moved off a singularity";
  }
}

// The plot's analysis runs under the same limits as analyze's, and a stopped run writes nothing.
TEST(PlotCli, MaxSecondsStopsWithStatus3AndWritesNothing) {
  TempDir t;
  write_file(t.path / "large.yaml", slow_symbolic_6r_spec("large"));
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = run_kinegen("plot " + shell_quote((t.path / "large.yaml").string()) +
                                  " --x q1 --y q2 --max-seconds 0.5 -o " +
                                  shell_quote((t.path / "large.svg").string()));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(first_line(r.err).find("(--max-seconds 0.5)"), std::string::npos) << r.err;
  EXPECT_LT(s, 30.0);
  EXPECT_FALSE(fs::exists(t.path / "large.svg"));
}

// Spec warnings (an unused parameter) reach the user of plot as they do the user of analyze.
TEST(PlotCli, PrintsSpecWarnings) {
  TempDir t;
  std::string spec = read_file(robot_path("planar3r"));
  spec.replace(spec.find("parameters:\n"), 12, "parameters:\n  unused_len: 0.5\n");
  write_file(t.path / "warn.yaml", spec);
  const CliResult r = run_kinegen("plot " + shell_quote((t.path / "warn.yaml").string()) +
                                  " --x q2 --y q3 --resolution 16 -o " +
                                  shell_quote((t.path / "warn.svg").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("unused_len"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(t.path / "warn.svg"));
}

}  // namespace
}  // namespace kinegen::test

namespace kinegen::test {
namespace {

// One grammar for every verb: `--opt value` and `--opt=value` mean the same, values may begin
// with '-', and the joint values are written as in a spec.
TEST(CliOptions, EitherSpellingValuesStartingWithMinusAndSpecValues) {
  TempDir t;
  const fs::path a = t.path / "a.svg", b = t.path / "b.svg";
  ASSERT_EQ(
      run_kinegen("plot " + robot_path("ur5") +
                  " --x q3 --y q5 --fix q1=0,q2=-90deg,q4=0,q6=0 --resolution 24 -o " + a.string())
          .status,
      0);
  const CliResult r = run_kinegen("plot " + robot_path("ur5") +
                                  " --x=q3 --y q5 --fix=q1=0 --fix q2=-pi/2 --fix=q4=0,q6=0 "
                                  "--resolution=24 --output=" +
                                  b.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(b), read_file(a));
  const fs::path c = t.path / "c.svg";
  const CliResult range = run_kinegen("plot " + robot_path("ur5") +
                                      " --x q3 --y q5 --x-range -90deg:90deg --y-range=-pi:0 "
                                      "--resolution 16 -o " +
                                      c.string());
  EXPECT_EQ(range.status, 0) << range.err;
  EXPECT_NE(read_file(c).find("<svg"), std::string::npos);
  const CliResult json =
      run_kinegen("analyze --quiet --format=json --max-seconds=60 " + robot_path("planar3r"));
  EXPECT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(json.out.rfind("{", 0), 0u);
}

TEST(CliOptions, EachVerbHasHelpAndNamesWhatItRejects) {
  for (const char* verb : {"analyze", "generate", "plot"}) {
    const CliResult h = run_kinegen(std::string(verb) + " --help");
    EXPECT_EQ(h.status, 0) << verb;
    EXPECT_NE(h.out.find("\nUsage: kinegen " + std::string(verb) + " [OPTIONS] [SPEC]\n"),
              std::string::npos)
        << h.out;
    EXPECT_NE(h.out.find("--max-terms N"), std::string::npos) << h.out;
    EXPECT_EQ(run_kinegen(std::string(verb) + " -h").out, h.out);
  }
  EXPECT_NE(run_kinegen("analyze --help").out.find("--format F"), std::string::npos);
  EXPECT_NE(run_kinegen("plot --help").out.find("--fix Q=V"), std::string::npos);
  EXPECT_NE(run_kinegen("--help").out.find("kinegen analyze|generate|plot --help"),
            std::string::npos);
  const std::string ur5 = robot_path("ur5");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"analyze --frobnicate=3 " + ur5, "kinegen: unknown option '--frobnicate'"},
      {"generate " + ur5 + " --format json -o x", "kinegen: unknown option '--format'"},
      {"analyze " + ur5 + " --format", "kinegen: --format needs a value"},
      {"analyze --format=pdf " + ur5,
       "kinegen: --format must be text, markdown, latex or json; found 'pdf'"},
      {"analyze --max-seconds=-1 " + ur5, "kinegen: --max-seconds needs a non-negative number"},
      {"analyze " + ur5 + " " + ur5, "kinegen: more than one spec file given"},
      {"plot " + ur5 + " --x q3 --y q5 --resolution=lots -o x.svg",
       "kinegen: --resolution needs a whole number"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = run_kinegen(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(first_line(r.err).rfind(message, 0), 0u) << args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace kinegen::test
