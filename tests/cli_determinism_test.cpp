// The CLI as a user runs it: separate processes give byte-identical output; exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "support/robots.hpp"

namespace kinegen::test {
namespace {

struct CliRun {
  int status;
  std::string out;
};

CliRun run(const std::string& args) {
  std::string cmd = std::string(KINEGEN_EXE) + " " + args + " 2>/dev/null";
  CliRun r{0, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, {}};
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class CliDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(CliDeterminism, TwoProcessesGiveIdenticalBytesInEveryFormat) {
  for (std::string fmt : {"text", "markdown", "latex", "json"}) {
    const std::string args = "analyze --quiet --frames --format " + fmt + " " + robot_path(GetParam());
    CliRun a = run(args), b = run(args);
    ASSERT_EQ(a.status, 0) << fmt;
    ASSERT_FALSE(a.out.empty());
    EXPECT_EQ(a.out, b.out) << fmt;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, CliDeterminism, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

TEST(Cli, ExitCodes) {
  EXPECT_EQ(run("--version").status, 0);
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("analyze /nonexistent/robot.yaml").status, 2);
  EXPECT_EQ(run("analyze --format pdf " + robot_path("puma560")).status, 2);
}

}  // namespace
}  // namespace kinegen::test
