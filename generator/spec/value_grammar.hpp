// The spec's value grammar: lengths (exact decimals in metres, or a signed parameter name) and
// angles (radians, 90deg, pi/2, k*pi/m, or a signed parameter name), read from bare text, so that
// a spec's fields and the command line (plot --fix, --x-range) accept the same values.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "spec/robot_spec.hpp"

namespace kinegen {

// A value that is not in the grammar. The message starts with the field's name and says what
// would be valid; generic() is true when it says no more than that (no specific reason such as a
// unit kinegen does not know), so that a caller may word it for its own context.
class ValueError : public std::runtime_error {
 public:
  explicit ValueError(const std::string& message, bool generic = false)
      : std::runtime_error(message), generic_(generic) {}
  bool generic() const { return generic_; }

 private:
  bool generic_;
};

// What a value may refer to, and where the reader reports what it saw.
struct ValueScope {
  const std::vector<ParameterSpec>* parameters = nullptr;  // names a value may use; none if null
  std::set<std::string>* used = nullptr;                   // each parameter used is added here
  std::vector<std::string>* warnings = nullptr;            // "warning: FIELD ..." (no position)
  // Called with the text before it is taken as a parameter name (it throws ValueError to reject
  // it): the spec front end turns a joint variable in a constant into a message about that.
  std::function<void(const std::string& raw)> check_not_variable;
};

// What a length and an angle may be, for messages ("FIELD must be ...").
inline constexpr const char* kLengthValid =
    "a number in metres or a parameter name such as 'a2' or '-a2'";
inline constexpr const char* kAngleValid =
    "an angle (a number in radians, '90deg', 'pi/2', 'pi') or a parameter";

// An exact decimal with the grammar's limits, or nullopt when s is not written as a number;
// throws ValueError when it is a number out of bounds (digits, magnitude, not finite).
std::optional<GiNaC::numeric> checked_number(const std::string& s, const std::string& field);

// A length; the text is trimmed. Throws ValueError.
LengthValue read_length(const std::string& text, const std::string& field, ValueScope& scope);

// An angle; the text is trimmed. reduce: to (-pi, pi] (DH and frame angles, with a warning for
// multiples of pi that are not multiples of 15deg); joint limits keep the angle as written
// (-170deg..170deg and 0..340deg are different ranges). Throws ValueError.
AngleValue read_angle(const std::string& text, const std::string& field, ValueScope& scope,
                      bool reduce);

// The values in metres and radians, parameters replaced by their values.
double metres(const LengthValue& v, const std::vector<ParameterSpec>& parameters);
double radians(const AngleValue& v, const std::vector<ParameterSpec>& parameters);

// A joint position on the command line: an angle (revolute, radians) or a length (prismatic,
// metres) in the spec's grammar, the named `parameters` allowed. Throws ValueError naming
// `field`; warnings (an angle of more than a turn in radians) go to *warnings.
double read_joint_value(const std::string& text, JointType type,
                        const std::vector<ParameterSpec>& parameters, const std::string& field,
                        std::vector<std::string>* warnings);

}  // namespace kinegen
