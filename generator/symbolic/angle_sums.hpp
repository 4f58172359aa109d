// Readable printing: rewrite products of consecutive joints' c/s into angle sums (c2c3 - s2s3 ->
// c23, up to s234 and beyond) wherever that makes the expression shorter. The paper's notation.
#pragma once

#include "symbolic/ring.hpp"

namespace kinegen {

// Returns an expression equal to e (on the unit circles) in which angle-sum symbols replace
// joint symbols where that has fewer terms. For printing only.
ex rewrite_angle_sums(Ring& ring, const ex& e);

}  // namespace kinegen
