#include "symbolic/second_order.hpp"

#include "symbolic/dual_algebra.hpp"

namespace kinegen {

SymMatrix base_jacobian_dot(const Ring& ring, const Chain& chain) {
  RingAlgebra alg{ring};
  std::vector<ex> rates;
  for (const JointVariable& v : ring.joints()) rates.push_back(v.qd);
  DualAlgebra<RingAlgebra> dual{alg, rates};
  const auto poses = chain_poses(dual, chain);
  const auto cols = jacobian_columns(dual, chain, poses, chain.tool_pose());
  SymMatrix out(6, std::vector<ex>(cols.size(), 0));
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r) out[r][j] = ring.reduce(cols[j][r].d);
  return out;
}

}  // namespace kinegen
