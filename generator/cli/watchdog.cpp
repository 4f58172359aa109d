#include "cli/watchdog.hpp"

#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <utility>

namespace kinegen {

namespace {

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

}  // namespace

struct Watchdog::State {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread thread;
};

Watchdog::Watchdog(double limit, double grace, int exit_status, std::string advice,
                   void (*before_exit)()) {
  // No limit, or one so far off (--max-seconds inf, 1e300) that the deadline would overflow the
  // clock: nothing to watch.
  if (!(limit > 0) || !(limit + grace < 1e9)) return;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(limit + std::max(grace, 0.0)));
  state_ = std::make_unique<State>();
  State* s = state_.get();
  // The message is built now: once the deadline passes, the thread only writes and exits, with
  // nothing that could wait on the analysis thread (which may hold the allocator's locks).
  const std::string head = "kinegen: analysis stopped after ";
  const std::string tail = " s, inside one long computation (--max-seconds " + seconds_text(limit) +
                           "): " + advice + " (--max-seconds)\n";
  s->thread = std::thread([s, start, deadline, exit_status, head, tail, before_exit] {
    std::unique_lock<std::mutex> lock(s->m);
    if (s->cv.wait_until(lock, deadline, [s] { return s->done; })) return;
    // The analysis is stuck inside one long computation: leave now. Outputs are written only
    // after the analysis, so there is no partial file; before_exit removes a temporary anyway.
    if (before_exit) before_exit();
    char when[32];
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int n = std::snprintf(when, sizeof when, "%.1f", t);
    // One writev: the line stays whole even if the analysis thread is printing too.
    iovec parts[3] = {{const_cast<char*>(head.data()), head.size()},
                      {when, n > 0 ? static_cast<size_t>(n) : 0},
                      {const_cast<char*>(tail.data()), tail.size()}};
    [[maybe_unused]] const ssize_t w = ::writev(2, parts, 3);
    std::_Exit(exit_status);
  });
}

Watchdog::~Watchdog() {
  if (!state_) return;
  {
    std::lock_guard<std::mutex> lock(state_->m);
    state_->done = true;
  }
  state_->cv.notify_all();
  state_->thread.join();
}

}  // namespace kinegen
