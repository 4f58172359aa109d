// The singular curves of a view.
#pragma once

#include <functional>
#include <vector>

#include "plot/measures.hpp"
#include "plot/plot.hpp"

namespace kinegen::plot {

// Square, generically full-rank J: the zero sets of the factors of det J that depend on the
// plotted joints (straight lines where the analysis solved the factor for one joint; marching
// squares, refined to the root on every grid edge, elsewhere).
std::vector<Curve> factor_curves(Analysis& a, ViewEvaluator& ev);

// det J identically zero, or J not square: where the rank drops below the generic rank r. Every
// r x r minor vanishes there, so the curves are among the factors of one minor (the smallest
// nonzero one, with the fixed joints substituted exactly); a factor is kept where sigma_r is
// numerically zero at points on its zero set.
std::vector<Curve> rank_drop_curves(Analysis& a, ViewEvaluator& ev, const ViewJacobian& J,
                                    int rank);

}  // namespace kinegen::plot
