#include "analysis/budget.hpp"

#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "symbolic/kinematics.hpp"  // term_count

namespace kinegen {

namespace {

thread_local const Budget* g_current = nullptr;

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

}  // namespace

std::string budget_advice() {
  return "the symbolic expressions of this spec grow too large: give link parameters numeric "
         "values in the joints instead of parameter names (each name is one more symbol), choose "
         "fewer task_rows (e.g. task_rows: [vx, vy, vz]) so that J is smaller, or raise the limit";
}

std::string budget_advice(const ArmModel& spec) {
  // What makes the expressions large: each length parameter is one more symbol, each constant
  // angle other than a multiple of 90deg brings its own sine and cosine symbols (ring.cpp), and
  // each task row is one more row of J. Advice about anything the spec does not have misleads.
  std::vector<std::string> lengths;
  std::set<std::string> odd_angles;  // distinct, as the ring shares one (c, s) pair per value
  auto use_length = [&](const LengthValue& v) {
    if (!v.param.empty() && std::find(lengths.begin(), lengths.end(), v.param) == lengths.end())
      lengths.push_back(v.param);
  };
  auto use_angle = [&](const AngleValue& v) {
    if (v.kind == AngleValue::Kind::Param)
      odd_angles.insert((v.sign < 0 ? "-" : "") + v.param);
    else if (!(v.number * 2).is_integer())  // not 0, 90deg, 180deg, -90deg
      odd_angles.insert((v.kind == AngleValue::Kind::PiMultiple ? "pi*" : "") +
                        (std::ostringstream() << v.number).str());
  };
  for (const ChainOp& op : spec.ops) {
    if (op.is_rotation())
      use_angle(op.angle);
    else
      use_length(op.length);
  }
  std::vector<std::string> items;
  if (!lengths.empty()) {
    std::string names;
    for (size_t i = 0; i < lengths.size() && i < 4; ++i) names += (i ? ", " : "") + lengths[i];
    if (lengths.size() > 4) names += ", ...";
    items.push_back(
        "give link parameters numeric values in the joints instead of parameter names (" + names +
        (lengths.size() == 1 ? ": the name is" : ": each name is") + " one more symbol)");
  }
  if (!odd_angles.empty())
    items.push_back("write twists and offsets as multiples of 90deg where the arm has them (" +
                    std::to_string(odd_angles.size()) +
                    (odd_angles.size() == 1 ? " angle here is not: it brings"
                                            : " distinct angles here are not: each brings") +
                    " its own sine and cosine symbols or square roots)");
  const size_t rows = spec.task_rows.size(), dof = static_cast<size_t>(spec.dof());
  if (rows > 3 || rows > dof) {
    std::string fewer;
    for (size_t i = 0; i < std::min<size_t>({3, dof, rows - 1}); ++i)
      fewer += std::string(i ? ", " : "") + kTaskRowNames[spec.task_rows[i]];
    items.push_back("choose fewer task_rows (e.g. task_rows: [" + fewer +
                    "]) so that J is smaller");
  }
  if (items.empty())
    return "the symbolic expressions of this spec grow too large, and it has nothing to simplify "
           "(no named lengths, no angles other than multiples of 90deg, at most three task rows): "
           "raise the limit";
  std::string out = "the symbolic expressions of this spec grow too large: ";
  for (const auto& it : items) out += it + ", ";
  return out + "or raise the limit";
}

Budget::Budget(double max_seconds, long max_terms, std::string advice)
    : max_seconds_(max_seconds > 0 ? max_seconds : 0),
      max_terms_(max_terms > 0 ? max_terms : kDefaultMaxTerms),
      advice_(std::move(advice)),
      start_(std::chrono::steady_clock::now()) {}

double Budget::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Budget::check_time(const char* phase) const {
  if (max_seconds_ <= 0) return;
  const double t = elapsed_seconds();
  if (t > max_seconds_)
    throw AnalysisLimitError(
        "analysis stopped after " + seconds_text(t) + " s in phase '" + phase +
        "' (--max-seconds " + seconds_text(max_seconds_) +
        (max_seconds_ == kDefaultMaxSeconds ? ", the default; 0 for no limit" : "") +
        "): " + advice_ + " (--max-seconds)");
}

void Budget::check_terms(std::size_t terms, const char* phase) const {
  if (terms > static_cast<std::size_t>(max_terms_))
    throw AnalysisLimitError("analysis stopped in phase '" + std::string(phase) +
                             "': an intermediate expression has " + std::to_string(terms) +
                             " terms, more than --max-terms " + std::to_string(max_terms_) +
                             (max_terms_ == kDefaultMaxTerms ? " (the default)" : "") + ": " +
                             advice_ + " (--max-terms)");
}

const Budget* Budget::current() { return g_current; }

Budget::Scope::Scope(const Budget& b) : previous_(g_current) { g_current = &b; }
Budget::Scope::~Scope() { g_current = previous_; }

void budget_check(const char* phase) {
  if (const Budget* b = Budget::current()) b->check_time(phase);
}

void budget_check(const char* phase, const GiNaC::ex& e) {
  if (const Budget* b = Budget::current()) {
    b->check_time(phase);
    b->check_terms(term_count(e), phase);
  }
}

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
