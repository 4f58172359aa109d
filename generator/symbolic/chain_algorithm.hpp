// The kinematics of a chain written once, over any algebra: the symbolic core runs it on ring
// polynomials (kinematics.cpp, velocity.cpp), the emitter on code values (codegen/), so that the
// generated code computes exactly what the analysis derived; and on long doubles over the arm
// model's own ops (numeric_chain.cpp: two models of one arm compared, as kinegen convert does).
// A chain provides `ops` (each with kind, axis(), is_rotation(), joint, scale) and `joint_op`
// (per joint, its first op), and for the velocities `link_end`.
//
// An algebra provides `Value`, zero(), one(), add, sub, mul, neg; cos_of(op), sin_of(op) and
// length_of(op) (the op's constants, a joint's variable folded in); rate(joint) (dq/dt);
// scale_of(op) (d angle/dq or d length/dq: -1 for an axis written negative, a mimic multiplier);
// and finish(v), applied to every value the algorithm keeps (the ring's normal form: one reduction
// per entry instead of one per product; code values need none).
#pragma once

#include <array>
#include <vector>

#include "symbolic/chain.hpp"

namespace kinegen {

// A joint's op with scale 1 (every DH joint): no product with the scale is built.
inline bool is_unit_scale(const ElementaryTransform& e) { return e.scale.is_equal(1); }
inline bool is_unit_scale(const ChainOp& op) { return op.scale == 1; }

// a*b + c*d and a*b - c*d with the right product built first: the emitter's algebra writes a
// term per product, and C++ leaves the order of a call's arguments to the compiler, so without a
// fixed order GCC and clang would emit the same function with its terms numbered differently.
template <class Alg, class V>
V add_products(Alg& alg, const V& a, const V& b, const V& c, const V& d) {
  const V right = alg.mul(c, d);
  const V left = alg.mul(a, b);
  return alg.add(left, right);
}

template <class Alg, class V>
V sub_products(Alg& alg, const V& a, const V& b, const V& c, const V& d) {
  const V right = alg.mul(c, d);
  const V left = alg.mul(a, b);
  return alg.sub(left, right);
}

template <class V>
struct PoseOf {
  std::array<std::array<V, 3>, 3> R;
  std::array<V, 3> p;
};

template <class Alg>
PoseOf<typename Alg::Value> identity_pose(Alg& alg) {
  PoseOf<typename Alg::Value> P;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) P.R[r][c] = r == c ? alg.one() : alg.zero();
    P.p[r] = alg.zero();
  }
  return P;
}

// A * E, or A * E^-1: only the affected columns change. A rotation about axis k turns columns
// i = k+1 and j = k+2 (mod 3); a translation along k moves p by column k.
template <class Alg, class Op>
PoseOf<typename Alg::Value> apply_op(Alg& alg, const PoseOf<typename Alg::Value>& A, const Op& e,
                                     bool inverse = false) {
  using V = typename Alg::Value;
  PoseOf<V> B = A;
  const int k = e.axis();
  if (e.is_rotation()) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    V c = alg.cos_of(e), s = alg.sin_of(e);
    if (inverse) s = alg.neg(s);
    for (int r = 0; r < 3; ++r) {
      B.R[r][i] = alg.finish(add_products(alg, A.R[r][i], c, A.R[r][j], s));
      B.R[r][j] = alg.finish(sub_products(alg, A.R[r][j], c, A.R[r][i], s));
    }
  } else {
    // (T_k(a))^-1 = T_k(-a): both cases are A * T.
    V len = alg.length_of(e);
    if (inverse) len = alg.neg(len);
    for (int r = 0; r < 3; ++r) B.p[r] = alg.finish(alg.add(A.p[r], alg.mul(A.R[r][k], len)));
  }
  return B;
}

// Pose m (after m ops, m = 0..ops.size()) expressed in pose `frame`.
template <class Alg, class ChainT>
std::vector<PoseOf<typename Alg::Value>> chain_poses(Alg& alg, const ChainT& chain, int frame = 0) {
  const int M = static_cast<int>(chain.ops.size());
  std::vector<PoseOf<typename Alg::Value>> rel(M + 1, identity_pose(alg));
  for (int m = frame + 1; m <= M; ++m) rel[m] = apply_op(alg, rel[m - 1], chain.ops[m - 1]);
  for (int m = frame - 1; m >= 0; --m) rel[m] = apply_op(alg, rel[m + 1], chain.ops[m], true);
  return rel;
}

struct NeverStop {
  template <class Column>
  bool operator()(const Column&) const {
    return false;
  }
};

