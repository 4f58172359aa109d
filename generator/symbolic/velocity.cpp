#include "symbolic/velocity.hpp"

namespace kinegen {

VelocityPropagation propagate_velocities(const Ring& ring, const Chain& chain) {
  RingAlgebra alg{ring};
  const auto prop = propagate_chain_velocities(alg, chain);
  VelocityPropagation out;
  for (size_t i = 0; i < prop.omega.size(); ++i) out.links.push_back({prop.omega[i], prop.v[i]});
  out.tool_twist = prop.tool_twist;
  return out;
}

}  // namespace kinegen
