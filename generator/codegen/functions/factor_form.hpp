// Which form of a factor of det J the generated code evaluates: as expanded, or as printed with
// angle sums (a2*c2 + a3*c23 instead of a2*c2 + a3*c2*c3 - a3*s2*s3), whichever costs less.
#pragma once

#include <cstddef>

#include "analysis/analysis.hpp"

namespace kinegen {

const GiNaC::ex& factor_form(const Analysis& a, std::size_t k);

}  // namespace kinegen
