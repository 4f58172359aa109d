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
    // The frame's columns (next, next but one, axis), or (next but one, next, -axis) for scale
    // -1: right-handed with z along the joint's direction; the axis and point are its z and origin.
    const ex& k = chain.ops[chain.joint_op[j]].scale;
    const bool flip = k.is_equal(-1);
    const int cols[3] = {(axis + (flip ? 2 : 1)) % 3, (axis + (flip ? 1 : 2)) % 3, axis};
    Transform F;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) F.R[r][c] = at0((c == 2 ? k : 1) * A.R[r][cols[c]]);
      F.p[r] = at0(A.p[r]);
    }
    g.axis.push_back({F.R[0][2], F.R[1][2], F.R[2][2]});
    g.point.push_back(F.p);
    g.frame.push_back(F);
  }
  g.home = P.back();
  for (auto& row : g.home.R)
    for (auto& e : row) e = at0(e);
  for (auto& e : g.home.p) e = at0(e);
  return g;
}

}  // namespace kinegen
