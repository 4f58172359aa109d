// The whole symbolic analysis of one robot: a pure function of the spec.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/block_decoupling.hpp"
#include "analysis/progress.hpp"
#include "analysis/rank_analysis.hpp"
#include "analysis/singular_conditions.hpp"
#include "symbolic/budget.hpp"  // AnalysisLimitError
#include "symbolic/determinant.hpp"
#include "symbolic/factorization.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

struct AnalysisOptions {
  bool quiet = false;
  double max_seconds = 0;  // 0: no limit. Past it the analysis stops with AnalysisLimitError.
  long max_terms = 0;  // terms per intermediate expression; 0: kDefaultMaxTerms (never unlimited)
  bool print_timings = false;  // phase timings on stderr
  // Where J is not square or singular everywhere: factor the r x r minors and search where the
  // rank drops further (the costliest phase). Off only for checks that do not look at it.
  bool rank_drop = true;
};

struct Analysis {
  ArmModel model;
  std::unique_ptr<Ring> ring;  // owns the symbols every expression below refers to
  Chain chain;
  std::vector<Transform> frames;  // T_0^i, i = 1..n, base frame
  SymMatrix jacobian;             // 6 x n, base frame, tool origin
  // The task rows of `jacobian`, compiled once for the numeric checks of the reports and plots.
  std::shared_ptr<const NumericJacobian> numeric_task;
  bool square = false;   // task Jacobian square
  int generic_rank = 0;  // of the task Jacobian
  bool identically_singular = false;
  DeterminantFrame det_frame;
  ex det;  // of the task Jacobian, normal form (square only)
  RingFactorization factorization;
  JointRoles roles;
  std::vector<SingularCondition> conditions;  // one per factor, in factorization order
  std::vector<std::string> structure;         // why J is rank-deficient, in words
  std::optional<BlockAnalysis> blocks;        // 6x6 arms: det J11, det J22, spherical wrist
  std::optional<RankAnalysis> rank_drop;      // non-square or identically singular task J
  std::vector<std::pair<std::string, double>> timings;
  std::string pose_name(int pose) const;  // "frame 3", "tool frame", "joint 4 axis frame"
};

Analysis analyze(const ArmModel& spec, const AnalysisOptions& opt = {});

}  // namespace kinegen
