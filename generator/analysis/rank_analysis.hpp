// Where a Jacobian that is not square, or singular everywhere, loses rank: the common zeros of its
// r x r minors (r the generic rank). Factors shared by every minor give rank-drop surfaces; where
// they share none, conjunctions of simple joint values (q in {0, pi}, q = +-pi/2, zero prismatic
// extension) are searched exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/singular_conditions.hpp"
#include "symbolic/exact_rank.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

struct RankDrop {
  // All hold (each "= 0" in plain form). A common factor's row holds its solution set instead,
  // which the reports state (report/solution_text.hpp: drop_conditions).
  std::vector<Statement> conditions;
  std::optional<SolutionSet> solution;
  std::vector<std::string> plain;  // the formulas that equal zero
  int rank = 0;  // rank on that set: exact (rational point) or numeric (rank_exact false)
  bool rank_exact = true;
  // Common factor solved for one joint: the branches (values of that joint) this row covers, each
  // checked on its own; branches of different rank are separate rows.
  int branch_joint = -1;
  std::vector<double> branch_values;
  std::string source;  // "common factor of the minors" | "joint-value search"
  std::string cls;
  std::vector<double> sample;      // a configuration on the set
  std::vector<JointValue> values;  // joint-value search: the conjunction (one value per joint)
  std::vector<std::vector<JointValue::Kind>>
      value_sets;                                // per conjunction entry: the merged values
  LimitsCheck limits = LimitsCheck::NotLimited;  // where the set lies against the joint limits
};

struct LockedJoint {  // n = 7: the square sub-arm with one joint locked
  int joint = -1;
  RingFactorization det;
  std::vector<SingularCondition> conditions;
};

struct RankAnalysis {
  int rank = 0;
  ExactRank witness;  // rows and columns of a nonzero r x r minor at a rational point
  size_t minors = 0, nonzero_minors = 0;
  std::vector<SingularCondition> common_factors;  // factors every nonzero r x r minor shares
  std::vector<RankDrop> drops;
  std::string search_statement;     // what the joint-value search covers, plainly
  std::vector<LockedJoint> locked;  // n = 7 only
  std::string locked_note;          // n > 7: why no sub-arm's det is listed
  std::vector<std::string> null_motion;
};

// box: samples inside these joint limits where the set meets them (empty: no limits).
RankAnalysis analyze_rank_drop(Ring& ring, const SymMatrix& J, int rank, const JointRoles& roles,
                               const JointBox& box = {});

}  // namespace kinegen