// The geometric Jacobian in the frame of `rel`, about the origin of pose `point`, as 6 columns per
// joint (rows vx vy vz wx wy wz): revolute [z x (r - o); z], prismatic [z; 0], z the joint's axis
// and o the origin of the pose its op starts from. A joint that moves several ops (a mimic joint)
// gets the sum of their columns, each times its op's scale. stop(column) after each op's column
// is added may end the computation early (a search that already knows the result is no better).
template <class Alg, class ChainT, class Stop = NeverStop>
std::vector<std::array<typename Alg::Value, 6>> jacobian_columns(
    Alg& alg, const ChainT& chain, const std::vector<PoseOf<typename Alg::Value>>& rel, int point,
    Stop stop = {}) {
  using V = typename Alg::Value;
  std::vector<std::array<V, 6>> cols(chain.joint_op.size());
  std::vector<bool> started(chain.joint_op.size(), false);
  const auto& r = rel[point].p;
  for (size_t m = 0; m < chain.ops.size(); ++m) {
    const auto& e = chain.ops[m];
    if (e.joint < 0) continue;
    const PoseOf<V>& A = rel[m];
    const int axis = e.axis();
    const V z[3] = {A.R[0][axis], A.R[1][axis], A.R[2][axis]};
    std::array<V, 6> col;
    if (!e.is_rotation()) {
      for (int k = 0; k < 3; ++k) col[k] = z[k], col[3 + k] = alg.zero();
    } else {
      V d[3];
      for (int k = 0; k < 3; ++k) d[k] = alg.finish(alg.sub(r[k], A.p[k]));
      col[0] = alg.finish(sub_products(alg, z[1], d[2], z[2], d[1]));
      col[1] = alg.finish(sub_products(alg, z[2], d[0], z[0], d[2]));
      col[2] = alg.finish(sub_products(alg, z[0], d[1], z[1], d[0]));
      for (int k = 0; k < 3; ++k) col[3 + k] = z[k];
    }
    if (!is_unit_scale(e))
      for (auto& x : col) x = alg.finish(alg.mul(alg.scale_of(e), x));
    auto& out = cols[e.joint];
    if (!started[e.joint])
      out = col;
    else
      for (int k = 0; k < 6; ++k) out[k] = alg.finish(alg.add(out[k], col[k]));
    started[e.joint] = true;
    if (stop(out)) break;
  }
  return cols;
}

// Velocity propagation op by op (the seed paper's section V): angular and linear velocity of each
// frame in its own coordinates, and the tool twist in the world frame.
template <class V>
struct PropagatedVelocities {
  std::vector<std::array<V, 3>> omega, v;  // at each link frame, in its coordinates
  std::array<V, 6> tool_twist;             // vx vy vz wx wy wz, world frame, tool point
};

template <class Alg>
PropagatedVelocities<typename Alg::Value> propagate_chain_velocities(Alg& alg, const Chain& chain) {
  using V = typename Alg::Value;
  PropagatedVelocities<V> out;
  std::array<V, 3> w{alg.zero(), alg.zero(), alg.zero()}, v{alg.zero(), alg.zero(), alg.zero()};
  PoseOf<V> P = identity_pose(alg);
  size_t link = 0;
  for (size_t m = 0; m < chain.ops.size(); ++m) {
    const ElementaryTransform& e = chain.ops[m];
    V rate = e.joint >= 0 ? alg.rate(e.joint) : alg.zero();
    if (e.joint >= 0 && !is_unit_scale(e)) rate = alg.mul(alg.scale_of(e), rate);
    const int k = e.axis(), i = (k + 1) % 3, j = (k + 2) % 3;
    if (e.is_rotation()) {
      // omega' = R^T (omega + qd e_k), v' = R^T v: a revolute joint turns about its axis.
      V c = alg.cos_of(e), s = alg.sin_of(e);
      w[k] = alg.finish(alg.add(w[k], rate));
      for (std::array<V, 3>* x : {&w, &v}) {
        V xi = alg.finish(add_products(alg, c, (*x)[i], s, (*x)[j]));
        V xj = alg.finish(sub_products(alg, c, (*x)[j], s, (*x)[i]));
        (*x)[i] = xi, (*x)[j] = xj;
      }
    } else {
      // v' = v + omega x (len e_k) (+ qd e_k for a prismatic joint).
      V len = alg.length_of(e);
      v[i] = alg.finish(alg.add(v[i], alg.mul(w[j], len)));
      v[j] = alg.finish(alg.sub(v[j], alg.mul(w[i], len)));
      v[k] = alg.finish(alg.add(v[k], rate));
    }
    P = apply_op(alg, P, e);
    if (link < chain.link_end.size() && static_cast<int>(m + 1) == chain.link_end[link]) {
      out.omega.push_back(w);
      out.v.push_back(v);
      ++link;
    }
  }
  // Into the world frame with the tool's rotation.
  for (int r = 0; r < 3; ++r) {
    V vr = alg.zero(), wr = alg.zero();
    for (int c = 0; c < 3; ++c) {
      vr = alg.add(vr, alg.mul(P.R[r][c], v[c]));
      wr = alg.add(wr, alg.mul(P.R[r][c], w[c]));
    }
    out.tool_twist[r] = alg.finish(vr);
    out.tool_twist[3 + r] = alg.finish(wr);
  }
  return out;
}

}  // namespace kinegen
