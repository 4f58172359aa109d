// The programs that link kinegen_core run without address-space randomisation
// (generator/util/stable_layout.cpp), so that GiNaC's term order, and the analysis's time, is the
// same on every run: this test program is one of them.
#include <gtest/gtest.h>
#include <sys/personality.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

TEST(StableLayout, ThisProgramRunsWithoutAddressRandomisation) {
  const char* keep = std::getenv("KINEGEN_KEEP_ASLR");
  if (keep && std::strcmp(keep, "1") == 0) GTEST_SKIP() << "KINEGEN_KEEP_ASLR=1 is set";
  const int p = personality(0xffffffff);
  ASSERT_NE(p, -1);
  EXPECT_TRUE(p & ADDR_NO_RANDOMIZE)
      << "personality() or the exec was refused here: the analysis's term order varies by run";
}

// Started from a process that randomises (as from a shell), the program executes itself again
// with randomisation off: the test above passes in such a child.
TEST(StableLayout, AProgramStartedWithRandomisationTurnsItOff) {
  const int p = personality(0xffffffff);
  ASSERT_NE(p, -1);
  const pid_t pid = fork();
  ASSERT_NE(pid, -1);
  if (pid == 0) {
    personality(static_cast<unsigned long>(p) & ~static_cast<unsigned long>(ADDR_NO_RANDOMIZE));
    std::string filter = "--gtest_filter=StableLayout.ThisProgramRunsWithoutAddressRandomisation";
    std::string exe = "/proc/self/exe";
    char* argv[] = {exe.data(), filter.data(), nullptr};
    if (std::FILE* null = std::fopen("/dev/null", "w")) dup2(fileno(null), 1);
    execv(exe.c_str(), argv);
    _exit(127);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
