// Phase progress on stderr for phases that take more than a second (silenced by --quiet).
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace kinegen {

class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Ends the current phase (recording its time) and starts the next.
  void phase(const std::string& name);
  void finish();
  const std::vector<std::pair<std::string, double>>& timings() const { return timings_; }

 private:
  void watch(std::string name, std::chrono::steady_clock::time_point start);

  bool quiet_;
  std::string current_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::pair<std::string, double>> timings_;
  std::thread watcher_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false;
};

}  // namespace kinegen
