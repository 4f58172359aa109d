// Fast numeric evaluation of ring polynomials at many configurations (for checks, sampling and
// plots): a polynomial is flattened once into terms over value slots, instead of GiNaC subs.
#pragma once

#include <vector>

#include "symbolic/ring.hpp"

namespace kinegen {

class NumericEvaluator {
 public:
  explicit NumericEvaluator(const Ring& ring);
  // Slot values at configuration q (default parameters).
  std::vector<double> slots(const std::vector<double>& q) const;

  struct Compiled {
    struct Term {
      double coeff;
      std::vector<std::pair<int, int>> powers;  // (slot, exponent)
    };
    std::vector<Term> terms;
  };
  Compiled compile(const ex& polynomial) const;
  static double eval(const Compiled& c, const std::vector<double>& slots);

 private:
  const Ring& ring_;
  std::vector<ex> symbols_;
};

}  // namespace kinegen
