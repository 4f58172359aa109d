// The general 6R solver's equations (kinegen/runtime/ik_general_6r.hpp): the arm as a closed loop
// of links and joint rotations, the 14 equations of Raghavan and Roth in the products of sines and
// cosines of joints 1, 2 (right) and 3, 4, 5 (left), Q's left null space and the half-angle
// expansion that makes them a 12 x 12 matrix polynomial in y = tan((q3 - delta) / 2).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <kinegen/runtime/ik_closed_form.hpp>
#include <kinegen/runtime/ik_general_6r_closure.hpp>
#include <kinegen/runtime/small_householder.hpp>
#include <limits>

namespace kinegen::runtime::ik6r {

using Rigid = RigidOf<double>;
inline Rigid compose(const Rigid& a, const Rigid& b) {
  DoubleAlgebra d;
  return compose(d, a, b);
}
inline Rigid inverse(const Rigid& a) {
  DoubleAlgebra d;
  return inverse(d, a);
}

// A frame on the line (o, h): origin o, z along h.
inline Rigid frame_on(const ik_detail::V3<double>& o, const ik_detail::V3<double>& h) {
  const ik_detail::V3<double> x = ik_detail::normal_to(h), y = ik_detail::cross(h, x);
  return {{{x.x, y.x, h.x}, {x.y, y.y, h.y}, {x.z, y.z, h.z}}, {o.x, o.y, o.z}};
}

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Mat24 = Eigen::Matrix<double, 24, 24>;

// The solver's state for one pose: the links, the reduced equations and Q's factorization.
struct Solver {
  // The chain as solved, starting at joint `shift` of the arm (a cyclic rotation of the closure):
  // Rz(t0) L[0] Rz(t1) ... L[4] Rz(t5) = L[5], t_i the angle of joint (shift + i) mod 6.
  Rigid L[6];
  int shift = 0;
  Eigen::Matrix<double, 14, 9> P0, Pc, Ps;
  Eigen::Matrix<double, 14, 8> Q;
  Eigen::Matrix<double, 6, 9> R0, Rc, Rs;  // the left null space of Q times P0, Pc, Ps
  // Q's Householder QR (factor(), unpivoted): R(r, c) = qr.a[c][r] for r <= c, Q = H_0 ... H_7.
  small_qr::HouseholderSteps<double, 14, 8> qr;

