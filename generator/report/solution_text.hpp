// The sentences that state a solution set ("q5 in {0, pi}", "never, unless a2 = 0"), in text,
// plain and LaTeX notation: shared by every printer, and by the rank-drop rows and plots.
#pragma once

#include <string>
#include <vector>

#include "analysis/rank_analysis.hpp"
#include "analysis/singular_conditions.hpp"

namespace kinegen {

// name: where not empty, the factor is referred to by it in the text form ("... : F2 = 0")
// instead of being written out (the text report names long factors).
Statement solution_statement(const Ring& ring, const SolutionSet& s, const std::string& name = "");

// The conditions of a rank-drop row, all of which hold: its common factor's solution set, stated
// here, or the joint values the analysis wrote.
std::vector<Statement> drop_conditions(const Ring& ring, const RankDrop& d);

}  // namespace kinegen
