// The CLI as a user runs it: separate processes give byte-identical output; exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "support/cli_run.hpp"
#include "support/robots.hpp"

namespace kinegen::test {
namespace {

class CliDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(CliDeterminism, TwoProcessesGiveIdenticalBytesInEveryFormat) {
  for (std::string fmt : {"text", "markdown", "latex", "json"}) {
    const std::string args =
        "analyze --quiet --frames --format " + fmt + " " + robot_path(GetParam());
    CliResult a = run_kinegen(args), b = run_kinegen(args);
    ASSERT_EQ(a.status, 0) << fmt;
    ASSERT_FALSE(a.out.empty());
    EXPECT_EQ(a.out, b.out) << fmt;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, CliDeterminism, ::testing::ValuesIn(robot_names()),
                         [](const auto& info) { return info.param; });

TEST(Cli, ExitCodes) {
  EXPECT_EQ(run_kinegen("--version").status, 0);
  EXPECT_EQ(run_kinegen("").status, 2);
  EXPECT_EQ(run_kinegen("frobnicate").status, 2);
  EXPECT_EQ(run_kinegen("analyze /nonexistent/robot.yaml").status, 2);
  EXPECT_EQ(run_kinegen("analyze --format pdf " + robot_path("puma560")).status, 2);
}

}  // namespace
}  // namespace kinegen::test
