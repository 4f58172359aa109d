// Built only in a -DKINEGEN_SANITIZE=ON build: each mode commits one error the sanitizers must
// report, so that a sanitizer build which silently lost its flags (or a suppression that swallows
// our own leaks) fails ctest instead of passing everything unchecked.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

namespace {

// Read through volatile so the optimiser cannot prove the error away.
volatile int g_index = 0;
void* volatile g_leaked = nullptr;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  g_index = argc + 2;  // 4: one past the end of a 4-element vector
  if (std::strcmp(argv[1], "heap-overflow") == 0) {
    std::vector<int> v(4, 1);
    std::printf("%d\n", v.data()[g_index]);
  } else if (std::strcmp(argv[1], "signed-overflow") == 0) {
    int x = 0x7fffffff - 3 + g_index;  // INT_MAX + 1
    std::printf("%d\n", x);
  } else if (std::strcmp(argv[1], "leak") == 0) {
    g_leaked = std::malloc(64 + static_cast<std::size_t>(g_index));
    g_leaked = nullptr;
  }
  return 0;
}
