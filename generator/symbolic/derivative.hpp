// Partial derivatives in the ring, exact: d/dq_j of a polynomial in the joints' (c, s) pairs and
// prismatic variables, by the chain rule (dc_j/dq_j = -s_j, ds_j/dq_j = c_j; a prismatic joint's
// variable is q_j itself). Every joint op carries its joint's own pair (chain.cpp folds a negative
// axis or an offset into it), so this is the derivative along the joint variable the user sets.
#pragma once

#include "symbolic/ring.hpp"

namespace kinegen {

// d e / d q_joint in normal form. `e` must be written in the joints' own symbols (the expanded
// factors, not the printing form with angle sums): a logic_error otherwise.
ex joint_derivative(const Ring& ring, const ex& e, int joint);

}  // namespace kinegen
