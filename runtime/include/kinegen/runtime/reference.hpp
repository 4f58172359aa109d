// The numeric reference kinematics, computed straight from a DH table. It is deliberately naive
// (one 4x4 product per elementary motion, no simplification, no caching) because its only job is
// to be obviously right: generated code is judged against it.
//
// Including this header also gives the measures, sampling and finite-difference helpers.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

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

// The rows of the geometric Jacobian a task controls (0..5 = vx vy vz wx wy wz), in the given
// order; for a square task this is the matrix whose determinant det_jacobian() claims.
inline Eigen::MatrixXd task_jacobian(const DhTable& table, const double* q,
                                     const std::vector<int>& rows) {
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
inline Eigen::MatrixXd finite_difference_linear_jacobian(const DhTable& table, const double* q,
                                                         double h) {
  return finite_difference_linear_jacobian([&table](const double* x) { return forward(table, x); },
                                           table.dof, q, h);
}

// 3 x dof angular velocities from central differences of the tool rotation: checks rows 3..5.
inline Eigen::MatrixXd finite_difference_angular_jacobian(const DhTable& table, const double* q,
                                                          double h) {
  return finite_difference_angular_jacobian([&table](const double* x) { return forward(table, x); },
                                            table.dof, q, h);
}

}  // namespace kinegen::runtime
