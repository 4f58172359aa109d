// Compiled into every program that links kinegen_core in a -DKINEGEN_SANITIZE=ON build (kinegen
// and the tests), so that they run under the sanitizers the same way from ctest, from test
// discovery at build time and by hand, without environment variables.

// CLN allocates a few bytes in its static initialisers and never frees them. That is not ours to
// fix, and it would otherwise fail every program at exit under LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() { return "leak:libcln.so\n"; }
// Quiet about it: tests compare the programs' stderr.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

// A UndefinedBehaviorSanitizer report with the stack that led to it.
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1"; }