  // The closure Rz(q1) C0 Rz(q2) C1 ... C4 Rz(q6) C5 = I of the arm's links C_j = F_j^-1 F_j+1
  // and C5 = (F_0^-1 G F_5)^-1 (the pose closes the loop from joint 6 back to joint 1).
  static void loop_links(const ik_detail::Problem<double>& P, Rigid* C) {
    Rigid F[6];
    for (int j = 0; j < 6; ++j) F[j] = frame_on(P.o[j], P.h[j]);
    for (int j = 0; j < 5; ++j) C[j] = compose(inverse(F[j]), F[j + 1]);
    Rigid G;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) G.R[r][c] = P.GR[r][c];
      G.t[r] = P.Gp[r];
    }
    C[5] = inverse(compose(compose(inverse(F[0]), G), F[5]));
  }
  // How far the two axes a link joins are from meeting or being parallel: |t . (z x z')|, the
  // common normal's length times the sine of the twist (0 for axes that meet or are parallel,
  // where the first two joints' equations degenerate).
  static double generality(const Rigid& C) {
    return std::fabs(C.t[0] * -C.R[1][2] + C.t[1] * C.R[0][2]);
  }

  // The equations of the closure started at joint k (links_from), in double.
  void build(const Rigid* C, int k) {
    DoubleAlgebra d;
    set_links(C, k);
    load(closure_equations(d, L));
  }
  // The links alone, for back-substitution, where the equations come from generated code (load).
  void set_links(const Rigid* C, int k) {
    DoubleAlgebra d;
    shift = k;
    links_from(d, C, k, L);
  }
  void load(const EquationsOf<double>& e) {
    for (int r = 0; r < 14; ++r) {
      for (int c = 0; c < 9; ++c)
        P0(r, c) = e.P0[r][c], Pc(r, c) = e.Pc[r][c], Ps(r, c) = e.Ps[r][c];
      for (int c = 0; c < 8; ++c) Q(r, c) = e.Q[r][c];
    }
    factor();
  }

  // Q's QR and R0, Rc, Rs from P0, Pc, Ps and Q (however they were filled), by the same
  // fixed-size Householder steps as the deflation (Eigen's blocked kernels and forming the full
  // 14 x 14 Q cost more than the arithmetic at this size).
  void factor() {
    qr.compute(Q, 8, false);
    // N^T, the last six columns of Q's orthogonal factor (an orthonormal basis of Q's left null
    // space), and N P.
    Eigen::Matrix<double, 14, 6> Nt;
    for (int j = 0; j < 6; ++j) Nt.col(j) = qr.q_col(8 + j);
    R0.noalias() = Nt.transpose().lazyProduct(P0);
    Rc.noalias() = Nt.transpose().lazyProduct(Pc);
    Rs.noalias() = Nt.transpose().lazyProduct(Ps);
  }

  // The least-squares solution of Q m = rhs (Q of full rank 8).
  Eigen::Matrix<double, 8, 1> solve_q(Eigen::Matrix<double, 14, 1> rhs) const {
    for (int k = 0; k < 8; ++k) qr.reflect(k, rhs.data());
    Eigen::Matrix<double, 8, 1> m;
    for (int r = 7; r >= 0; --r) {
      double s = rhs(r);
      for (int c = r + 1; c < 8; ++c) s -= qr.a[c][r] * m(c);
      m(r) = s / qr.a[r][r];
    }
    return m;
  }

  // Q's conditioning on this chain: the ratio of the smallest to the largest diagonal entry of
  // its R factor (0 where Q has rank below 8: that chain's elimination loses solutions).
  double q_ratio() const {
    const double mx = *std::max_element(qr.rdiag, qr.rdiag + 8);
    return mx > 0 ? *std::min_element(qr.rdiag, qr.rdiag + 8) / mx : 0.0;
  }

  // The six rows' coefficients of y^2, y and 1 (times 1 + y^2) for the shift (cd, sd) = (cos,
  // sin) of delta: c3 = cos(t + delta), s3 = sin(t + delta) with y = tan(t / 2).
  void shifted(double cd, double sd, Eigen::Matrix<double, 6, 9>& a, Eigen::Matrix<double, 6, 9>& b,
               Eigen::Matrix<double, 6, 9>& c) const {
    a = R0 - cd * Rc - sd * Rs;
    b = 2 * (cd * Rs - sd * Rc);
    c = R0 + cd * Rc + sd * Rs;
  }
  // Sigma's coefficient of y^e (e = 2, 1, 0) for that shift.
  void sigma(double cd, double sd, Mat12& A, Mat12& B, Mat12& C) const {
    Eigen::Matrix<double, 6, 9> a, b, c;
    shifted(cd, sd, a, b, c);
    expand(a, A);
    expand(b, B);
    expand(c, C);
  }
  // Six rows in {1, c4, s4} x {1, c5, s5} to twelve in x4^u x5^w (u 0..3, w 0..2; column 3u + w):
  // each row times (1 + x4^2)(1 + x5^2), and again times x4.
  static void expand(const Eigen::Matrix<double, 6, 9>& R, Mat12& out) {
    out.setZero();
    for (int r = 0; r < 6; ++r) {
      // K^T V K with V(i, j) = R(r, 3 i + j) and K the half-angle map of the basis {1, c, s} to
      // powers 0..2 of x, times 1 + x^2 (1 -> 1 + x^2, c -> 1 - x^2, s -> 2 x): in x4 for the
      // rows of V, then in x5 for its columns.
      double U[3][3], O[3][3];
      for (int j = 0; j < 3; ++j) {
        const double v0 = R(r, j), v1 = R(r, 3 + j), v2 = R(r, 6 + j);
        U[0][j] = v0 + v1, U[1][j] = 2 * v2, U[2][j] = v0 - v1;
      }
      for (int u = 0; u < 3; ++u)
        O[u][0] = U[u][0] + U[u][1], O[u][1] = 2 * U[u][2], O[u][2] = U[u][0] - U[u][1];
      for (int u = 0; u < 3; ++u)
        for (int w = 0; w < 3; ++w) {
          out(r, 3 * u + w) = O[u][w];
          out(r + 6, 3 * (u + 1) + w) = O[u][w];
        }
    }
  }
};

// The shift delta of a few (their cos, sin to `try_shift`, which returns the conditioning it
// gives, larger better): the first good one, else the best; (cd, sd) of the one kept.
template <class TryShift>
inline void best_shift(TryShift try_shift, double& cd, double& sd) {
  constexpr int kShifts = 4;
  double best = -1;
  cd = 1, sd = 0;
  for (int k = 0; k < kShifts; ++k) {
    const double d = 0.4 + 2 * 3.14159265358979323846 * k / kShifts;
    const double ratio = try_shift(std::cos(d), std::sin(d), best);
    if (ratio > best) best = ratio, cd = std::cos(d), sd = std::sin(d);
    if (ratio > 1e-3) break;
  }
}

// The ratio of the smallest to the largest pivot of A's partial-pivot LU (a cheap condition
// measure; 0 where A is singular).
template <class LU>
inline double pivot_ratio(const LU& lu) {
  const auto d = lu.matrixLU().diagonal().cwiseAbs();
  const double mx = d.maxCoeff();
  return mx > 0 ? d.minCoeff() / mx : 0.0;
}

// The angle with tan(q / 2) = a / b, as an Angle (b = 0: q = pi): one atan2, no sin or cos.
inline ik_detail::Angle<double> half_angle_of(double a, double b) {
  const double n = a * a + b * b;
  return ik_detail::angle_xy((b - a) * (b + a), 2 * a * b, n);
}
// The Angle of (x, y) = r (cos q, sin q) for any r > 0.
inline ik_detail::Angle<double> direction(double x, double y) {
  return ik_detail::angle_xy(x, y, std::sqrt(x * x + y * y));
}

}  // namespace kinegen::runtime::ik6r
