// Inverse kinematics of the general 6R arm (no closed form): the elimination of Raghavan and Roth
// (1993) in the matrix form of Manocha and Canny (1994), DESIGN section 10, on the arm's
// zero-configuration screw geometry (axes h, points o, tool pose M at q = 0, as the closed-form
// solvers take it), so that standard DH, modified DH and URDF arms, base and tool all reach it in
// one form.
//
// With a frame F_j on each axis (z along h_j), the closure G = T M^-1 = E_1(q1) ... E_6(q6)
// becomes Rz(q1) L12 Rz(q2) L23 ... L56 Rz(q6) = F_1^-1 G F_6 with constant links L. Joint 6 is
// removed by applying both sides of Rz(q3) L34 Rz(q4) L45 Rz(q5) = L23^-1 Rz(-q2) L12^-1 Rz(-q1) G'
// to a point and a direction of axis 6 (Rz(q6) keeps both): vectors p, l. The 14 equations from
// p, l, p.p, p.l, p x l and (p.p) l - 2 (p.l) p are linear in the 9 products of
// {1, c4, s4} x {1, c5, s5} with coefficients linear in (c3, s3) on the left, and in the 8
// non-constant products of {1, c2, s2} x {1, c1, s1} on the right: P(q3) m45 = Q m12. The left
// null space of Q (a Householder QR) leaves 6 equations in q3, q4, q5; half-angle substitutions
// x4, x5 and a copy of each equation times x4 make them a 12 x 12 matrix quadratic
// Sigma(y) = A y^2 + B y + C in y = tan((q3 - delta) / 2). det Sigma has degree 24 with the
// spurious factor (1 + y^2)^4: 16 genuine roots, the real ones the solutions' q3. delta is picked
// from a few angles to make A best conditioned: A is singular exactly where q3 = pi + delta is a
// root (the roots at infinity of the plain half-angle substitution), so the shift is the Moebius
// change of variable that keeps them. The spurious roots are divided out of the rows first
// (ik_general_6r_deflation.hpp), which leaves a 16 x 16 eigenproblem (the 24 x 24 companion
// matrix [0 I; -A^-1 C, -A^-1 B] where that does not apply); the eigenvectors carry the monomials
// of x4, x5 (q4, q5 by atan2 of their ratios), q1 and q2 follow from Q's least-squares solution,
// q6 from the closure.
// Every candidate is polished by Gauss-Newton on the arm's own forward() and jacobian() (a few
// steps at most) and kept only if it then reproduces the pose (the closed-form Collector), so no
// threshold here decides correctness.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <kinegen/runtime/ik_closed_form.hpp>
#include <kinegen/runtime/ik_general_6r_deflation.hpp>
#include <kinegen/runtime/ik_general_6r_eigen.hpp>
#include <kinegen/runtime/ik_general_6r_equations.hpp>
#include <tuple>

