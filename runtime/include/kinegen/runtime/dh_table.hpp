// A numeric Denavit-Hartenberg table: plain data, so that generated *_spec.hpp headers can define
// one as `inline constexpr` and the reference can read it without any parsing step.
#pragma once

#include <cstddef>

namespace kinegen::runtime {

// Standard DH: link transform T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i moves
// about/along z_{i-1} through o_{i-1}.
// Modified DH (Craig): a row holds a_{i-1}, alpha_{i-1}, theta_i, d_i and
// T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); joint i moves about/along z_i through o_i.
enum class Convention { Standard, Modified };

enum class JointType { Revolute, Prismatic };

// theta (revolute) or d (prismatic) is an offset: the joint variable q_i is added to it, so the
// zero configuration of a row is exactly the geometry written in it.
struct DhRow {
  JointType type;
  double a, alpha, d, theta;
};

// Non-owning so it stays a literal type; `rows` must point at `dof` rows that outlive the table
// (in generated specs both have static storage). `base` and `tool`, where set, are constant
// frames {x, y, z, roll, pitch, yaw} (metres, radians; T = Trans(x, y, z) Rz(yaw) Ry(pitch)
// Rx(roll), URDF's origin): world to frame 0, and frame n to the tool point.
struct DhTable {
  Convention convention;
  int dof;
  const DhRow* rows;
  const double* base = nullptr;
  const double* tool = nullptr;
};

// Saves spelling the row count twice, which is how a table and its rows drift apart.
template <std::size_t N>
constexpr DhTable make_table(Convention convention, const DhRow (&rows)[N]) {
  return DhTable{convention, static_cast<int>(N), rows};
}

}  // namespace kinegen::runtime
