// An independent reading of a URDF chain for the tests: urdfdom parses the file (its own number
// reading, its own rpy -> quaternion), and a KDL chain is built from that model the way
// kdl_parser does (joint axis in the parent frame: origin.M * axis). Nothing here shares code
// with kinegen's importer. Mimic joints are KDL coordinates of their own, driven by the test.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarrayvel.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kinegen::test {

struct KdlArm {
  KDL::Chain chain;
  // Per KDL coordinate: the kinegen joint it follows, multiplier, offset (coordinates: 1, 0).
  struct Drive {
    int joint;
    double multiplier, offset;
  };
  std::vector<Drive> drive;
  int dof = 0;

  static KDL::Frame frame_of(const ::urdf::Pose& p) {
    return KDL::Frame(
        KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
        KDL::Vector(p.position.x, p.position.y, p.position.z));
  }

  KdlArm(const std::string& path, const std::string& base, const std::string& tip) {
    const auto model = ::urdf::parseURDFFile(path);
    if (!model) throw std::runtime_error("urdfdom could not read " + path);
    auto up = [&](const std::string& from) {
      std::vector<::urdf::LinkConstSharedPtr> p{model->getLink(from)};
      if (!p.back()) throw std::runtime_error("no link " + from);
      while (p.back()->getParent()) p.push_back(p.back()->getParent());
      return p;
    };
    const auto from_base = up(base), from_tip = up(tip);
    size_t k = 0, t = 0;
    for (; k < from_base.size(); ++k) {
      for (t = 0; t < from_tip.size() && from_tip[t] != from_base[k]; ++t) {
      }
      if (t < from_tip.size()) break;
    }
    // The base in the common ancestor's frame: the climbed (fixed) joints' origins.
    KDL::Frame base_in_common = KDL::Frame::Identity();
    for (size_t i = 0; i < k; ++i)
      base_in_common =
          frame_of(from_base[i]->parent_joint->parent_to_joint_origin_transform) * base_in_common;
    chain.addSegment(KDL::Segment("climb", KDL::Joint(KDL::Joint::None), base_in_common.Inverse()));
    std::vector<::urdf::JointConstSharedPtr> down;
    for (size_t i = 0; i < t; ++i) down.insert(down.begin(), from_tip[i]->parent_joint);
    std::map<std::string, int> index;  // the coordinates, in chain order
    for (const auto& j : down)
      if (j->type != ::urdf::Joint::FIXED && !j->mimic) index[j->name] = dof++;
    for (const auto& j : down) {
      const KDL::Frame f = frame_of(j->parent_to_joint_origin_transform);
      KDL::Vector axis(j->axis.x, j->axis.y, j->axis.z);
      axis.Normalize();
      if (j->type == ::urdf::Joint::FIXED) {
        chain.addSegment(KDL::Segment(j->child_link_name, KDL::Joint(KDL::Joint::None), f));
        continue;
      }
      const bool prismatic = j->type == ::urdf::Joint::PRISMATIC;
      chain.addSegment(
          KDL::Segment(j->child_link_name,
                       KDL::Joint(j->name, f.p, f.M * axis,
                                  prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis),
                       f));
      if (j->mimic)
        drive.push_back({index.at(j->mimic->joint_name), j->mimic->multiplier, j->mimic->offset});
      else
        drive.push_back({index.at(j->name), 1.0, 0.0});
    }
  }

  KDL::JntArray kdl_q(const std::vector<double>& q) const {
    KDL::JntArray a(static_cast<unsigned>(drive.size()));
    for (size_t i = 0; i < drive.size(); ++i)
      a(static_cast<unsigned>(i)) = drive[i].multiplier * q[drive[i].joint] + drive[i].offset;
    return a;
  }

  KDL::Frame forward(const std::vector<double>& q) const {
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::Frame f;
    fk.JntToCart(kdl_q(q), f);
    return f;
  }

  // 6 x dof, rows vx vy vz wx wy wz: base frame, tip origin (KDL's reference point).
  std::vector<std::vector<double>> jacobian(const std::vector<double>& q) const {
    KDL::ChainJntToJacSolver js(chain);
    KDL::Jacobian J(static_cast<unsigned>(drive.size()));
    js.JntToJac(kdl_q(q), J);
    std::vector<std::vector<double>> out(6, std::vector<double>(dof, 0.0));
    for (size_t i = 0; i < drive.size(); ++i)
      for (int r = 0; r < 6; ++r)
        out[r][drive[i].joint] += drive[i].multiplier * J(r, static_cast<unsigned>(i));
    return out;
  }

  // J-dot at q moving at qd (KDL's ChainJntToJacDotSolver, hybrid: as jacobian()), 6 x dof, and
  // J-dot * qd from KDL's own twist form. A mimic coordinate moves at multiplier * qd.
  std::pair<std::vector<std::vector<double>>, KDL::Twist> jacobian_dot(
      const std::vector<double>& q, const std::vector<double>& qd) const {
    KDL::ChainJntToJacDotSolver solver(chain);
    solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
    KDL::JntArrayVel v(static_cast<unsigned>(drive.size()));
    v.q = kdl_q(q);
    for (size_t i = 0; i < drive.size(); ++i)
      v.qdot(static_cast<unsigned>(i)) = drive[i].multiplier * qd[drive[i].joint];
    KDL::Jacobian Jd(static_cast<unsigned>(drive.size()));
    KDL::Twist t;
    if (solver.JntToJacDot(v, Jd) < 0 || solver.JntToJacDot(v, t) < 0)
      throw std::runtime_error("KDL's J-dot solver failed");
    std::vector<std::vector<double>> out(6, std::vector<double>(dof, 0.0));
    for (size_t i = 0; i < drive.size(); ++i)
      for (int r = 0; r < 6; ++r)
        out[r][drive[i].joint] += drive[i].multiplier * Jd(r, static_cast<unsigned>(i));
    return {out, t};
  }
};

}  // namespace kinegen::test
