#include "ik/ik_method.hpp"

#include <algorithm>

#include "ik/free_joint.hpp"
#include "ik/general_6r.hpp"
#include "ik/ik_geometry.hpp"
#include "ik/planar_family.hpp"

namespace kinegen {

using namespace GiNaC;

const char* to_string(IkMethod::Family f) {
  switch (f) {
    case IkMethod::Family::Planar:
      return "planar";
    case IkMethod::Family::SphericalWrist:
      return "spherical wrist";
    case IkMethod::Family::ParallelAxes:
      return "three parallel axes";
    case IkMethod::Family::General6R:
      return "general 6R";
    case IkMethod::Family::None:
      break;
  }
  return "none";
}

namespace {

// The wrist centre's position problem of joints 1-3 (DESIGN section 10): the rank of the map
// (cos, sin of joint 2) -> the two invariants of joint 1; false where axes 1 and 2 coincide.
bool pieper_position(const Geo& g, const std::vector<Vec>& h, const std::vector<Vec>& o,
                     IkMethod& m) {
  const Vec d = g.sub(o[1], o[0]);
  const Vec g1p = g.sub(h[0], g.scale(h[1], g.dot(h[1], h[0])));
  const Vec g2p = g.sub(d, g.scale(h[1], g.dot(h[1], d)));
  if (!g.zero(g.dot(h[1], g.cross(h[0], d)))) {
    m.position_rank = 2;
  } else if (!g.zero(g1p) || !g.zero(g2p)) {
    m.position_rank = 1;
    m.first_row_zero = g.zero(g1p);
  } else {
    return false;
  }
  return true;
}

// Five revolute joints on five task rows: the six-joint solver on the arm with a virtual sixth
// revolute joint appended (its solutions with the virtual angle 0 are the arm's), where that arm
// is of a family: axes 4 and 5 meeting (the virtual axis through their point: a spherical wrist)
// or joints 2-4 parallel (the virtual axis meeting axis 5: the UR family). inverse() solves
// forward(q) = T on the whole pose, which a five-joint arm reaches on a five-dimensional set.
// The base axis k whose angular task row a five-joint arm leaves out (task rows vx vy vz and the
// other two), where its family has a closed form on those rows; -1 otherwise.
int controlled_axis(const Geo& g, const IkMethod& m, const std::vector<int>& task_rows) {
  std::vector<int> rows = task_rows;
  std::sort(rows.begin(), rows.end());
  if (rows.size() != 5 || rows[0] != 0 || rows[1] != 1 || rows[2] != 2) return -1;
  const int k = rows[3] == 4 ? 0 : (rows[4] == 5 ? 1 : 2);
  const auto& h = m.geometry.axis;
  const auto& o = m.geometry.point;
  if (m.virtual_joint == 1) {
    const Vec& p = m.geometry.home.p;
    return g.parallel(g.sub(p, o[3]), h[3]) && g.parallel(g.sub(p, o[4]), h[4]) ? k : -1;
  }
  Vec e{ex(0), ex(0), ex(0)};
  e[k] = 1;
  return g.parallel(h[0], e) ? k : -1;
}

IkMethod derive_five(const Ring& ring, const Chain& chain, const std::vector<int>& task_rows) {
  IkMethod m;
  m.reason =
      "five revolute joints get a closed form where axes 4 and 5 meet or joints 2-4 are "
      "parallel";
  for (int j = 0; j < 5; ++j)
    if (chain.prismatic(j)) {
      m.reason = "joint " + std::to_string(j + 1) +
                 " is prismatic; closed forms for five joints are derived for revolute joints";
      return m;
    }
  m.geometry = zero_configuration(ring, chain);
  const auto& h = m.geometry.axis;
  const auto& o = m.geometry.point;
  const Geo g(ring);
  if (g.meet(o[3], h[3], o[4], h[4])) {
    if (!pieper_position(g, h, o, m)) {
      m.reason = "axes 4 and 5 meet, but the axes of joints 1 and 2 coincide";
      return m;
    }
    m.virtual_joint = 1;
    m.method =
        "five joints, axes 4 and 5 meeting: a virtual joint 6 through their point makes a "
        "spherical wrist (wrist centre decoupling), the solutions with it at 0 are the arm's";
  } else if (g.parallel(h[1], h[2]) && g.parallel(h[2], h[3])) {
    if (g.parallel(h[0], h[1]) || g.parallel(h[4], h[1]) || g.parallel(g.sub(o[2], o[1]), h[1]) ||
        g.parallel(g.sub(o[3], o[2]), h[1])) {
      m.reason =
          "five joints with joints 2-4 parallel, but axis 1 or 5 is parallel to them too, or two "
          "of them coincide";
      return m;
    }
    m.virtual_joint = 2;
    m.method =
        "five joints, joints 2-4 parallel: a virtual joint 6 meeting axis 5 makes the UR family "
        "(joint 1 from a height, joint 5, then a planar 2R), the solutions with it at 0 are the "
        "arm's";
  } else {
    return m;
  }
  m.controlled_axis = controlled_axis(g, m, task_rows);
  if (m.controlled_axis >= 0) {
    const std::string axis = m.controlled_axis == 0 ? "x" : (m.controlled_axis == 1 ? "y" : "z");
    m.method =
        m.virtual_joint == 1
            ? "five joints, axes 4 and 5 meeting at the tool point, on the position and the base " +
                  axis +
                  " axis seen from the tool: joints 1-3 place the point (wrist centre "
                  "decoupling), joints 4 and 5 turn the tool onto that axis (subproblem 4, then 1)"
            : "five joints, joints 2-4 parallel and axis 1 along base " + axis +
                  ", on the position and the base " + axis +
                  " axis seen from the tool: the sum of joints 2-4 and joint 5 from that axis "
                  "(subproblem 4, then 1), the point before joint 5 where a line meets a cylinder "
                  "(a quadratic), joint 1, then a planar 2R";
  }
  m.reason.clear();
  m.family =
      m.virtual_joint == 1 ? IkMethod::Family::SphericalWrist : IkMethod::Family::ParallelAxes;
  m.parallel_first = m.virtual_joint == 2 ? 1 : -1;
  m.max_solutions = 8;
  return m;
}

// The six-revolute families on a geometry (axes h, points o at q = 0): a spherical wrist at
// joints 4-6 or joints 2-4 parallel with axes 5 and 6 meeting; Family::None with the reason.
IkMethod classify_revolute(const Geo& g, const std::vector<Vec>& h, const std::vector<Vec>& o) {
  IkMethod m;
  // Two consecutive axes that coincide at q = 0 coincide everywhere (the second turns about the
  // first): not a wrist but a lost degree of freedom, so axes 5 and 6 must not be parallel.
  const bool wrist_end = g.meet(o[3], h[3], o[4], h[4]) && !g.parallel(h[4], h[5]) &&
                         g.through_meeting_point(o[3], h[3], o[4], h[4], o[5], h[5]);
  if (wrist_end) {
    if (!pieper_position(g, h, o, m)) {
      m.reason = "spherical wrist at joints 4-6, but the axes of joints 1 and 2 coincide";
      return m;
    }
    m.family = IkMethod::Family::SphericalWrist;
    m.max_solutions = 8;
    m.method =
        std::string("spherical wrist at joints 4-6 (wrist centre decoupling); position: ") +
        (m.position_rank == 2
             ? "a degree-2 trigonometric polynomial in joint 3 (quartic), then joints 2 and 1"
             : (m.first_row_zero ? "joints 1 and 2 parallel: joint 3 from the height, "
                                   "joint 2 from the distance"
                                 : "joints 1 and 2 meet: joint 3 from the distance, "
                                   "joint 2 from the height")) +
        "; orientation: two wrist solutions";
    return m;
  }
  for (int j = 0; j + 2 < 6; ++j) {
    if (!g.parallel(h[j], h[j + 1]) || !g.parallel(h[j + 1], h[j + 2])) continue;
    const std::string which = "joints " + std::to_string(j + 1) + "-" + std::to_string(j + 3);
    if (j > 1) {
      m.reason = "three parallel axes at " + which +
                 "; closed forms are derived for parallel joints 1-3 or 2-4 with axes 5 and 6 "
                 "meeting, or joints 4-6 or 3-5 with axes 1 and 2 meeting";
      return m;
    }
    // The fourth axis next to the three (joint 1 before 2-4, joint 4 after 1-3).
    const int other = j == 1 ? 0 : 3;
    if (g.parallel(h[other], h[j])) {
      m.reason = "the axes of joints " + std::to_string(j + 1) + "-" + std::to_string(j + 4) +
                 " are all parallel";
      return m;
    }
    if (!g.meet(o[4], h[4], o[5], h[5])) {
      m.reason = which + " are parallel, but the axes of joints 5 and 6 do not meet";
      return m;
    }
    // Joints 2-4 turn joint 5's axis about h only, so parallel at q = 0 means parallel always.
    // Joint 4 after joints 1-3 turns it off h, but the height of the meeting point c of axes 5
    // and 6 fixes joint 4 only if c is off axis 4.
    if (j == 1 && g.parallel(h[4], h[j])) {
      m.reason = which + " are parallel and joint 5 is parallel to them";
      return m;
    }
    if (j == 0 && g.through_meeting_point(o[4], h[4], o[5], h[5], o[3], h[3])) {
      m.reason =
          which + " are parallel, but axis 4 passes through the meeting point of axes 5 and 6";
      return m;
    }
    if (g.parallel(g.sub(o[j + 1], o[j]), h[j]) || g.parallel(g.sub(o[j + 2], o[j + 1]), h[j])) {
      m.reason = which + " are parallel, but two of their axes coincide";
      return m;
    }
    m.family = IkMethod::Family::ParallelAxes;
    m.parallel_first = j;
    m.max_solutions = 8;
    m.method =
        j == 1
            ? "joints 2-4 parallel (UR family): joint 1 from the height of the 5-6 axes' meeting "
              "point, joint 5 from the orientation, joint 6, then a planar 2R for joints 2 and 3 "
              "and joint 4 from the sum"
            : "joints 1-3 parallel: joint 4 from the height of the 5-6 axes' meeting point along "
              "them, joint 5 from the height of axis 6's direction, joint 6, then a planar 2R "
              "for joints 1 and 2 and joint 3 from the sum";
    return m;
  }
  m.reason =
      "no spherical wrist at joints 4-6 (their axes do not meet in one point) and no three "
      "consecutive parallel axes";
  return m;
}

}  // namespace

namespace {

IkMethod derive_closed_form(const Ring& ring, const Chain& chain, const ArmModel& model) {
  if (model.dof() == 5 && model.task_rows.size() == 5)
    return derive_five(ring, chain, model.task_rows);
  if (model.dof() == 7 && model.task_rows.size() == 6) return derive_free_joint_ik(model);
  if (model.dof() != 6 || model.task_rows.size() != 6) return derive_planar(ring, chain, model);
  IkMethod m;
  const bool third_prismatic = chain.prismatic(2);
  const bool slides = chain.prismatic(1) && chain.prismatic(2);
  const std::string prismatic_forms =
      "; closed forms with prismatic joints are derived for a spherical wrist at joints 4-6 with "
      "joint 3 prismatic, joints 2 and 3 prismatic, or joints 1-3 prismatic";
  for (int j = 0; j < 6; ++j)
    if (chain.prismatic(j) && j != 2 && !(slides && j < 2)) {
      m.reason = "joint " + std::to_string(j + 1) + " is prismatic" + prismatic_forms;
      return m;
    }
  m.geometry = zero_configuration(ring, chain);
  const auto& h = m.geometry.axis;
  const auto& o = m.geometry.point;
  const Geo g(ring);
  // Axes move rigidly with the joints before them, and a rotation about an axis through a point
  // keeps the point, so axes that meet in one point at q = 0 meet in one point everywhere.
  const bool wrist_end =
      g.meet(o[3], h[3], o[4], h[4]) && g.through_meeting_point(o[3], h[3], o[4], h[4], o[5], h[5]);
  if (slides) {
    if (!wrist_end || g.parallel(h[4], h[5])) {
      m.reason =
          "joints 2 and 3 are prismatic, but joints 4-6 are no spherical wrist" + prismatic_forms;
      return m;
    }
    const Vec n = g.cross(h[1], h[2]);
    if (chain.prismatic(0) ? g.zero(g.dot(h[0], n)) : (g.zero(n) || g.parallel(n, h[0]))) {
      m.reason = chain.prismatic(0)
                     ? "joints 1-3 are prismatic, but their directions lie in one plane"
                     : "joints 2 and 3 are prismatic, but their directions together with a turn "
                       "about axis 1 do not span the space";
      return m;
    }
    m.family = IkMethod::Family::SphericalWrist;
    m.prismatic_position = chain.prismatic(0) ? 3 : 2;
    m.max_solutions = chain.prismatic(0) ? 2 : 4;
    m.method =
        std::string("spherical wrist at joints 4-6 (wrist centre decoupling), ") +
        (chain.prismatic(0)
             ? "joints 1-3 prismatic: their lengths from a 3 x 3 linear system"
             : "joints 2 and 3 prismatic: joint 1 turns the wrist centre into the plane of the "
               "two slides (subproblem 4), then their lengths from a 2 x 2 linear system") +
        "; orientation: two wrist solutions";
    return m;
  }
  if (third_prismatic) {
    if (!wrist_end || !g.meet(o[0], h[0], o[1], h[1])) {
      m.reason =
          "joint 3 is prismatic; a closed form is derived for it only with a spherical wrist at "
          "joints 4-6 and the axes of joints 1 and 2 meeting";
      return m;
    }
    m.family = IkMethod::Family::SphericalWrist;
    m.prismatic_third = true;
    m.position_rank = 1;
    m.max_solutions = 8;
    m.method =
        "spherical wrist at joints 4-6 (wrist centre decoupling), joint 3 prismatic: joint 3 from "
        "the distance to the meeting point of axes 1 and 2 (a quadratic), joint 2 from the "
        "height, joint 1; orientation: two wrist solutions";
    return m;
  }
  IkMethod fwd = classify_revolute(g, h, o);
  if (fwd.family == IkMethod::Family::None) {
    // T^-1 = M^-1 E6(-q6) ... E1(-q1): the chain read backwards is an arm of the same kind, so a
    // wrist at joints 1-3 or parallel joints 3-5 are the families above on the reversed chain.
    const std::vector<Vec> hr(h.rbegin(), h.rend()), orv(o.rbegin(), o.rend());
    IkMethod rev = classify_revolute(g, hr, orv);
    if (rev.family == IkMethod::Family::SphericalWrist) {
      rev.reversed = true;
      rev.method =
          "spherical wrist at joints 1-3, solved on the reversed chain (T^-1 for joints 6 to 1, "
          "its wrist at the end): " +
          rev.method.substr(rev.method.find("position:")) +
          " (joints numbered along the reversed chain)";
    } else if (rev.family == IkMethod::Family::ParallelAxes) {
      rev.reversed = true;
      rev.method =
          rev.parallel_first == 1
              ? "joints 3-5 parallel, axes 1 and 2 meeting, solved on the reversed chain (T^-1 "
                "for joints 6 to 1, the UR method on it)"
              : "joints 4-6 parallel, axes 1 and 2 meeting, solved on the reversed chain (T^-1 "
                "for joints 6 to 1, the method of parallel joints 1-3 on it)";
    }
    if (rev.family != IkMethod::Family::None) fwd = rev;
  }
  fwd.geometry = std::move(m.geometry);
  return fwd;
}

}  // namespace

// Every solver turns or slides each joint along one axis at unit rate: a joint whose variable
// moves more than one op (a URDF mimic joint) or at another rate is not such a screw.
std::string coupled_joint(const Chain& chain, const ArmModel& model) {
  std::vector<int> ops(chain.joint_op.size(), 0);
  for (const auto& op : chain.ops)
    if (op.joint >= 0) ++ops[op.joint];
  for (size_t j = 0; j < ops.size(); ++j) {
    const ex& k = chain.ops[chain.joint_op[j]].scale;
    if (ops[j] != 1 || !(k.is_equal(1) || k.is_equal(-1)))
      return "joint " + model.joints[j].name +
             (ops[j] != 1 ? " moves more than one transform (a mimic joint follows it)"
                          : " moves at a rate other than 1 or -1 (a mimic multiplier)") +
             ": the analytic solvers take each joint as one unit screw motion; the numeric "
             "solver kinegen::runtime::IkSolver (kinegen/runtime/ik.hpp) applies";
  }
  return "";
}

IkMethod derive_ik(const Ring& ring, const Chain& chain, const ArmModel& model) {
  IkMethod m;
  m.reason = coupled_joint(chain, model);
  if (!m.reason.empty()) return m;
  return general_6r(ring, chain, model, derive_closed_form(ring, chain, model));
}

}  // namespace kinegen
