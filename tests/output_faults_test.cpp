// Faults while writing output: an unwritable target, a generator killed mid-run, and no file
// written outside the paths given. The previously generated files must stay byte-identical.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "support/cli_run.hpp"
#include "support/slow_spec.hpp"

namespace kinegen::test {
namespace {

const fs::path kSource = KINEGEN_SOURCE_DIR;
const auto quote = shell_quote;

// The PUMA 560 under another name, with a2 as given: quick to generate, and a different a2 gives
// different bytes in the same files.
std::string fast_spec(const std::string& a2) {
  std::string s = read_file(kSource / "robots" / "puma560.yaml");
  s.replace(s.find("name: puma560"), 13, "name: faultarm");
  s.replace(s.find("a2: 0.4318"), 10, "a2: " + a2);
  return s;
}

std::string generate_args(const fs::path& spec, const fs::path& out) {
  return "generate --quiet " + quote(spec.string()) + " -o " + quote(out.string());
}

bool has_temporaries(const std::map<std::string, std::string>& snap) {
  for (const auto& [rel, bytes] : snap)
    if (fs::path(rel).filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

TEST(OutputFaults, UnwritableTargetDirectoryLeavesPreviousFilesByteIdentical) {
  const std::string prefix = unprivileged_prefix();
  if (prefix == "-")
    GTEST_SKIP() << "running as root without setpriv: cannot make a directory unwritable";
  TempDir w;
  fs::permissions(w.path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
  write_file(w.path / "v1.yaml", fast_spec("0.4318"));
  write_file(w.path / "v2.yaml", fast_spec("0.5"));
  const fs::path out = w.path / "out";
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v1.yaml", out)).status, 0);
  const auto before = snapshot(out);
  ASSERT_EQ(before.size(), 4u);  // kinegen/, kinegen/robots/, the two headers
  const fs::path robots = out / "kinegen" / "robots";
  fs::permissions(robots, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);

  const CliResult r = run_kinegen(generate_args(w.path / "v2.yaml", out), kSource, prefix);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(first_line(r.err), "kinegen: cannot write a temporary file in the directory of '" +
                                   (robots / "faultarm.hpp").string() + "': Permission denied");
  EXPECT_EQ(snapshot(out), before);

  // The change would have shown: the same run into a writable directory gives other bytes.
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v2.yaml", w.path / "other")).status, 0);
  EXPECT_NE(read_file(w.path / "other" / "kinegen" / "robots" / "faultarm.hpp"),
            before.at("kinegen/robots/faultarm.hpp"));
}

TEST(OutputFaults, TargetThatIsAFileIsAnOutputErrorAndTouchesNothing) {
  TempDir w;
  write_file(w.path / "v1.yaml", fast_spec("0.4318"));
  write_file(w.path / "out", "not a directory\n");
  const auto before = snapshot(w.path);
  const CliResult r = run_kinegen(generate_args(w.path / "v1.yaml", w.path / "out"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(first_line(r.err).rfind(
                "kinegen: cannot create the directory '" + (w.path / "out").string(), 0),
            0u)
      << r.err;
  EXPECT_EQ(snapshot(w.path), before);
}

// An output place that cannot be created is the user's mistake (status 1, not "internal error"):
// the message names the first directory that cannot be made, or the file, and why.
TEST(OutputFaults, OutputPlaceThatCannotBeCreatedIsNamedWithTheReason) {
  TempDir w;
  write_file(w.path / "arm.yaml", fast_spec("0.4318"));
  write_file(w.path / "file", "not a directory\n");
  const std::string spec = quote((w.path / "arm.yaml").string());
  const std::string file = (w.path / "file").string(), missing = (w.path / "missing").string();
  auto expect_output_error = [&](const std::string& args, const std::string& line) {
    const auto before = snapshot(w.path);
    const CliResult r = run_kinegen(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_EQ(first_line(r.err), line) << args;
    EXPECT_EQ(snapshot(w.path), before) << args << ": something was written";
  };
  expect_output_error(
      "generate --quiet " + spec + " -o " + quote(file + "/gen"),
      "kinegen: cannot create the directory '" + file + "' (-o): it exists and is not a directory");
  expect_output_error("analyze --quiet " + spec + " -o " + quote(missing + "/report.txt"),
                      "kinegen: cannot write '" + missing + "/report.txt': the directory '" +
                          missing + "' does not exist");
  expect_output_error("analyze --quiet " + spec + " -o " + quote(file + "/report.txt"),
                      "kinegen: cannot write '" + file + "/report.txt': a part of the path '" +
                          file + "' is not a directory");
  expect_output_error("analyze --quiet " + spec + " --plots " + quote(file + "/plots"),
                      "kinegen: cannot create the directory '" + file +
                          "' (--plots): it exists and is not a directory");
  expect_output_error("plot " + spec + " --x q2 --y q3 --fix q5=30deg --resolution 16 -o " +
                          quote(missing + "/p.svg"),
                      "kinegen: cannot write '" + missing + "/p.svg': the directory '" + missing +
                          "' does not exist");

  // /proc refuses new entries with ENOENT although it exists: the message says so.
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc here";
  expect_output_error("generate --quiet " + spec + " -o /proc/nope",
                      "kinegen: cannot create the directory '/proc/nope' (-o): '/proc' does not "
                      "accept new directories (No such file or directory)");
  expect_output_error("analyze --quiet " + spec + " --plots /proc/nope",
                      "kinegen: cannot create the directory '/proc/nope' (--plots): '/proc' does "
                      "not accept new directories (No such file or directory)");
  expect_output_error("analyze --quiet " + spec + " -o /proc/nope.txt",
                      "kinegen: cannot write '/proc/nope.txt': '/proc' does not accept new files "
                      "(No such file or directory)");
}

// --plots into a directory the user may not write: status 1, the path and the reason.
TEST(OutputFaults, UnwritablePlotsDirectoryIsNamedWithTheReason) {
  const std::string prefix = unprivileged_prefix();
  if (prefix == "-")
    GTEST_SKIP() << "running as root without setpriv: cannot make a directory unwritable";
  TempDir w;
  fs::permissions(w.path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
  write_file(w.path / "arm.yaml", fast_spec("0.4318"));
  const fs::path plots = w.path / "plots";
  const CliResult r = run_kinegen("analyze --quiet " + quote((w.path / "arm.yaml").string()) +
                                      " --plots " + quote(plots.string()),
                                  kSource, prefix);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(first_line(r.err), "kinegen: cannot create the directory '" + plots.string() +
                                   "' (--plots): Permission denied");
  EXPECT_FALSE(fs::exists(plots));
}

// Kills a run of `spec` into `out` with `sig` after `delay`; true if it was still running then.
bool kill_run(const fs::path& spec, const fs::path& out, int sig, std::chrono::milliseconds delay) {
  const pid_t pid = spawn_kinegen({"generate", "--quiet", spec.string(), "-o", out.string()});
  std::this_thread::sleep_for(delay);
  int st = 0;
  const bool running = waitpid(pid, &st, WNOHANG) == 0;
  if (running) {
    kill(pid, sig);
    waitpid(pid, &st, 0);
  }
  return running;
}

TEST(OutputFaults, KilledGeneratorLeavesPreviousFilesByteIdentical) {
  TempDir w;
  write_file(w.path / "v1.yaml", fast_spec("0.4318"));
  write_file(w.path / "slow.yaml", slow_symbolic_6r_spec("faultarm"));
  const fs::path out = w.path / "out";
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v1.yaml", out)).status, 0);
  const auto before = snapshot(out);
  for (int sig : {SIGKILL, SIGTERM, SIGINT})
    for (int ms : {100, 400, 1200}) {
      EXPECT_TRUE(kill_run(w.path / "slow.yaml", out, sig, std::chrono::milliseconds(ms)))
          << "the slow spec finished within " << ms << " ms: the test would not kill anything";
      EXPECT_EQ(snapshot(out), before) << "signal " << sig << " after " << ms << " ms";
    }
}

// Killed at random moments of a quick run, including while it writes: every target file is
// either the previous version or the new one, whole. A SIGKILL can leave a hidden temporary
// (".NAME.tmp.PID"); the next successful run removes it.
TEST(OutputFaults, KillAtAnyMomentNeverLeavesAPartialFile) {
  TempDir w;
  write_file(w.path / "v1.yaml", fast_spec("0.4318"));
  write_file(w.path / "v2.yaml", fast_spec("0.5"));
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v1.yaml", w.path / "old")).status, 0);
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v2.yaml", w.path / "new")).status, 0);
  const auto old_files = snapshot(w.path / "old"), new_files = snapshot(w.path / "new");
  // How long a run takes here, to spread the kills over it.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v2.yaml", w.path / "timing")).status, 0);
  const auto run_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay(0, static_cast<int>(run_ms.count()) + 20);
  const fs::path out = w.path / "out";
  for (int k = 0; k < 12; ++k) {
    fs::remove_all(out);
    fs::copy(w.path / "old", out, fs::copy_options::recursive);
    kill_run(w.path / "v2.yaml", out, SIGKILL, std::chrono::milliseconds(delay(rng)));
    for (const auto& [rel, bytes] : snapshot(out)) {
      if (fs::path(rel).filename().string().find(".tmp.") != std::string::npos) continue;
      ASSERT_TRUE(old_files.count(rel)) << "unexpected file " << rel;
      EXPECT_TRUE(bytes == old_files.at(rel) || bytes == new_files.at(rel))
          << rel << " is neither version";
    }
  }
  ASSERT_EQ(run_kinegen(generate_args(w.path / "v2.yaml", out)).status, 0);
  EXPECT_FALSE(has_temporaries(snapshot(out)));
  EXPECT_EQ(snapshot(out), new_files);
}

TEST(OutputFaults, WritesOnlyThePathsGiven) {
  TempDir w;
  for (const char* d : {"specs", "cwd", "home", "tmp", "reports"}) fs::create_directory(w.path / d);
  write_file(w.path / "specs" / "arm.yaml", read_file(kSource / "robots" / "planar3r.yaml"));
  const std::string env = "env HOME=" + quote((w.path / "home").string()) +
                          " TMPDIR=" + quote((w.path / "tmp").string()) + " ";
  const fs::path spec = w.path / "specs" / "arm.yaml";
  EXPECT_EQ(run_kinegen(generate_args(spec, w.path / "out"), w.path / "cwd", env).status, 0);
  EXPECT_EQ(run_kinegen("analyze --quiet --format json " + quote(spec.string()) + " -o " +
                            quote((w.path / "reports" / "planar3r.json").string()),
                        w.path / "cwd", env)
                .status,
            0);
  std::vector<std::string> files;
  for (const auto& [rel, bytes] : snapshot(w.path)) files.push_back(rel);
  const std::vector<std::string> expected = {"cwd/",
                                             "home/",
                                             "out/",
                                             "out/kinegen/",
                                             "out/kinegen/robots/",
                                             "out/kinegen/robots/planar3r.hpp",
                                             "out/kinegen/robots/planar3r_spec.hpp",
                                             "reports/",
                                             "reports/planar3r.json",
                                             "specs/",
                                             "specs/arm.yaml",
                                             "tmp/"};
  EXPECT_EQ(files, expected);
}

}  // namespace
}  // namespace kinegen::test
