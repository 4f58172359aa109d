// The numeric reference kinematics, computed straight from a DH table or a chain of elementary
// steps (chain_table.hpp). It is deliberately naive
// (one 4x4 product per elementary motion, no simplification, no caching) because its only job is
// to be obviously right: generated code is judged against it.
//
// Including this header also gives the measures, sampling and finite-difference helpers.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/runtime/chain_table.hpp"
#include "kinegen/runtime/dh_table.hpp"
#include "kinegen/runtime/finite_difference.hpp"
#include "kinegen/runtime/measures.hpp"
#include "kinegen/runtime/sampling.hpp"

namespace kinegen::runtime {

namespace detail {

inline Eigen::Matrix4d rot_x(double angle) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const double c = std::cos(angle), s = std::sin(angle);
  t(1, 1) = c;
  t(1, 2) = -s;
  t(2, 1) = s;
  t(2, 2) = c;
  return t;
}

inline Eigen::Matrix4d rot_z(double angle) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const double c = std::cos(angle), s = std::sin(angle);
  t(0, 0) = c;
  t(0, 1) = -s;
  t(1, 0) = s;
  t(1, 1) = c;
  return t;
}

inline Eigen::Matrix4d trans_x(double distance) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 3) = distance;
  return t;
}

inline Eigen::Matrix4d trans_z(double distance) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(2, 3) = distance;
  return t;
}

inline Eigen::Matrix4d rot_y(double angle) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const double c = std::cos(angle), s = std::sin(angle);
  t(0, 0) = c;
  t(0, 2) = s;
  t(2, 0) = -s;
  t(2, 2) = c;
  return t;
}

// {x, y, z, roll, pitch, yaw} as a transform; identity for nullptr.
inline Eigen::Matrix4d xyz_rpy(const double* f) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  if (f == nullptr) return t;
  t(0, 3) = f[0];
  t(1, 3) = f[1];
  t(2, 3) = f[2];
  return t * rot_z(f[5]) * rot_y(f[4]) * rot_x(f[3]);
}

inline void check_table(const DhTable& table) {
  if (table.dof < 0) throw std::invalid_argument("DhTable: negative dof");
  if (table.dof > 0 && table.rows == nullptr) throw std::invalid_argument("DhTable: rows is null");
}

}  // namespace detail

// T_{i-1}^i of one row at joint value q_i.
inline Eigen::Matrix4d link_transform(Convention convention, const DhRow& row, double q_i) {
  const double theta = row.theta + (row.type == JointType::Revolute ? q_i : 0.0);
  const double d = row.d + (row.type == JointType::Prismatic ? q_i : 0.0);
  if (convention == Convention::Standard) {
    return detail::rot_z(theta) * detail::trans_z(d) * detail::trans_x(row.a) *
           detail::rot_x(row.alpha);
  }
  return detail::rot_x(row.alpha) * detail::trans_x(row.a) * detail::rot_z(theta) *
         detail::trans_z(d);
}

// T_0^i for i = 1..dof (element i-1 is T_0^i), in the world frame (the table's base applied).
inline std::vector<Eigen::Matrix4d> frames(const DhTable& table, const double* q) {
  detail::check_table(table);
  std::vector<Eigen::Matrix4d> result;
  result.reserve(static_cast<std::size_t>(table.dof));
  Eigen::Matrix4d t = detail::xyz_rpy(table.base);
  for (int i = 0; i < table.dof; ++i) {
    t = t * link_transform(table.convention, table.rows[i], q[i]);
    result.push_back(t);
  }
  return result;
}

// The tool pose in the world frame: base * T_0^n * tool (without base and tool, T_0^n: the tool
// frame is frame n; identity for a table without rows).
inline Eigen::Matrix4d forward(const DhTable& table, const double* q) {
  detail::check_table(table);
  Eigen::Matrix4d t = detail::xyz_rpy(table.base);
  for (int i = 0; i < table.dof; ++i) {
    t = t * link_transform(table.convention, table.rows[i], q[i]);
  }
  return t * detail::xyz_rpy(table.tool);
}

