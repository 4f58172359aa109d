#include "ik/ik_geometry.hpp"

namespace kinegen {

using namespace GiNaC;

IkGeometry zero_configuration(const Ring& ring, const Chain& chain) {
  exmap zero;
  for (const auto& j : ring.joints()) {
    if (j.type == JointType::Revolute) {
      zero[j.c] = 1;
      zero[j.s] = 0;
    } else {
      zero[j.q] = 0;
    }
  }
  RingAlgebra alg{ring};
  const auto P = chain_poses(alg, chain);
  auto at0 = [&](const ex& e) { return ring.reduce(e.subs(zero)); };
  IkGeometry g;
  for (size_t j = 0; j < chain.joint_op.size(); ++j) {
    const auto& A = P[chain.joint_op[j]];
    const int axis = chain.joint_axis(static_cast<int>(j));
    // The joint moves by scale * q about (along) the op's axis; a URDF axis written negative has
    // scale -1, so q turns about the opposite direction (derive_ik admits only 1 and -1).
    const ex& k = chain.ops[chain.joint_op[j]].scale;
    g.axis.push_back({at0(k * A.R[0][axis]), at0(k * A.R[1][axis]), at0(k * A.R[2][axis])});
    g.point.push_back({at0(A.p[0]), at0(A.p[1]), at0(A.p[2])});
    // Columns (next, next but one, axis), or (next but one, next, -axis) for scale -1: right-handed
    // with z along the joint's direction.
    const bool flip = k.is_equal(-1);
    const int cols[3] = {(axis + (flip ? 2 : 1)) % 3, (axis + (flip ? 1 : 2)) % 3, axis};
    Transform F;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) F.R[r][c] = at0((c == 2 ? k : 1) * A.R[r][cols[c]]);
      F.p[r] = at0(A.p[r]);
    }
    g.frame.push_back(F);
  }
  g.home = P.back();
  for (auto& row : g.home.R)
    for (auto& e : row) e = at0(e);
  for (auto& e : g.home.p) e = at0(e);
  return g;
}

}  // namespace kinegen
