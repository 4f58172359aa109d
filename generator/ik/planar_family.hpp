// The planar family (fewer joints on as many task rows: SCARA, planar 3R, a slanted slide).
#pragma once

#include "ik/ik_method.hpp"

namespace kinegen {

// Family::Planar where every revolute axis is parallel to one base axis and the task rows are
// what such an arm controls; Family::None with the reason otherwise.
IkMethod derive_planar(const Ring& ring, const Chain& chain, const ArmModel& model);

}  // namespace kinegen
