// A hard wall-clock deadline around the analysis, for the command line only: it ends the process.
#pragma once

#include <memory>
#include <string>

#include "symbolic/budget.hpp"

namespace kinegen {

// A hard wall-clock deadline for code that cannot check the budget itself (one FLINT factoring
// or GiNaC expansion can run for many seconds on a large arm): past the limit and a grace period it
// calls `before_exit` (if any; it must be async-signal-safe: it runs while the other thread is
// anywhere), prints the limit message with `advice` on stderr and ends the process with
// `exit_status` (std::_Exit: no destructors, which could wait on the busy thread). Only for the
// CLI, around the analysis, before any output file is written.
class Watchdog {
 public:
  // Fires `grace` seconds after `limit` (the --max-seconds value); limit <= 0: does nothing.
  Watchdog(double limit, double grace, int exit_status, std::string advice = budget_advice(),
           void (*before_exit)() = nullptr);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace kinegen
