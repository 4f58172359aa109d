// How long and how large the symbolic analysis may grow (--max-seconds, --max-terms).
//
// analyze() opens a Budget::Scope; the long loops (Laplace expansion, factoring) and the phase
// boundaries call budget_check(), which throws AnalysisLimitError once a limit is passed. Without
// an open scope the checks do nothing, so the symbolic functions stay usable on their own.
#pragma once

#include <ginac/ginac.h>

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace kinegen {

// An analysis stopped at a configured limit; the message says what to do instead.
struct AnalysisLimitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Intermediate expressions past this many terms stop the analysis unless --max-terms says
// otherwise: the largest determinant of the shipped robots has a few hundred terms, and a
// million-term GiNaC expression takes gigabytes.
inline constexpr long kDefaultMaxTerms = 200000;

// The command line's time limit unless --max-seconds says otherwise (0: none). The shipped robots
// take under a second; without a default, a fully symbolic general 6R arm inside somebody's build
// (kinegen_generate) would run on without end instead of failing with advice.
inline constexpr double kDefaultMaxSeconds = 600;

// What to do about a limit that was hit, for the end of its message, for any spec (the advice for
// one spec: symbolic/budget_advice.hpp).
std::string budget_advice();

class Budget {
 public:
  // max_seconds <= 0: no time limit; max_terms <= 0: kDefaultMaxTerms. `advice` ends the limit
  // messages: what to change in the spec (budget_advice(spec)).
  Budget(double max_seconds, long max_terms, std::string advice = budget_advice());

  void check_time(const char* phase) const;
  void check_terms(std::size_t terms, const char* phase) const;
  double elapsed_seconds() const;
  double max_seconds() const { return max_seconds_; }
  long max_terms() const { return max_terms_; }

  // The budget of the analysis running on this thread, if any.
  static const Budget* current();
  class Scope {
   public:
    explicit Scope(const Budget& b);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const Budget* previous_;
  };

 private:
  double max_seconds_;
  long max_terms_;
  std::string advice_;
  std::chrono::steady_clock::time_point start_;
};

// Checks the current budget, if any: time, and (with e) the size of e.
void budget_check(const char* phase);
void budget_check(const char* phase, const GiNaC::ex& e);
void budget_check_terms(const char* phase, size_t terms);

}  // namespace kinegen
