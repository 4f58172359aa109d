// Symbolic forward kinematics and geometric Jacobians, in normal form.
#pragma once

#include <array>
#include <vector>

#include "symbolic/chain_algorithm.hpp"

namespace kinegen {

using Transform = PoseOf<ex>;

// The ring as an algebra for the chain algorithm: products built as they come, every kept value
// reduced to normal form once.
struct RingAlgebra {
  using Value = ex;
  const Ring& ring;
  ex zero() const { return 0; }
  ex one() const { return 1; }
  ex add(const ex& a, const ex& b) const { return a + b; }
  ex sub(const ex& a, const ex& b) const { return a - b; }
  ex mul(const ex& a, const ex& b) const { return a * b; }
  ex neg(const ex& a) const { return -a; }
  ex finish(const ex& a) const { return ring.reduce(a); }
  ex cos_of(const ElementaryTransform& e) const { return e.c; }
  ex sin_of(const ElementaryTransform& e) const { return e.s; }
  ex length_of(const ElementaryTransform& e) const { return e.length; }
  ex scale_of(const ElementaryTransform& e) const { return e.scale; }
  ex rate(int joint) const { return ring.joints()[joint].qd; }
};

// 6 x n, rows vx vy vz wx wy wz; m[row][col].
using SymMatrix = std::vector<std::vector<ex>>;

// Pose after m ops (m = 0..ops.size()) expressed in the pose after `frame` ops.
std::vector<Transform> poses_relative_to(const Ring& ring, const Chain& chain, int frame);

// Geometric Jacobian expressed in `rel`'s frame, about the origin of pose `point`:
// revolute column [z x (r - o); z], prismatic [z; 0].
SymMatrix jacobian_about(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                         int point);

// T_0^i of every link frame (i = 1..n): world (base) frame.
std::vector<Transform> link_frames(const Ring& ring, const Chain& chain);
// The Jacobian a user means: world (base) frame, tool point.
SymMatrix base_jacobian(const Ring& ring, const Chain& chain);

SymMatrix select_rows(const SymMatrix& m, const std::vector<int>& rows);
size_t term_count(const SymMatrix& m);
size_t term_count(const ex& e);

// The frame and reference point in which J has the fewest terms. det J is invariant under both
// changes for the full 6-row J, so the determinant is computed there.
struct DeterminantFrame {
  int frame = 0, point = 0;  // pose indices
  size_t terms = 0;
  SymMatrix J;  // task rows only
};
DeterminantFrame choose_determinant_frame(const Ring& ring, const Chain& chain,
                                          const std::vector<int>& task_rows);

}  // namespace kinegen
