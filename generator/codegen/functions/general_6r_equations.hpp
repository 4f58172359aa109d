// The general 6R solver's 14 equations as generated code (issue 15): per joint the closure may
// start at, a lambda that writes the coefficients P0, Pc, Ps and Q from the pose T, with the arm's
// links exact up to their folding into double and its structural zeros gone.
#pragma once

#include <functional>
#include <string>

#include "codegen/code_builder.hpp"
#include "ik/ik_method.hpp"

namespace kinegen::emitters {

struct EmittedEquations {
  std::string lambdas;  // kg_eq0 ... kg_eq5, to be placed after the geometry's temporaries
  std::string call;     // the solver's argument that hands them over
};

// `lower` turns a ring polynomial of the arm (parameters, constant angles) into a value of the
// function's own builder; the lambdas capture those values by reference.
EmittedEquations general_6r_equations(const Ring& ring, const IkGeometry& g,
                                      const std::function<CodeValue(const ex&)>& lower);

}  // namespace kinegen::emitters
