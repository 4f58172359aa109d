// A KDL::Chain equivalent to a kinegen::runtime::DhTable (standard or modified DH), for peer
// checks and benchmarks against Orocos KDL. Header-only; the including target must add
// ${orocos_kdl_INCLUDE_DIRS} and link ${orocos_kdl_LIBRARIES} (kinegen::runtime does not).
//
// KDL semantics this relies on (read from the KDL headers and sources, and pinned down by tests
// in tests/runtime_reference_test.cpp):
//  - Frame::DH(a, alpha, d, theta) = Rz(theta) Tz(d) Tx(a) Rx(alpha): standard DH, same argument
//    order as DhRow. Frame::DH_Craig1989(a, alpha, d, theta) = Rx(alpha) Tx(a) Rz(theta) Tz(d).
//  - Segment(joint, f_tip).pose(q) = joint.pose(q) * joint.pose(0)^-1 * f_tip: f_tip is the tip
//    at q = 0, and a Joint `offset` is cancelled rather than added, so DH offsets must go into
//    the frame, never into the Joint.
//  - The joint acts at the segment's root, before f_tip. RotZ/TransZ thus move about/along
//    z_{i-1}, exactly standard DH (TransZ: Tz(q) Rz(theta) Tz(d) = Rz(theta) Tz(d + q)). For
//    modified DH the moving axis is z_i, at the segment's tip, so RotZ + DH_Craig1989 would be
//    wrong; a RotAxis/TransAxis joint placed on the tip's z axis (origin f_tip.p, axis
//    f_tip.M * z) is right.
//  - ChainJntToJacSolver: base frame, reference point at the chain tip, rows vel then rot.
//  - The solvers keep a reference to the Chain: it must outlive them.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

#include "kinegen/runtime/dh_table.hpp"

namespace kinegen::runtime {

// {x, y, z, roll, pitch, yaw}: KDL's RPY is the same Rz(yaw) Ry(pitch) Rx(roll).
inline KDL::Frame kdl_frame(const double* f) {
  return KDL::Frame(KDL::Rotation::RPY(f[3], f[4], f[5]), KDL::Vector(f[0], f[1], f[2]));
}

inline KDL::Chain kdl_chain(const DhTable& table) {
  KDL::Chain chain;
  // A fixed segment for each constant frame: KDL's base is the world frame, its tip the tool.
  if (table.base)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), kdl_frame(table.base)));
  for (int i = 0; i < table.dof; ++i) {
    const DhRow& row = table.rows[i];
    const bool revolute = row.type == JointType::Revolute;
    if (table.convention == Convention::Standard) {
      chain.addSegment(KDL::Segment(KDL::Joint(revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ),
                                    KDL::Frame::DH(row.a, row.alpha, row.d, row.theta)));
    } else {
      const KDL::Frame tip = KDL::Frame::DH_Craig1989(row.a, row.alpha, row.d, row.theta);
      chain.addSegment(KDL::Segment(
          KDL::Joint(tip.p, tip.M.UnitZ(), revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis),
          tip));
    }
  }
  if (table.tool)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), kdl_frame(table.tool)));
  return chain;
}

}  // namespace kinegen::runtime
