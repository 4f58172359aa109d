// What to change in one spec when its analysis hit a limit (--max-seconds, --max-terms). The
// only part of the budget that reads the spec's DH fields: kept apart so that it alone changes
// when the analysis takes an arm model instead of a RobotSpec.
#pragma once

#include <string>

#include "spec/robot_spec.hpp"

namespace kinegen {

// Only what applies to the spec: numeric values where it names length parameters, right angles
// where it has other constant angles, fewer task rows where it has more than three (or more than
// its joints); and always "or raise the limit".
std::string budget_advice(const RobotSpec& spec);

}  // namespace kinegen
