#include "analysis/block_decoupling.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <set>

#include "symbolic/determinant.hpp"
#include "symbolic/factorization.hpp"
#include "symbolic/numeric_jacobian.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

struct Line {
  Eigen::Vector3d z, o;
};

double distance_to(const Line& l, const Eigen::Vector3d& p) { return l.z.cross(p - l.o).norm(); }

// The point nearest to both lines (least squares).
std::optional<Eigen::Vector3d> meet(const Line& a, const Line& b) {
  Eigen::Matrix<double, 3, 2> A;
  A << a.z, -b.z;
  if (a.z.cross(b.z).norm() < 1e-9) return std::nullopt;  // parallel
  Eigen::Vector2d st = A.colPivHouseholderQr().solve(b.o - a.o);
  return a.o + st[0] * a.z;
}

SymMatrix block(const SymMatrix& J, int r0, int c0) {
  SymMatrix b(3, std::vector<ex>(3));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) b[r][c] = J[r0 + r][c0 + c];
  return b;
}

}  // namespace

std::optional<BlockAnalysis> analyze_blocks(Ring& ring, const Chain& chain, const ex& det,
                                            const DeterminantFrame& det_frame,
                                            const JointRoles& roles, const JointBox& box) {
  const int n = static_cast<int>(chain.joint_op.size());
  if (n != 6) return std::nullopt;
  BlockAnalysis out;
  auto base = poses_relative_to(ring, chain, 0);
  std::set<int> candidates{0, chain.tool_pose()};
  for (int p : chain.joint_op) candidates.insert(p);
  for (int p : chain.link_end) candidates.insert(p);

  // Spherical: the last three axes (revolute) meet in one point at every configuration sampled,
  // and some frame origin sits there (then that origin is the wrist centre, symbolically).
  bool revolute_wrist = true;
  for (int j = 3; j < 6; ++j) revolute_wrist &= ring.joints()[j].type == JointType::Revolute;
  std::optional<int> wrist_pose;
  if (revolute_wrist) {
    std::mt19937_64 rng(41);
    std::set<int> at_centre = candidates;
    bool meets = true;
    for (int k = 0; k < 3 && meets; ++k) {
      const std::vector<double> q = random_configuration(ring, rng);
      auto eval3 = [&](const std::array<ex, 3>& v) {
        return Eigen::Vector3d(ring.evaluate(v[0], q), ring.evaluate(v[1], q),
                               ring.evaluate(v[2], q));
      };
      std::vector<Line> L;
      for (int j = 3; j < 6; ++j) {
        const Transform& A = base[chain.joint_op[j]];
        const int ax = chain.joint_axis(j);
        L.push_back({eval3({A.R[0][ax], A.R[1][ax], A.R[2][ax]}), eval3(A.p)});
      }
      auto c = meet(L[0], L[1]);
      if (!c) c = meet(L[1], L[2]);
      if (!c) {
        meets = false;
        break;
      }
      for (const auto& l : L) meets &= distance_to(l, *c) < 1e-9;
      for (auto it = at_centre.begin(); it != at_centre.end();)
        it = (eval3(base[*it].p) - *c).norm() < 1e-9 ? std::next(it) : at_centre.erase(it);
    }
    if (meets && !at_centre.empty()) wrist_pose = *at_centre.begin();
    out.wrist_reason =
        meets ? (wrist_pose ? "the axes of joints 4, 5 and 6 meet in one point, the wrist centre"
                            : "the axes of joints 4, 5 and 6 meet in one point, but no frame "
                              "origin is there")
              : "the axes of joints 4, 5 and 6 do not meet in one point";
  } else {
    out.wrist_reason = "joints 4 to 6 are not all revolute";
  }

  // About the wrist centre where there is one (the frame with the fewest terms: a change of frame
  // multiplies each block by a rotation, det 1). Otherwise in the frame and about the point the
  // determinant was computed in: about the tool origin the blocks of a general arm are too large
  // to factor in reasonable time, and they do not multiply to det J anywhere.
  DeterminantFrame chosen = det_frame;
  if (wrist_pose) {
    bool first = true;
    for (int f : candidates) {
      auto rel = poses_relative_to(ring, chain, f);
      SymMatrix J = jacobian_about(ring, chain, rel, *wrist_pose);
      size_t t = term_count(J);
      if (first || t < chosen.terms) chosen = {f, *wrist_pose, t, std::move(J)}, first = false;
    }
  }
  if (wrist_pose) {
    bool upper_right_zero = true;
    for (int r = 0; r < 3; ++r)
      for (int c = 3; c < 6; ++c) upper_right_zero &= chosen.J[r][c].is_zero();
    out.spherical_wrist = upper_right_zero;
    if (!upper_right_zero) out.wrist_reason += " (but J's upper-right block is not zero there)";
  }
  out.frame = chosen.frame;
  out.point = chosen.point;
  const ex d11 = determinant(ring, block(chosen.J, 0, 0));
  const ex d22 = determinant(ring, block(chosen.J, 3, 3));
  out.det_J11 = factor_in_ring(ring, d11);
  out.det_J22 = factor_in_ring(ring, d22);
  out.product_equals_det = ring.reduce(d11 * d22 - det).is_zero();
  uint64_t seed = 300;
  for (const auto& f : out.det_J11.factors)
    out.J11_conditions.push_back(describe_factor(ring, f, roles, seed++, box));
  for (const auto& f : out.det_J22.factors)
    out.J22_conditions.push_back(describe_factor(ring, f, roles, seed++, box));
  return out;
}

}  // namespace kinegen
