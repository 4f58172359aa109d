// Which form of a factor of det J the generated code evaluates: as expanded, or as printed with
// angle sums (a2*c2 + a3*c23 instead of a2*c2 + a3*c2*c3 - a3*s2*s3), whichever costs less.
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/analysis.hpp"
#include "codegen/lowering.hpp"

namespace kinegen {

const GiNaC::ex& factor_form(const Analysis& a, std::size_t k);

// Each factor of det J evaluated once (in factor_form) and raised to its power by
// multiplication: what det_jacobian() and det_jacobian_gradient() are built from. Empty where
// det J vanishes identically.
struct FactorValues {
  std::vector<CodeValue> value, powered;
};
FactorValues factor_values(const Analysis& a, CodeBuilder& b, Lowering& low);

}  // namespace kinegen