namespace kinegen::runtime::ik6r {

// Joint angles from one root y of the reduced problem and its monomial vector m (x4^u x5^w at
// 3u + w), to col.add(angles of P's joints). Each angle with its cosine and sine from the ratios
// that determine it (one atan2 each, no sin or cos).
template <class Col>
inline void back_substitute(const Solver& sv, double cd, double sd, double y,
                            const Eigen::Matrix<double, 12, 1>& m, Col& col) {
  using ik_detail::Angle;
  // q3 = delta + 2 atan(y): tan((q3 - delta) / 2) = y, i.e. y / 1 (or 1 / (1 / y) for large y).
  const Angle<double> a3 = ik_detail::angle_xy(cd, sd, 1.0) +
                           (std::fabs(y) <= 1 ? half_angle_of(y, 1.0) : half_angle_of(1.0, 1 / y));
  // x4 = m(u + 1, w) / m(u, w) and x5 = m(u, w + 1) / m(u, w) from the pair of largest norm (an
  // angle by half-angle atan2, so x = infinity is q = pi; m's scale and sign cancel).
  double big4 = -1, big5 = -1, a4[2] = {0, 1}, a5[2] = {0, 1};
  for (int u = 0; u < 4; ++u)
    for (int w = 0; w < 3; ++w) {
      const double b = m(3 * u + w);
      if (u < 3) {
        const double a = m(3 * (u + 1) + w), size = a * a + b * b;
        if (size > big4) big4 = size, a4[0] = a, a4[1] = b;
      }
      if (w < 2) {
        const double a = m(3 * u + w + 1), size = a * a + b * b;
        if (size > big5) big5 = size, a5[0] = a, a5[1] = b;
      }
    }
  const Angle<double> g4 = half_angle_of(a4[0], a4[1]), g5 = half_angle_of(a5[0], a5[1]);
  const double b4[3] = {1, g4.c, g4.s}, b5[3] = {1, g5.c, g5.s};
  Eigen::Matrix<double, 9, 1> m45;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m45(3 * i + j) = b4[i] * b5[j];
  const Eigen::Matrix<double, 14, 1> rhs = (sv.P0 + a3.c * sv.Pc + a3.s * sv.Ps) * m45;
  const Eigen::Matrix<double, 8, 1> m12 = sv.solve_q(rhs);
  // m12 = products of {1, cos(-q2), sin(-q2)} x {1, cos(-q1), sin(-q1)} without the constant;
  // q6 from the closure: Rz(q6) = (Rz(q1) L01 ... L45)^-1 G', of which only the rotation's first
  // column is needed: H^T L5 e_x, by the factors of H^T applied to that vector one after another.
  const Angle<double> g1 = -direction(m12(0), m12(1)), g2 = -direction(m12(2), m12(5));
  const Angle<double> g[5] = {g1, g2, a3, g4, g5};
  double v[3] = {sv.L[5].R[0][0], sv.L[5].R[1][0], sv.L[5].R[2][0]};
  for (int j = 0; j < 5; ++j) {
    // v = Rz(g_j)^T v, then v = R(L_j)^T v.
    const double vx = g[j].c * v[0] + g[j].s * v[1], vy = g[j].c * v[1] - g[j].s * v[0];
    v[0] = vx, v[1] = vy;
    const auto& R = sv.L[j].R;
    const double w[3] = {R[0][0] * v[0] + R[1][0] * v[1] + R[2][0] * v[2],
                         R[0][1] * v[0] + R[1][1] * v[1] + R[2][1] * v[2],
                         R[0][2] * v[0] + R[1][2] * v[1] + R[2][2] * v[2]};
    v[0] = w[0], v[1] = w[1], v[2] = w[2];
  }
  const Angle<double> gs[6] = {g1, g2, a3, g4, g5, direction(v[0], v[1])};
  Angle<double> x[6];
  for (int i = 0; i < 6; ++i) x[(sv.shift + i) % 6] = gs[i];
  col.add(x);
}

// The deflated eigenproblem of one chain: best.M, whose real eigenvalues are the eliminated
// joint's half-angle tangents, at the shift (cd, sd) that conditioned it best; false where the
// deflation does not apply (then solve_full()).
inline bool deflated_problem(const Solver& sv, Reduced& best, double& cd, double& sd) {
  const Deflation df = deflation(sv);
  if (!df.ok) return false;
  best_shift(
      [&](double c, double s, double kept) {
        Reduced r = reduce(sv, df, c, s);
        if (r.ratio > kept) best = r;
        return r.ratio;
      },
      cd, sd);
  return best.ratio > 1e-12;
}

// Every candidate of one chain (Problem P) to col.add(angles of P's joints), as Angle<double>;
// false where the deflation does not apply (then solve_full()).
template <class Col>
inline bool solve_deflated(const Solver& sv, Col& col) {
  Reduced best;
  double cd, sd;
  if (!deflated_problem(sv, best, cd, sd)) return false;
  return real_eigenpairs<16>(best.M, [&](double y, const double* x) {
    Eigen::Matrix<double, 12, 1> m = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(x);
    if (best.nc < 12) {  // m = Z u, u the first nc entries
      m.tail(12 - best.nc).setZero();
      m = best.Z.lazyProduct(m).eval();
    }
    back_substitute(sv, cd, sd, y, m, col);
  });
}

// The joints the closure may start at, best first: by the generality of their outgoing link
// (Solver::generality), joint 1 first among equals.
inline void start_order(const Rigid (&C)[6], int (&order)[6]) {
  double score[6];
  for (int k = 0; k < 6; ++k) order[k] = k, score[k] = Solver::generality(C[k]);
  for (int i = 1; i < 6; ++i)
    for (int j = i; j > 0 && score[order[j]] > score[order[j - 1]]; --j) {
      const int tmp = order[j];
      order[j] = order[j - 1];
      order[j - 1] = tmp;
    }
}

template <class Col>
inline void solve_full(const Solver& sv, Col& col) {
  // delta: the best conditioned leading matrix of a few shifts (the first shift always sets A, B
  // and C; zeroed for the compiler, which cannot see that through best_shift).
  Mat12 A = Mat12::Zero(), B = Mat12::Zero(), C = Mat12::Zero();
  Eigen::PartialPivLU<Mat12> lu;
  double cd, sd;
  best_shift(
      [&](double c, double s, double kept) {
        Mat12 a, b, cc;
        sv.sigma(c, s, a, b, cc);
        lu.compute(a);
        const double ratio = pivot_ratio(lu);
        if (ratio > kept) A = a, B = b, C = cc;
        return ratio;
      },
      cd, sd);
  lu.compute(A);
  Mat24 Cm;
  Cm.setZero();
  Cm.topRightCorner<12, 12>().setIdentity();
  Cm.bottomLeftCorner<12, 12>() = -lu.solve(C);
  Cm.bottomRightCorner<12, 12>() = -lu.solve(B);
  real_eigenpairs<24>(Cm, [&](double y, const double* x) {
    // The monomials x4^u x5^w at 3u + w (top half of the eigenvector; the bottom is y times it).
    const Eigen::Map<const Eigen::Matrix<double, 24, 1>> v(x);
    const Eigen::Matrix<double, 12, 1> m = std::fabs(y) > 1 ? v.tail<12>() : v.head<12>();
    back_substitute(sv, cd, sd, y, m, col);
  });
}

// Where the solver's equations for the closure started at joint k come from: built in double
// from the loop's links (NumericEquations), or evaluated by the six functions the generator emits
// for the arm, one per start, each writing the non-zero coefficients of EquationsOf<double> from
// the pose T (GeneratedEquations; generator/codegen/functions/general_6r_equations.cpp).
struct NumericEquations {
  void operator()(Solver& sv, const Rigid* C, int k, const double*) const { sv.build(C, k); }
};

template <class... F>
struct GeneratedEquations {
  static_assert(sizeof...(F) == 6, "one function per joint the closure may start at");
  std::tuple<F...> starts;
  void operator()(Solver& sv, const Rigid* C, int k, const double* T) const {
    sv.set_links(C, k);
    EquationsOf<double> e{};
    call<0>(k, T, e);
    sv.load(e);
  }
  template <int I>
  void call(int k, const double* T, EquationsOf<double>& e) const {
    if (k == I) return std::get<I>(starts)(T, e);
    if constexpr (I + 1 < 6) call<I + 1>(k, T, e);
  }
};
template <class... F>
GeneratedEquations<F...> generated_equations(F... f) {
  return {std::tuple<F...>(f...)};
}

// A candidate in the arm's joint order: its pose by the arm's forward() on the cosines and sines
// back-substitution found (fk_trig), polished by Gauss-Newton on forward() and jacobian() (a few
// steps at most, while they halve the residual), then handed with its pose to the closed-form
// Collector, which checks it, wraps it and keeps it once.
template <class S, class Col, class Fk, class Jac>
struct Polisher {
  const S* T;
  Fk& fk;
  Jac& jac;
  Col& col;
  int duplicates = 0;  // candidates that polished onto a solution already kept
  void add(const ik_detail::Angle<double>* c) {
    S x[6], qc[6], qs[6], F[16];
    for (int k = 0; k < 6; ++k) x[k] = S(c[k].t), qc[k] = S(c[k].c), qs[k] = S(c[k].s);
    col.fk_trig(x, qc, qs, F);  // with the candidate's cosines and sines: no sin or cos
    S err = ik_detail::residual(T, F);
    for (int it = 0; it < 4 && err > S(16) * ik_detail::eps<S>(); ++it) {
      const S before = err;
      err = ik_detail::polish_at(T, fk, jac, x, F, err);
      if (!(err < S(0.5) * before)) break;
    }
    const int before = col.n;
    col.add_posed(x, F, err);
    if (col.n == before && col.n < col.capacity && err <= S(1e5) * ik_detail::eps<S>())
      ++duplicates;
  }
};

}  // namespace kinegen::runtime::ik6r

