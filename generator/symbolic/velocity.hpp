// End-effector velocity by propagating angular and linear velocity link by link (the seed paper's
// section V), symbolically: in each link's own frame, as the paper writes them, and the tool twist
// in the base frame. Linear in the joint rates; equal to J * qd (a test checks it exactly).
#pragma once

#include <array>
#include <vector>

#include "symbolic/kinematics.hpp"

namespace kinegen {

struct LinkVelocity {
  std::array<ex, 3> omega, v;  // of frame i's origin, in frame i's coordinates
};

struct VelocityPropagation {
  std::vector<LinkVelocity> links;  // frames 1..n
  std::array<ex, 6> tool_twist;     // world frame, tool point: vx vy vz wx wy wz
};

VelocityPropagation propagate_velocities(const Ring& ring, const Chain& chain);

}  // namespace kinegen
