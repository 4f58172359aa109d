// A numeric chain of elementary motions: the runtime reference's second form, for arms that a DH
// table does not describe as written (URDF arms: origins in any orientation, axes off z, mimic
// joints). Plain data like DhTable, so that a generated *_spec.hpp can define one as
// `inline constexpr`.
#pragma once

#include "kinegen/runtime/dh_table.hpp"

namespace kinegen::runtime {

enum class ChainStepKind { Rx, Ry, Rz, Tx, Ty, Tz };

// A rotation about or a translation along an axis of the current frame, by
// value + scale * q[joint] (rotations: radians, translations: metres); a constant step has
// joint = -1. Several steps may follow one joint (a mimic joint is scale * q_master + offset, an
// axis written negative a scale of -1): that joint's column of J sums their contributions.
struct ChainStep {
  ChainStepKind kind;
  double value;
  int joint = -1;
  double scale = 1.0;
};

// Non-owning, like DhTable: every array must outlive the table. The pose is the product of all
// steps in order (world frame to tool point). `joint_types` holds dof entries; `link_end`, where
// set, holds dof step counts: frame i (the link joint i moves) is the product of the first
// link_end[i] steps.
struct ChainTable {
  int dof;
  const JointType* joint_types;
  int num_steps;
  const ChainStep* steps;
  const int* link_end = nullptr;
};

template <std::size_t N, std::size_t S>
constexpr ChainTable make_chain(const JointType (&joint_types)[N], const ChainStep (&steps)[S],
                                const int (&link_end)[N]) {
  return ChainTable{static_cast<int>(N), joint_types, static_cast<int>(S), steps, link_end};
}

}  // namespace kinegen::runtime
