#include "ik/general_6r.hpp"

namespace kinegen {

namespace {

using Vec = std::array<ex, 3>;

bool zero(const Ring& ring, const Vec& v) {
  for (const auto& e : v)
    if (!ring.reduce(e).is_zero()) return false;
  return true;
}

Vec cross(const Ring& ring, const Vec& a, const Vec& b) {
  return {ring.reduce(a[1] * b[2] - a[2] * b[1]), ring.reduce(a[2] * b[0] - a[0] * b[2]),
          ring.reduce(a[0] * b[1] - a[1] * b[0])};
}

const char* const kNumeric =
    "; no analytic inverse() is generated: the numeric solver kinegen::runtime::IkSolver "
    "(kinegen/runtime/ik.hpp, damped least squares from a seed) applies";

}  // namespace

IkMethod general_6r(const Ring& ring, const Chain& chain, const ArmModel& model, IkMethod closed) {
  if (closed.family != IkMethod::Family::None) return closed;
  if (model.dof() != 6 || model.task_rows.size() != 6) return closed;
  for (int j = 0; j < 6; ++j)
    if (chain.prismatic(j)) {
      closed.reason += "; the general 6R elimination is derived for six revolute joints";
      closed.reason += kNumeric;
      return closed;
    }
  const auto& h = closed.geometry.axis;
  const auto& o = closed.geometry.point;
  if (h.size() != 6) return closed;
  // A joint turns the next axis about its own, so consecutive axes that coincide at q = 0
  // coincide everywhere: a lost degree of freedom (det J = 0 identically), a continuum of
  // solutions at every reachable pose rather than at most 16.
  for (int j = 0; j + 1 < 6; ++j) {
    const Vec d{o[j + 1][0] - o[j][0], o[j + 1][1] - o[j][1], o[j + 1][2] - o[j][2]};
    if (zero(ring, cross(ring, h[j], h[j + 1])) && zero(ring, cross(ring, d, h[j]))) {
      closed.reason += "; the axes of joints " + std::to_string(j + 1) + " and " +
                       std::to_string(j + 2) +
                       " coincide, so the arm is singular everywhere (a continuum of solutions "
                       "at every reachable pose)";
      closed.reason += kNumeric;
      return closed;
    }
  }
  IkMethod m;
  m.family = IkMethod::Family::General6R;
  m.max_solutions = 16;
  m.geometry = std::move(closed.geometry);
  m.method =
      "general 6R (" + closed.reason.substr(0, closed.reason.find(';')) +
      "): Raghavan-Roth elimination in Manocha-Canny's matrix form on the zero-configuration "
      "screw geometry. The closure is a loop of the six joints and seven links (the pose is the "
      "one from joint 6 back to joint 1), and the elimination starts at one of its joints: the "
      "last joint of the six drops out of a point and a direction of its axis, the first two "
      "from 8 of the 14 equations (the left null space of their 14 x 8 coefficient matrix Q), "
      "which leaves a 12 x 12 matrix quadratic in the half-angle of the third, acting on the "
      "monomials of the half-angles of the fourth and fifth; its eight spurious roots (+-i) are "
      "divided out of the rows, which leaves a 16 x 16 eigenproblem (16 roots). The start is "
      "chosen per pose for conditioning: the joint whose outgoing link is farthest from joining "
      "axes that meet or are parallel (those make the pencil singular; where that is joint 1, "
      "joint 3 is the eliminated one), the next such joint where Q is rank-deficient, and the "
      "next again where two solutions share the eliminated joint's angle (a double root, whose "
      "eigenvector gives one of them). The half-angle is shifted "
      "by the one of four angles that conditions the leading matrix best (so roots at the "
      "eliminated joint = pi are kept). The 14 equations' coefficients for each of the six "
      "starts are emitted as straight-line polynomials in the pose and the parameters (the "
      "arm's exact constants folded, its structural zeros gone); the eigenproblem runs in the "
      "runtime. Every root is polished by Gauss-Newton and checked against forward()";
  return m;
}

}  // namespace kinegen
