#include "symbolic/budget.hpp"

#include <cstdio>
#include <utility>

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
  budget_check_terms(phase, term_count(e));
}

void budget_check_terms(const char* phase, size_t terms) {
  if (const Budget* b = Budget::current()) {
    b->check_time(phase);
    b->check_terms(terms, phase);
  }
}

}  // namespace kinegen
