// From factors of det J to solution sets and classes a robotics engineer reads.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "symbolic/factorization.hpp"
#include "symbolic/joint_box.hpp"
#include "symbolic/ring.hpp"
#include "symbolic/trig_equation.hpp"

namespace kinegen {

struct Statement {  // one statement in each output notation (the rank-drop rows)
  std::string text, plain, latex;
};

// What a factor of det J (or of the minors) says about the arm.
enum class SingularClass {
  Constant,
  Parameter,
  Wrist,
  Elbow,
  Shoulder,
  Other,
  IdenticallySingular
};
// constant | parameter | wrist | elbow | shoulder | other | identically_singular: the words of the
// JSON, the text reports and the generated headers.
std::string to_string(SingularClass c);

// Where a factor vanishes, as expressions: the reports (report/solution_text.hpp) state it.
struct SolutionSet {
  enum class Kind { Never, JointValues, Implicit, Always } kind = Kind::Never;
  enum class Form {
    Identity,    // the factor is 0
    Nonzero,     // a nonzero number
    Parameters,  // link parameters only: never, unless `expr` = 0
    Prismatic,   // linear in prismatic joint `joint`: q = `expr` (0: zero extension)
    Trig,        // A cos q + B sin q + E in revolute joint `joint`: `trig`
    Implicit,    // a surface in `joints`: `expr` = 0
  } form = Form::Nonzero;
  int joint = -1;              // the factor's one joint, where it has one
  std::vector<int> joints;     // the joints the factor involves
  ex expr;                     // Parameters, Implicit: the factor; Prismatic: the joint's value
  TrigSolution trig;           // Trig: the closed form (no real value at the defaults: Never)
  std::vector<double> values;  // JointValues: the joint's values at the default parameters
};

// The spec's joint limits (JointBox: symbolic/joint_box.hpp).
JointBox joint_box(const ArmModel& spec);

// Where a singular set lies with respect to the joint limits. Only a set of exact joint values can
// be proven to miss the limits; for an implicit set the search can only fail to find a point.
enum class LimitsCheck {
  NotLimited,      // no joint the set involves has limits (or there is no set of configurations)
  Inside,          // the set meets the limits: its sample lies inside them
  Outside,         // every value of a joint the set fixes (any turn of it) is outside its limits
  NoSampleInside,  // an implicit set on which the search found no point inside the limits
};
// "outside the joint limits", "no sample found inside the joint limits"; empty for the others.
std::string limits_note(LimitsCheck c);
bool has_limits(const JointBox& box, int joint);
// v itself, or v plus whole turns for a revolute joint, inside the joint's limits; nullopt where
// there is none. A value within 1e-12 of a limit counts as on it (rounding of v), and is moved
// onto it, so that the value returned is never outside.
std::optional<double> value_within_limits(const JointBox& box, JointType type, int joint, double v);

struct SingularCondition {
  RingFactor factor;
  ex display;  // factor with angle sums, for printing (equal to factor.expr)
  SingularClass cls = SingularClass::Constant;
  std::string class_rule;  // the rule that gave the class, in words
  SolutionSet solution;
  // A singular configuration (empty where there is none): inside the joint limits unless `limits`
  // says the set misses them or no point inside was found (then the joints the set involves are
  // not restricted, and the reports do not print it as a sample).
  std::vector<double> sample;
  LimitsCheck limits = LimitsCheck::NotLimited;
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
  SingularClass cls;
  std::string rule;
};
JointSetClass classify_joint_set(const Ring& ring, const std::vector<int>& js,
                                 const JointRoles& roles);

// box: samples inside these limits where the set meets them (empty: no limits).
SingularCondition describe_factor(Ring& ring, const RingFactor& f, const JointRoles& roles,
                                  uint64_t seed, const JointBox& box = {});

}  // namespace kinegen
