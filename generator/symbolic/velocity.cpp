#include "symbolic/velocity.hpp"

namespace kinegen {

using Kind = ElementaryTransform::Kind;

namespace {

using Vec = std::array<ex, 3>;

Vec cross(const Ring& ring, const Vec& a, const Vec& b) {
  return {ring.reduce(a[1] * b[2] - a[2] * b[1]), ring.reduce(a[2] * b[0] - a[0] * b[2]),
          ring.reduce(a[0] * b[1] - a[1] * b[0])};
}

// R^T x for R = Rot_axis(c, s): the same vector in the rotated frame.
Vec rotate_into(const Ring& ring, const Vec& x, Kind k, const ex& c, const ex& s) {
  if (k == Kind::Rz)
    return {ring.reduce(c * x[0] + s * x[1]), ring.reduce(-s * x[0] + c * x[1]), x[2]};
  return {x[0], ring.reduce(c * x[1] + s * x[2]), ring.reduce(-s * x[1] + c * x[2])};  // Rx
}

}  // namespace

VelocityPropagation propagate_velocities(const Ring& ring, const Chain& chain) {
  VelocityPropagation out;
  Vec w{0, 0, 0}, v{0, 0, 0};
  size_t link = 0;
  for (size_t m = 0; m < chain.ops.size(); ++m) {
    const ElementaryTransform& e = chain.ops[m];
    const ex rate = e.joint >= 0 ? ex(ring.joints()[e.joint].qd) : ex(0);
    if (e.kind == Kind::Rz || e.kind == Kind::Rx) {
      // omega_{i+1} = R^T (omega_i + qd z): a revolute joint turns about the current z axis.
      Vec w_in = w;
      w_in[2] = ring.reduce(w_in[2] + rate);
      w = rotate_into(ring, w_in, e.kind, e.c, e.s);
      v = rotate_into(ring, v, e.kind, e.c, e.s);
    } else {
      // v_{i+1} = v_i + omega_i x p (+ qd z for a prismatic joint), p the translation.
      Vec p{0, 0, 0};
      p[e.kind == Kind::Tx ? 0 : 2] = e.length;
      Vec wp = cross(ring, w, p);
      for (int k = 0; k < 3; ++k) v[k] = ring.reduce(v[k] + wp[k]);
      if (e.kind == Kind::Tz) v[2] = ring.reduce(v[2] + rate);
    }
    if (link < chain.link_end.size() && static_cast<int>(m + 1) == chain.link_end[link]) {
      out.links.push_back({w, v});
      ++link;
    }
  }
  // Back to the base frame with R_0^n.
  const Transform T = link_frames(ring, chain).back();
  for (int r = 0; r < 3; ++r) {
    ex vr = 0, wr = 0;
    for (int k = 0; k < 3; ++k) {
      vr += T.R[r][k] * v[k];
      wr += T.R[r][k] * w[k];
    }
    out.tool_twist[r] = ring.reduce(vr);
    out.tool_twist[3 + r] = ring.reduce(wr);
  }
  return out;
}

}  // namespace kinegen