// 6 x dof geometric Jacobian in the world frame at the tool point, rows vx vy vz wx wy wz.
// Column i: revolute [z x (p_e - o); z], prismatic [z; 0], with z/o the axis of joint i and a
// point on it: frame i-1 for standard DH, frame i for modified DH. (For modified DH, frame i
// already contains Rz(theta_i) Tz(d_i), but neither moves the z axis as a line.)
inline Eigen::MatrixXd jacobian(const DhTable& table, const double* q) {
  const std::vector<Eigen::Matrix4d> f = frames(table, q);
  const int n = table.dof;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, n);
  if (n == 0) return j;
  const Eigen::Vector3d p_e = (f.back() * detail::xyz_rpy(table.tool)).block<3, 1>(0, 3);
  const Eigen::Matrix4d base = detail::xyz_rpy(table.base);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Eigen::Matrix4d& axis_frame =
        table.convention == Convention::Modified ? f[k] : (k == 0 ? base : f[k - 1]);
    const Eigen::Vector3d z = axis_frame.block<3, 1>(0, 2);
    const Eigen::Vector3d o = axis_frame.block<3, 1>(0, 3);
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    if (table.rows[k].type == JointType::Revolute) {
      j.block<3, 1>(0, col) = z.cross(p_e - o);
      j.block<3, 1>(3, col) = z;
    } else {
      j.block<3, 1>(0, col) = z;
    }
  }
  return j;
}

// --- The chain form: one 4x4 product per step, J from the axis of every step a joint drives. ---

namespace detail {

inline void check_chain(const ChainTable& chain) {
  if (chain.dof < 0 || chain.num_steps < 0)
    throw std::invalid_argument("ChainTable: negative size");
  if (chain.dof > 0 && chain.joint_types == nullptr)
    throw std::invalid_argument("ChainTable: joint_types is null");
  if (chain.num_steps > 0 && chain.steps == nullptr)
    throw std::invalid_argument("ChainTable: steps is null");
  for (int k = 0; k < chain.num_steps; ++k) {
    const ChainStep& s = chain.steps[k];
    if (s.joint < -1 || s.joint >= chain.dof)
      throw std::invalid_argument("ChainTable: step " + std::to_string(k) + " drives no joint");
    const bool rotation =
        s.kind == ChainStepKind::Rx || s.kind == ChainStepKind::Ry || s.kind == ChainStepKind::Rz;
    if (s.joint >= 0 && rotation != (chain.joint_types[s.joint] == JointType::Revolute))
      throw std::invalid_argument("ChainTable: step " + std::to_string(k) +
                                  " moves its joint the other way (revolute: a rotation)");
  }
}

inline Eigen::Matrix4d step_transform(const ChainStep& s, const double* q) {
  const double v = s.value + (s.joint >= 0 ? s.scale * q[s.joint] : 0.0);
  switch (s.kind) {
    case ChainStepKind::Rx:
      return rot_x(v);
    case ChainStepKind::Ry:
      return rot_y(v);
    case ChainStepKind::Rz:
      return rot_z(v);
    case ChainStepKind::Tx:
      return trans_x(v);
    case ChainStepKind::Ty: {
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      t(1, 3) = v;
      return t;
    }
    case ChainStepKind::Tz:
      return trans_z(v);
  }
  throw std::invalid_argument("ChainTable: unknown step kind");
}

// The pose before each step, then the tool pose (num_steps + 1 matrices).
inline std::vector<Eigen::Matrix4d> step_poses(const ChainTable& chain, const double* q) {
  check_chain(chain);
  std::vector<Eigen::Matrix4d> poses{Eigen::Matrix4d::Identity()};
  poses.reserve(static_cast<std::size_t>(chain.num_steps) + 1);
  for (int k = 0; k < chain.num_steps; ++k)
    poses.push_back(poses.back() * step_transform(chain.steps[k], q));
  return poses;
}

}  // namespace detail

