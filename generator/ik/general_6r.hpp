// The general 6R arm (DESIGN section 10, issue 15): six revolute joints with no closed-form family
// get the elimination of Raghavan and Roth in Manocha and Canny's matrix form, solved at run time
// by kinegen/runtime/ik_general_6r.hpp on the zero-configuration screw geometry.
#pragma once

#include "ik/ik_method.hpp"

namespace kinegen {

// `closed` is derive_ik()'s result without the general path: returned unchanged where it has a
// family; otherwise Family::General6R for six revolute joints on six task rows whose consecutive
// axes never coincide, or Family::None with the reason extended by why the general method does
// not apply and what does (the numeric solver).
IkMethod general_6r(const Ring& ring, const Chain& chain, const ArmModel& model, IkMethod closed);

}  // namespace kinegen
