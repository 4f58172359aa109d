// The DH front end's last step: a parsed spec lowered into the neutral arm model.
#pragma once

#include "model/arm_model.hpp"
#include "spec/robot_spec.hpp"

namespace kinegen {

// Standard DH joint i: Rz(theta) Tz(d) Tx(a) Rx(alpha); modified (Craig): Rx(alpha) Tx(a) Rz(theta)
// Tz(d); the joint's variable adds to theta (revolute) or d (prismatic). The spec's base frame
// comes first, its tool frame last.
ArmModel dh_arm_model(const RobotSpec& spec);

}  // namespace kinegen
