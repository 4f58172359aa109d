#include "symbolic/derivative.hpp"

#include <stdexcept>

namespace kinegen {

ex joint_derivative(const Ring& ring, const ex& e, int joint) {
  for (const TrigPair& t : ring.trig_pairs())
    if (!t.sum_of.empty() && (e.has(t.c) || e.has(t.s)))
      throw std::logic_error("joint_derivative: an angle-sum symbol (printing only) in the input");
  const JointVariable& v = ring.joints().at(static_cast<std::size_t>(joint));
  const ex d =
      v.type == JointType::Revolute ? e.diff(v.c) * (-v.s) + e.diff(v.s) * v.c : e.diff(v.q);
  return ring.reduce(d);
}

}  // namespace kinegen
