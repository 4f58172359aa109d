#include "analysis/progress.hpp"

#include <cstdio>

namespace kinegen {

using clock_type = std::chrono::steady_clock;

void Progress::watch(std::string name, clock_type::time_point start) {
  std::unique_lock lock(mu_);
  // A watcher thread prints only strings it owns: GiNaC is not thread-safe and is never touched.
  while (!cv_.wait_for(lock, std::chrono::seconds(1), [&] { return done_; })) {
    double s = std::chrono::duration<double>(clock_type::now() - start).count();
    std::fprintf(stderr, "kinegen: %s ... %.1f s\n", name.c_str(), s);
  }
}

void Progress::finish() {
  if (current_.empty()) return;
  {
    std::lock_guard lock(mu_);
    done_ = true;
  }
  cv_.notify_all();
  if (watcher_.joinable()) watcher_.join();
  double s = std::chrono::duration<double>(clock_type::now() - start_).count();
  if (!quiet_ && s > 1.0) std::fprintf(stderr, "kinegen: %s done in %.2f s\n", current_.c_str(), s);
  timings_.emplace_back(current_, s);
  current_.clear();
}

void Progress::phase(const std::string& name) {
  finish();
  current_ = name;
  start_ = clock_type::now();
  done_ = false;
  if (!quiet_) watcher_ = std::thread(&Progress::watch, this, name, start_);
}

}  // namespace kinegen
