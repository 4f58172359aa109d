// The 3x3 block determinants of a 6x6 J (the paper's det J11 and det J22), and the spherical-wrist
// decoupling: about the wrist centre J is block lower triangular, so det J = det J11 * det J22
// (arm singularities times wrist singularities).
#pragma once

#include <optional>

#include "analysis/singular_conditions.hpp"
#include "symbolic/kinematics.hpp"

namespace kinegen {

struct BlockAnalysis {
  bool spherical_wrist = false;
  std::string wrist_reason;            // why it is, or is not, spherical
  int frame = 0, point = 0;            // pose indices the blocks are taken in
  RingFactorization det_J11, det_J22;  // linear rows x joints 1-3; angular rows x joints 4-6
  std::vector<SingularCondition> J11_conditions, J22_conditions;
  bool product_equals_det = false;  // det J11 * det J22 == det J in normal form
};

// For 6-joint arms with all six task rows; nullopt otherwise.
std::optional<BlockAnalysis> analyze_blocks(Ring& ring, const Chain& chain, const ex& det,
                                            const DeterminantFrame& det_frame,
                                            const JointRoles& roles, const JointBox& box = {});

}  // namespace kinegen