// Frame i (element i) for i = 1..dof: the link joint i moves, in the world frame.
inline std::vector<Eigen::Matrix4d> frames(const ChainTable& chain, const double* q) {
  if (chain.dof > 0 && chain.link_end == nullptr)
    throw std::invalid_argument("ChainTable: no link_end, so no frames");
  const std::vector<Eigen::Matrix4d> poses = detail::step_poses(chain, q);
  std::vector<Eigen::Matrix4d> result;
  for (int i = 0; i < chain.dof; ++i) {
    if (chain.link_end[i] < 0 || chain.link_end[i] > chain.num_steps)
      throw std::invalid_argument("ChainTable: link_end outside the steps");
    result.push_back(poses[static_cast<std::size_t>(chain.link_end[i])]);
  }
  return result;
}

inline Eigen::Matrix4d forward(const ChainTable& chain, const double* q) {
  return detail::step_poses(chain, q).back();
}

// 6 x dof geometric Jacobian in the world frame at the tool point, rows vx vy vz wx wy wz. A step
// about (along) axis a of its frame through point o, driven by scale * q_j, adds
// scale * [a x (p_e - o); a] (scale * [a; 0]) to column j: a rotation about a frame's own axis
// leaves that axis in place, so the frame before the step serves.
inline Eigen::MatrixXd jacobian(const ChainTable& chain, const double* q) {
  const std::vector<Eigen::Matrix4d> poses = detail::step_poses(chain, q);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, chain.dof);
  const Eigen::Vector3d p_e = poses.back().block<3, 1>(0, 3);
  for (int k = 0; k < chain.num_steps; ++k) {
    const ChainStep& s = chain.steps[k];
    if (s.joint < 0) continue;
    const Eigen::Matrix4d& t = poses[static_cast<std::size_t>(k)];
    const int axis = static_cast<int>(s.kind) % 3;
    const Eigen::Vector3d a = t.block<3, 1>(0, axis);
    const Eigen::Vector3d o = t.block<3, 1>(0, 3);
    if (chain.joint_types[s.joint] == JointType::Revolute) {
      j.block<3, 1>(0, s.joint) += s.scale * a.cross(p_e - o);
      j.block<3, 1>(3, s.joint) += s.scale * a;
    } else {
      j.block<3, 1>(0, s.joint) += s.scale * a;
    }
  }
  return j;
}

// --- Either form. ---

template <class Table>
concept ReferenceTable = std::same_as<Table, DhTable> || std::same_as<Table, ChainTable>;

// The rows of the geometric Jacobian a task controls (0..5 = vx vy vz wx wy wz), in the given
// order; for a square task this is the matrix whose determinant det_jacobian() claims.
template <ReferenceTable Table>
Eigen::MatrixXd task_jacobian(const Table& table, const double* q, const std::vector<int>& rows) {
  const Eigen::MatrixXd full = jacobian(table, q);
  Eigen::MatrixXd task(static_cast<Eigen::Index>(rows.size()), table.dof);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] > 5) {
      throw std::out_of_range("task_jacobian: row index " + std::to_string(rows[k]) +
                              " is not in 0..5");
    }
    task.row(static_cast<Eigen::Index>(k)) = full.row(rows[k]);
  }
  return task;
}

// 3 x dof central differences of the tool position: an independent check of jacobian()'s rows
// 0..2, sharing nothing with it but forward().
template <ReferenceTable Table>
Eigen::MatrixXd finite_difference_linear_jacobian(const Table& table, const double* q, double h) {
  return finite_difference_linear_jacobian([&table](const double* x) { return forward(table, x); },
                                           table.dof, q, h);
}

// 3 x dof angular velocities from central differences of the tool rotation: checks rows 3..5.
template <ReferenceTable Table>
Eigen::MatrixXd finite_difference_angular_jacobian(const Table& table, const double* q, double h) {
  return finite_difference_angular_jacobian([&table](const double* x) { return forward(table, x); },
                                            table.dof, q, h);
}

}  // namespace kinegen::runtime
