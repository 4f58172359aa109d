#include "ik/planar_family.hpp"

#include <algorithm>

#include "ik/ik_geometry.hpp"

namespace kinegen {

using namespace GiNaC;

namespace {

// Four joints on vx vy vz and one angular row w_k: with every revolute axis parallel to base k
// the turn about k is the sum of the revolute angles, read exactly from a level tool column, and
// w_k is its rate. A revolute axis off k at q = 0 tilts the tool's columns, and the heading of a
// column c then turns at w_k - c_k (w . c - w_k c_k) / |c - c_k e_k|^2, which is w_k only while
// c is level or w is perpendicular to its level part; no closed form on those rows is derived for
// such arms. (A column kept level by horizontal axes, as on a palletizer's, does turn at w_k, but
// then joints 2-4 move the point in one vertical plane and the four rows are singular everywhere.)
// Empty where that is not the case.
std::string tilted_yaw_reason(const Ring& ring, const Chain& chain, const ArmModel& model) {
  std::vector<int> task = model.task_rows;
  std::sort(task.begin(), task.end());
  if (model.dof() != 4 || task.size() != 4 || task[0] != 0 || task[1] != 1 || task[2] != 2 ||
      task[3] < 3)
    return {};
  const int k = task[3] - 3;
  const IkGeometry geo = zero_configuration(ring, chain);
  const Geo g(ring);
  Vec e{ex(0), ex(0), ex(0)};
  e[k] = 1;
  for (int j = 0; j < 4; ++j) {
    if (chain.prismatic(j) || g.parallel(geo.axis[j], e)) continue;
    const char* axis = k == 0 ? "x" : (k == 1 ? "y" : "z");
    return std::string("four joints on vx vy vz w") + axis +
           ": a closed form is derived where every revolute axis is parallel to base " + axis +
           " (the turn about it is then the sum of the revolute angles and w" + axis +
           " its rate); the axis of joint " + std::to_string(j + 1) +
           " is not, so the tool's columns tilt and the heading of a column c turns at w" + axis +
           " - c_" + axis + " (w . c - w" + axis + " c_" + axis + ") / (|c|^2 - c_" + axis +
           "^2), which is w" + axis + " only while c_" + axis +
           " = 0 or w is perpendicular to its level part; no closed form on these rows";
  }
  return {};
}

// Three revolute axes parallel to one base axis k and at most one prismatic joint along it, on
// the task rows that motion controls: v_i, v_j (i, j != k), w_k, and v_k with the prismatic joint.

}  // namespace

IkMethod derive_planar(const Ring& ring, const Chain& chain, const ArmModel& model) {
  IkMethod m;
  const int n = model.dof();
  const std::string counts = " (this arm has " + std::to_string(n) + " joints and " +
                             std::to_string(model.task_rows.size()) + " task rows)";
  m.reason =
      "closed forms are derived for six joints on all six task rows, or for a planar arm: three "
      "revolute axes parallel to a base axis, at most one prismatic joint along it, on the task "
      "rows of that motion" +
      counts;
  if (static_cast<int>(model.task_rows.size()) != n || n < 3 || n > 4) return m;
  if (const std::string tilted = tilted_yaw_reason(ring, chain, model); !tilted.empty()) {
    m.reason = tilted;
    return m;
  }
  int revolute = 0;
  for (int j = 0; j < n; ++j) {
    if (!chain.prismatic(j)) {
      ++revolute;
    } else {
      m.prismatic_joint = j;
    }
  }
  if (revolute != 3) return m;
  m.geometry = zero_configuration(ring, chain);
  const auto& h = m.geometry.axis;
  const auto& o = m.geometry.point;
  const Geo g(ring);
  int k = -1;
  for (int c = 0; c < 3; ++c) {
    Vec e{ex(0), ex(0), ex(0)};
    e[c] = 1;
    if (g.parallel(h[0], e)) k = c;
  }
  if (k < 0) return m;
  // The prismatic joint may slide at an angle to k: the turns keep its rise along k, which the
  // height then fixes (level, it would leave v_k to no joint).
  for (int j = 1; j < n; ++j)
    if (j != m.prismatic_joint && !g.parallel(h[j], h[0])) return m;
  if (m.prismatic_joint >= 0) {
    if (g.zero(h[m.prismatic_joint][k])) return m;
    m.prismatic_inclined = !g.parallel(h[m.prismatic_joint], h[0]);
  }
  std::vector<int> rows{(k + 1) % 3, (k + 2) % 3, 3 + k};
  if (m.prismatic_joint >= 0) rows.push_back(k);
  std::vector<int> task = model.task_rows;
  std::sort(task.begin(), task.end());
  std::sort(rows.begin(), rows.end());
  if (task != rows) return m;
  std::vector<int> rev;
  for (int j = 0; j < n; ++j)
    if (j != m.prismatic_joint) rev.push_back(j);
  if (g.parallel(g.sub(o[rev[1]], o[rev[0]]), h[0]) ||
      g.parallel(g.sub(o[rev[2]], o[rev[1]]), h[0])) {
    m.reason = "a planar arm, but two of its revolute axes coincide";
    return m;
  }
  for (int c = 0; c < 3 && m.angle_column < 0; ++c) {
    const Vec col{m.geometry.home.R[0][c], m.geometry.home.R[1][c], m.geometry.home.R[2][c]};
    if (!g.parallel(col, h[0])) m.angle_column = c;
  }
  m.reason.clear();
  m.family = IkMethod::Family::Planar;
  m.plane_axis = k;
  m.max_solutions = 2;
  const char* axis = k == 0 ? "x" : (k == 1 ? "y" : "z");
  m.method = std::string("planar arm (three revolute axes parallel to ") + axis +
             (m.prismatic_inclined     ? ", a prismatic joint at an angle to it"
              : m.prismatic_joint >= 0 ? ", a prismatic joint along it"
                                       : "") +
             "): the angle about " + axis +
             " fixes the sum of the joint angles, the point where "
             "the last revolute axis meets the plane a planar 2R (subproblem 3, then 1)" +
             (m.prismatic_inclined     ? "; the prismatic joint from the height first, its slide "
                                         "moving the later axes"
              : m.prismatic_joint >= 0 ? "; the prismatic joint from the height"
                                       : "");
  return m;
}

}  // namespace kinegen
