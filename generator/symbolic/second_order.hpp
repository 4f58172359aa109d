// Second-order kinematics symbolically: J-dot, the time derivative of the geometric Jacobian along
// the joint rates (the ring's qd symbols), from the one chain algorithm run over dual values
// (dual_algebra.hpp), as the generated jacobian_dot() computes it.
#pragma once

#include "symbolic/kinematics.hpp"

namespace kinegen {

// d/dt of base_jacobian() (world frame, tool point), 6 x n, every entry in normal form.
SymMatrix base_jacobian_dot(const Ring& ring, const Chain& chain);

}  // namespace kinegen
