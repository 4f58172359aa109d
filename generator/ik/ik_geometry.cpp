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
    g.axis.push_back({at0(A.R[0][axis]), at0(A.R[1][axis]), at0(A.R[2][axis])});
    g.point.push_back({at0(A.p[0]), at0(A.p[1]), at0(A.p[2])});
    Transform F;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) F.R[r][c] = at0(A.R[r][(axis + 1 + c) % 3]);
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