namespace kinegen::runtime {

// All real solutions (at most 16) of forward(q) = T for a six-revolute arm with axes h, points o
// and tool pose M at q = 0; fk, jac, fk_trig as for the closed-form solvers. Returns the count.
// The closure is a loop of six joints and seven links (the pose one of them), and the elimination
// may start at any joint of it: it needs the link between the first two joints of general
// position (their axes neither meet nor parallel: otherwise the 12 x 12 pencil is singular), so
// the start is the joint whose outgoing link is farthest from that (for a Jaco-like arm, where
// every link of the arm is special, the pose's link from joint 6 to joint 1), and the next one
// where Q is rank-deficient there or a double root lost a solution.
template <class S, class Fk, class Jac, class FkTrig, class Equations>
int inverse_general_6r(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                       Fk fk, Jac jac, FkTrig fk_trig, Equations equations, int capacity, S* q) {
  using namespace ik6r;
  double Td[16];
  for (int k = 0; k < 16; ++k) Td[k] = double(T[k]);
  const ik_detail::Problem<double> P = ik_problem<double>(h, o, M, Td);
  using Col = ik_detail::Collector<S, Fk, Jac, FkTrig>;
  Col col{T, fk, jac, fk_trig, q, 0, capacity};
  Polisher<S, Col, Fk, Jac> pol{T, fk, jac, col};
  Rigid C[6];
  Solver::loop_links(P, C);
  int order[6];
  start_order(C, order);
  // Two solutions that share the eliminated joint's angle are one double root, whose eigenvector
  // gives one of them (on the arm of Manocha and Canny's example, solutions come in pairs that
  // share joints 1 and 2): a candidate that polishes onto a solution already kept shows it, and
  // the next start, which eliminates another joint, adds what was lost (at most three starts).
  Solver sv;
  for (int i = 0, solved = 0; i < 6 && solved < 3; ++i) {
    equations(sv, C, order[i], Td);
    if (!(sv.q_ratio() > 1e-9) && !(i == 5 && solved == 0)) continue;
    pol.duplicates = 0;
    if (!solve_deflated(sv, pol)) solve_full(sv, pol);
    ++solved;
    if (pol.duplicates == 0 || col.n >= capacity) break;
  }
  return col.n;
}

// The same with the 14 equations built in double from the screw geometry (an arm without
// generated ones).
template <class S, class Fk, class Jac, class FkTrig>
int inverse_general_6r(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                       Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  return inverse_general_6r(h, o, M, T, fk, jac, fk_trig, ik6r::NumericEquations{}, capacity, q);
}

}  // namespace kinegen::runtime
