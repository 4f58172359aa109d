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

// det J identically zero, or J not square: where the rank drops below the generic rank r, from
// the analysis' rank-drop results (no minor is enumerated or factored here): the zero sets of the
// common factors of the r x r minors, and the lines of the joint-value conjunctions whose fixed
// joints hold their values in this view. A view on which the rank is below r everywhere is one
// curve marked `everywhere`. An analysis run without its rank-drop phase
// (AnalysisOptions::rank_drop false) has none of these: no curves.
std::vector<Curve> rank_drop_curves(Analysis& a, ViewEvaluator& ev, int rank);

}  // namespace kinegen::plot
