// From factors of det J to solution sets and classes a robotics engineer reads.
#pragma once

#include <string>
#include <vector>

#include "symbolic/factorization.hpp"
#include "symbolic/ring.hpp"

namespace kinegen {

struct Statement {  // one statement in each output notation
  std::string text, plain, latex;
};

struct SolutionSet {
  enum class Kind { Never, JointValues, Implicit, Always } kind = Kind::Never;
  int joint = -1;              // JointValues: which joint
  std::vector<double> values;  // JointValues: the joint's values at the default parameters
  Statement statement;         // "q5 in {0, pi}", "never, unless a2 = 0", "implicit surface"
};

struct SingularCondition {
  RingFactor factor;
  ex display;              // factor with angle sums, for printing (equal to factor.expr)
  std::string cls;         // constant | parameter | wrist | elbow | shoulder | other
  std::string class_rule;  // the rule that gave the class, in words
  SolutionSet solution;
  std::vector<double> sample;  // a singular configuration (empty where there is none)
};

// Joint roles used by the classification, stated in the output.
struct JointRoles {
  std::vector<int> wrist;  // last three joints of arms with six or more joints
  std::string describe(const Ring& ring) const;
};
JointRoles joint_roles(const Ring& ring);

SingularCondition describe_factor(Ring& ring, const RingFactor& f, const JointRoles& roles,
                                  uint64_t seed);

}  // namespace kinegen
