// Joint limits as boxes of numbers, for drawing configurations inside them.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace kinegen {

// One entry per joint (radians or metres), nullopt where a joint has no limits; empty where no
// joint has limits. Samples of singular sets and random configurations are drawn inside them.
using JointBox = std::vector<std::optional<std::pair<double, double>>>;

}  // namespace kinegen
