// Symbolic forward kinematics and geometric Jacobians, in normal form.
#pragma once

#include <array>
#include <vector>

#include "symbolic/chain.hpp"

namespace kinegen {

struct Transform {
  std::array<std::array<ex, 3>, 3> R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<ex, 3> p{0, 0, 0};
};

// 6 x n, rows vx vy vz wx wy wz; m[row][col].
using SymMatrix = std::vector<std::vector<ex>>;

// Pose after m ops (m = 0..ops.size()) expressed in the pose after `frame` ops.
std::vector<Transform> poses_relative_to(const Ring& ring, const Chain& chain, int frame);

// Geometric Jacobian expressed in `rel`'s frame, about the origin of pose `point`:
// revolute column [z x (r - o); z], prismatic [z; 0].
SymMatrix jacobian_about(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                         int point);

// T_0^i of every link frame (i = 1..n): base frame.
std::vector<Transform> link_frames(const Ring& ring, const Chain& chain);
// The Jacobian a user means: base frame, tool origin.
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
