// Compiled into each program that links kinegen_core (kinegen and the tests): the program runs
// with address-space randomisation off, so that one spec takes the same path through GiNaC on
// every run.
//
// Why: GiNaC seeds the hash of each of its classes with the address of the class's type name
// (ginac/hash_seed.h), and orders the terms of sums and products by those hashes. With ASLR the
// address, and with it the term order, changes from run to run; expansion, normal forms and the
// rank-drop search follow the order (GiNaC's factor() did too, and its time on one arm was seen to
// vary from seconds to minutes between runs; factoring is FLINT's now). Without randomisation one
// build on one machine gives one order: a slow arm is slow every time (and a test's time is what it
// was), never by chance in one CI run.
//
// How: before main, a process that still randomises sets ADDR_NO_RANDOMIZE (inherited across
// exec) and executes itself again with the same arguments and environment. Where personality()
// or the exec is refused (a sandbox), the program runs on as it is. KINEGEN_KEEP_ASLR=1 opts
// out.
#if defined(__linux__)

#include <sys/personality.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace {

// glibc passes argc, argv and envp to the functions of .init_array.
__attribute__((constructor)) void run_with_stable_layout(int /*argc*/, char** argv, char** envp) {
  const char* keep = std::getenv("KINEGEN_KEEP_ASLR");
  if (keep && std::strcmp(keep, "1") == 0) return;
  // Under valgrind /proc/self/exe is valgrind itself.
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && std::strstr(preload, "vgpreload")) return;
  const int current = personality(0xffffffff);
  if (current == -1 || (current & ADDR_NO_RANDOMIZE)) return;
  if (personality(static_cast<unsigned long>(current) | ADDR_NO_RANDOMIZE) == -1) return;
  execve("/proc/self/exe", argv, envp);
  // The exec failed: run on, randomised as before.
  personality(static_cast<unsigned long>(current));
}

}  // namespace

#endif
