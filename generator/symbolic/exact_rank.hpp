// Exact ranks over Q at rational points of the ring: every (c, s) pair on the unit circle via
// t = tan(q/2) rational, prismatic variables rational, parameters at their exact defaults.
// A nonzero minor at one rational point proves the generic rank from below; Schwartz-Zippel makes
// agreement at a few random points a proof with probability ~1 from above.
#pragma once

#include <random>

#include "symbolic/kinematics.hpp"

namespace kinegen {

// A random rational point; entries of `fixed` (symbol -> exact value) take precedence.
GiNaC::exmap random_rational_point(const Ring& ring, std::mt19937_64& rng,
                                   const GiNaC::exmap& fixed = {});

struct ExactRank {
  int rank = 0;
  std::vector<int> rows, cols;  // a nonzero rank x rank minor at the point
};
// Over Q(sqrt(2), sqrt(3)), the field the exact constants of the ring live in.
ExactRank exact_rank(const Ring& ring, const SymMatrix& m, const GiNaC::exmap& point);

// Exact values (0, +-1) of c_i, s_i or q_i for the simple joint conditions the rank search uses.
struct JointValue {
  int joint;
  enum class Kind { Zero, Pi, HalfPi, MinusHalfPi, ZeroExtension } kind;
};
GiNaC::exmap substitution(const Ring& ring, const std::vector<JointValue>& values);
// The joint's value for the kind: 0, pi, pi/2, -pi/2 (radians) or 0 (metres).
double joint_value_of(JointValue::Kind k);

}  // namespace kinegen
