// From factors of det J to solution sets and classes a robotics engineer reads.
#pragma once

#include <functional>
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
  // The last three joints, where the arm has six or more, they are revolute and no two of their
  // axes are parallel (three parallel axes at the end are a planar sub-arm, not a wrist).
  std::vector<int> wrist;
  std::string no_wrist_reason;  // why `wrist` is empty
  std::string describe(const Ring& ring) const;
};
JointRoles joint_roles(const Ring& ring, const std::function<bool(int, int)>& axes_parallel);

// The class of a singular set that depends on joints `js` (0-based): wrist, shoulder, elbow or
// other, and the rule that gave it, in words. `js` empty: parameter.
struct JointSetClass {
  std::string cls, rule;
};
JointSetClass classify_joint_set(const Ring& ring, const std::vector<int>& js,
                                 const JointRoles& roles);

SingularCondition describe_factor(Ring& ring, const RingFactor& f, const JointRoles& roles,
                                  uint64_t seed);

}  // namespace kinegen
