// What to change in one arm's description when its analysis hit a limit (--max-seconds,
// --max-terms): read off the model's constants.
#pragma once

#include <string>

#include "model/arm_model.hpp"

namespace kinegen {

// Only what applies to the spec: numeric values where it names length parameters, right angles
// where it has other constant angles, fewer task rows where it has more than three (or more than
// its joints); and always "or raise the limit".
std::string budget_advice(const ArmModel& spec);

}  // namespace kinegen
