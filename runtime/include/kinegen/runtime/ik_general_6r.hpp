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
// change of variable that keeps them. The roots are the eigenvalues of the 24 x 24 companion
// matrix [0 I; -A^-1 C, -A^-1 B], the eigenvectors carry the monomials of x4, x5 (q4, q5 by
// atan2 of their ratios), q1 and q2 follow from Q's least-squares solution, q6 from the closure.
// Every candidate is polished by Gauss-Newton on the arm's own forward() and jacobian() (a few
// steps at most) and kept only if it then reproduces the pose (the closed-form Collector), so no
// threshold here decides correctness.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <kinegen/runtime/ik_closed_form.hpp>

namespace kinegen::runtime::ik6r {

// A rigid motion x -> R x + t.
struct Rigid {
  double R[3][3], t[3];
};
inline Rigid compose(const Rigid& a, const Rigid& b) {
  Rigid c;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      c.R[r][k] = a.R[r][0] * b.R[0][k] + a.R[r][1] * b.R[1][k] + a.R[r][2] * b.R[2][k];
    c.t[r] = a.R[r][0] * b.t[0] + a.R[r][1] * b.t[1] + a.R[r][2] * b.t[2] + a.t[r];
  }
  return c;
}
inline Rigid inverse(const Rigid& a) {
  Rigid c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.R[r][k] = a.R[k][r];
  for (int r = 0; r < 3; ++r)
    c.t[r] = -(c.R[r][0] * a.t[0] + c.R[r][1] * a.t[1] + c.R[r][2] * a.t[2]);
  return c;
}
inline Rigid rot_z(double c, double s) { return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}, {0, 0, 0}}; }

// A function of two joint angles a (outer) and b (inner) in the basis {1, ca, sa} x {1, cb, sb}:
// k[i][j] multiplies basis_i(a) basis_j(b).
struct Bi {
  double k[3][3];
};
struct BiVec {
  Bi v[3];
};
// Products of two Bi in {1, c, s, cos 2t, sin 2t} per angle (c^2 = (1 + cos 2t) / 2, ...).
struct Bi2 {
  double k[5][5];
};

inline void product_terms(int i, int j, int* idx, double* w, int& n) {
  // (basis i) * (basis j) of one angle in {1, c, s, cos 2t, sin 2t}.
  n = 0;
  if (i == 0 || j == 0) {
    idx[0] = i + j;
    w[0] = 1;
    n = 1;
  } else if (i == 1 && j == 1) {
    idx[0] = 0, w[0] = 0.5, idx[1] = 3, w[1] = 0.5, n = 2;
  } else if (i == 2 && j == 2) {
    idx[0] = 0, w[0] = 0.5, idx[1] = 3, w[1] = -0.5, n = 2;
  } else {
    idx[0] = 4, w[0] = 0.5, n = 1;
  }
}

inline void add_product(const Bi& x, const Bi& y, double scale, Bi2& out) {
  for (int i1 = 0; i1 < 3; ++i1)
    for (int j1 = 0; j1 < 3; ++j1) {
      const double xv = x.k[i1][j1] * scale;
      if (xv == 0) continue;
      for (int i2 = 0; i2 < 3; ++i2) {
        int ia[2], na;
        double wa[2];
        product_terms(i1, i2, ia, wa, na);
        for (int j2 = 0; j2 < 3; ++j2) {
          const double v = xv * y.k[i2][j2];
          if (v == 0) continue;
          int ib[2], nb;
          double wb[2];
          product_terms(j1, j2, ib, wb, nb);
          for (int p = 0; p < na; ++p)
            for (int r = 0; r < nb; ++r) out.k[ia[p]][ib[r]] += v * wa[p] * wb[r];
        }
      }
    }
}

// The degree-one part (Raghavan and Roth: the degree-two terms cancel in the 14 equations).
inline Bi linear_part(const Bi2& a) {
  Bi r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.k[i][j] = a.k[i][j];
  return r;
}

inline Bi2 zero2() {
  Bi2 z;
  for (auto& row : z.k)
    for (double& e : row) e = 0;
  return z;
}

inline Bi dot(const BiVec& a, const BiVec& b) {
  Bi2 s = zero2();
  for (int c = 0; c < 3; ++c) add_product(a.v[c], b.v[c], 1, s);
  return linear_part(s);
}
inline BiVec cross(const BiVec& a, const BiVec& b) {
  BiVec r;
  for (int c = 0; c < 3; ++c) {
    const int i = (c + 1) % 3, j = (c + 2) % 3;
    Bi2 s = zero2();
    add_product(a.v[i], b.v[j], 1, s);
    add_product(a.v[j], b.v[i], -1, s);
    r.v[c] = linear_part(s);
  }
  return r;
}
// (p.p) l - 2 (p.l) p.
inline BiVec reflection(const Bi& pp, const Bi& pl, const BiVec& p, const BiVec& l) {
  BiVec r;
  for (int c = 0; c < 3; ++c) {
    Bi2 s = zero2();
    add_product(pp, l.v[c], 1, s);
    add_product(pl, p.v[c], -2, s);
    r.v[c] = linear_part(s);
  }
  return r;
}

// K1 Rz(a) K2 Rz(b) v for a point (translations apply) or a direction.
inline BiVec chain2(const Rigid& K1, const Rigid& K2, const double* v, bool point) {
  double w[3][3] = {};  // [component][basis of b]
  // Rz(b) v: x = cb vx - sb vy, y = sb vx + cb vy, z = vz.
  w[0][1] = v[0], w[0][2] = -v[1];
  w[1][1] = v[1], w[1][2] = v[0];
  w[2][0] = v[2];
  double u[3][3];
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 3; ++j)
      u[r][j] = K2.R[r][0] * w[0][j] + K2.R[r][1] * w[1][j] + K2.R[r][2] * w[2][j] +
                (point && j == 0 ? K2.t[r] : 0.0);
  // Rz(a) u in the basis {1, ca, sa} x {1, cb, sb}.
  double z[3][3][3] = {};  // [component][basis of a][basis of b]
  for (int j = 0; j < 3; ++j) {
    z[0][1][j] = u[0][j], z[0][2][j] = -u[1][j];
    z[1][1][j] = u[1][j], z[1][2][j] = u[0][j];
    z[2][0][j] = u[2][j];
  }
  BiVec out;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.v[r].k[i][j] = K1.R[r][0] * z[0][i][j] + K1.R[r][1] * z[1][i][j] +
                           K1.R[r][2] * z[2][i][j] + (point && i == 0 && j == 0 ? K1.t[r] : 0.0);
  return out;
}

// The 14 vector and scalar quantities of p and l.
struct Fourteen {
  BiVec p, l, pxl, refl;
  Bi pp, pl;
};
inline Fourteen fourteen(const BiVec& p, const BiVec& l) {
  Fourteen f{p, l, cross(p, l), {}, dot(p, p), dot(p, l)};
  f.refl = reflection(f.pp, f.pl, p, l);
  return f;
}

// A frame on the line (o, h): origin o, z along h.
inline Rigid frame_on(const ik_detail::V3<double>& o, const ik_detail::V3<double>& h) {
  const ik_detail::V3<double> x = ik_detail::normal_to(h), y = ik_detail::cross(h, x);
  return {{{x.x, y.x, h.x}, {x.y, y.y, h.y}, {x.z, y.z, h.z}}, {o.x, o.y, o.z}};
}

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Mat24 = Eigen::Matrix<double, 24, 24>;

// Half-angle map of the basis {1, c, s} to powers 0..2 of x, times (1 + x^2).
inline constexpr double kHalf[3][3] = {{1, 0, 1}, {1, 0, -1}, {0, 2, 0}};

// The solver's state for one pose: the links, the reduced equations and Q's factorization.
struct Solver {
  // The chain as solved, starting at joint `shift` of the arm (a cyclic rotation of the closure):
  // Rz(t0) L[0] Rz(t1) ... L[4] Rz(t5) = L[5], t_i the angle of joint (shift + i) mod 6.
  Rigid L[6];
  int shift = 0;
  Eigen::Matrix<double, 14, 9> P0, Pc, Ps;
  Eigen::Matrix<double, 14, 8> Q;
  Eigen::HouseholderQR<Eigen::Matrix<double, 14, 8>> qr;
  Eigen::Matrix<double, 6, 9> R0, Rc, Rs;  // the left null space of Q times P0, Pc, Ps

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

  void build(const Rigid* C, int k) {
    shift = k;
    for (int i = 0; i < 5; ++i) L[i] = C[(k + i) % 6];
    L[5] = inverse(C[(k + 5) % 6]);
    // Left: Rz(q3) [L23 Rz(q4) L34 Rz(q5) (L45 point, L45 direction)] (0-based links).
    const double o6[3] = {L[4].t[0], L[4].t[1], L[4].t[2]};
    const double z6[3] = {L[4].R[0][2], L[4].R[1][2], L[4].R[2][2]};
    const Fourteen left = fourteen(chain2(L[2], L[3], o6, true), chain2(L[2], L[3], z6, false));
    // Right: L12^-1 Rz(-q2) L01^-1 Rz(-q1) (G' origin, G' z): angles -q2 (outer), -q1 (inner).
    const double og[3] = {L[5].t[0], L[5].t[1], L[5].t[2]};
    const double zg[3] = {L[5].R[0][2], L[5].R[1][2], L[5].R[2][2]};
    const Rigid K1 = inverse(L[1]), K2 = inverse(L[0]);
    const Fourteen right = fourteen(chain2(K1, K2, og, true), chain2(K1, K2, zg, false));
    P0.setZero();
    Pc.setZero();
    Ps.setZero();
    int row = 0;
    auto right_row = [&](const Bi& b) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (i || j) Q(row, 3 * i + j - 1) = b.k[i][j];
      P0(row, 0) -= b.k[0][0];
    };
    auto set = [](Eigen::Matrix<double, 14, 9>& M, int r, const Bi& a, double sign) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(r, 3 * i + j) += sign * a.k[i][j];
    };
    auto vec = [&](const BiVec& a, const BiVec& b) {
      // Rz(q3) a = b: x: c3 ax - s3 ay; y: s3 ax + c3 ay; z: az.
      set(Pc, row, a.v[0], 1), set(Ps, row, a.v[1], -1), right_row(b.v[0]), ++row;
      set(Pc, row, a.v[1], 1), set(Ps, row, a.v[0], 1), right_row(b.v[1]), ++row;
      set(P0, row, a.v[2], 1), right_row(b.v[2]), ++row;
    };
    vec(left.p, right.p);
    vec(left.l, right.l);
    vec(left.pxl, right.pxl);
    vec(left.refl, right.refl);
    set(P0, row, left.pp, 1), right_row(right.pp), ++row;
    set(P0, row, left.pl, 1), right_row(right.pl), ++row;
    qr.compute(Q);
    const Eigen::Matrix<double, 14, 14> H = qr.householderQ();
    const Eigen::Matrix<double, 6, 14> N = H.rightCols<6>().transpose();
    R0 = N * P0;
    Rc = N * Pc;
    Rs = N * Ps;
  }

  // Sigma's coefficient of y^e (e = 2, 1, 0) for the shift (cd, sd) = (cos, sin) of delta.
  void sigma(double cd, double sd, Mat12& A, Mat12& B, Mat12& C) const {
    const Eigen::Matrix<double, 6, 9> a = R0 - cd * Rc - sd * Rs, b = 2 * (cd * Rs - sd * Rc),
                                      c = R0 + cd * Rc + sd * Rs;
    expand(a, A);
    expand(b, B);
    expand(c, C);
  }
  // Six rows in {1, c4, s4} x {1, c5, s5} to twelve in x4^u x5^w (u 0..3, w 0..2; column 3u + w):
  // each row times (1 + x4^2)(1 + x5^2), and again times x4.
  static void expand(const Eigen::Matrix<double, 6, 9>& R, Mat12& out) {
    out.setZero();
    for (int r = 0; r < 6; ++r)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double v = R(r, 3 * i + j);
          if (v == 0) continue;
          for (int u = 0; u < 3; ++u)
            for (int w = 0; w < 3; ++w) {
              const double k = v * kHalf[i][u] * kHalf[j][w];
              out(r, 3 * u + w) += k;
              out(r + 6, 3 * (u + 1) + w) += k;
            }
        }
  }
};

// The ratio of the smallest to the largest pivot of A's partial-pivot LU (a cheap condition
// measure; 0 where A is singular).
inline double pivot_ratio(const Eigen::PartialPivLU<Mat12>& lu) {
  const auto d = lu.matrixLU().diagonal().cwiseAbs();
  const double mx = d.maxCoeff();
  return mx > 0 ? d.minCoeff() / mx : 0.0;
}

// The angle q with tan(q / 2) = a / b (b = 0: q = pi).
inline double half_angle(double a, double b) {
  return 2 * std::atan2(b < 0 ? -a : a, std::fabs(b));
}

// Q's conditioning on this chain: the ratio of the smallest to the largest diagonal entry of
// its R factor (0 where Q has rank below 8: that chain's elimination loses solutions).
inline double q_ratio(const Solver& sv) {
  const auto d = sv.qr.matrixQR().diagonal().cwiseAbs();
  const double mx = d.maxCoeff();
  return mx > 0 ? d.minCoeff() / mx : 0.0;
}

// Every candidate of one chain (Problem P) to col.add(angles of P's joints), as Angle<double>.
template <class Col>
inline void solve(const Solver& sv, Col& col) {
  // delta: the best conditioned leading matrix of a few shifts.
  Mat12 A, B, C;
  Eigen::PartialPivLU<Mat12> lu;
  double best = -1, cd = 1, sd = 0;
  constexpr int kShifts = 4;
  for (int k = 0; k < kShifts; ++k) {
    const double d = 0.4 + 2 * 3.14159265358979323846 * k / kShifts;
    Mat12 a, b, c;
    sv.sigma(std::cos(d), std::sin(d), a, b, c);
    lu.compute(a);
    const double ratio = pivot_ratio(lu);
    if (ratio > best) {
      best = ratio;
      cd = std::cos(d), sd = std::sin(d);
      A = a, B = b, C = c;
    }
    if (ratio > 1e-3) break;
  }
  lu.compute(A);
  Mat24 Cm;
  Cm.setZero();
  Cm.topRightCorner<12, 12>().setIdentity();
  Cm.bottomLeftCorner<12, 12>() = -lu.solve(C);
  Cm.bottomRightCorner<12, 12>() = -lu.solve(B);
  Eigen::EigenSolver<Mat24> es(Cm, true);
  if (es.info() != Eigen::Success) return;
  const auto& values = es.eigenvalues();
  const auto& vectors = es.eigenvectors();
  for (int e = 0; e < 24; ++e) {
    const std::complex<double> lam = values(e);
    if (std::abs(lam.imag()) > 1e-3 * (1 + std::abs(lam))) continue;  // complex, or y = +-i
    const double y = lam.real();
    const double t3 = std::atan2(sd, cd) + 2 * std::atan(y);
    const double c3 = std::cos(t3), s3 = std::sin(t3);
    // The monomials x4^u x5^w at 3u + w (top half of the eigenvector; the bottom is y times it).
    Eigen::Matrix<std::complex<double>, 12, 1> m = vectors.col(e).head<12>();
    if (std::abs(y) > 1) m = vectors.col(e).tail<12>();
    // Made real by its largest entry; then x4 = m(u + 1, w) / m(u, w) and x5 = m(u, w + 1) / m(u,
    // w) from the pair of largest norm (an angle by half-angle atan2, so x = infinity is q = pi).
    int top = 0;
    for (int k = 1; k < 12; ++k)
      if (std::abs(m(k)) > std::abs(m(top))) top = k;
    const Eigen::Matrix<double, 12, 1> r = (m / m(top)).real();
    double big4 = -1, big5 = -1, t4 = 0, t5 = 0;
    for (int u = 0; u < 4; ++u)
      for (int w = 0; w < 3; ++w) {
        const double b = r(3 * u + w);
        if (u < 3) {
          const double a = r(3 * (u + 1) + w), size = a * a + b * b;
          if (size > big4) big4 = size, t4 = half_angle(a, b);
        }
        if (w < 2) {
          const double a = r(3 * u + w + 1), size = a * a + b * b;
          if (size > big5) big5 = size, t5 = half_angle(a, b);
        }
      }
    const double c4 = std::cos(t4), s4 = std::sin(t4), c5 = std::cos(t5), s5 = std::sin(t5);
    const double b4[3] = {1, c4, s4}, b5[3] = {1, c5, s5};
    Eigen::Matrix<double, 9, 1> m45;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m45(3 * i + j) = b4[i] * b5[j];
    const Eigen::Matrix<double, 14, 1> rhs = (sv.P0 + c3 * sv.Pc + s3 * sv.Ps) * m45;
    const Eigen::Matrix<double, 8, 1> m12 = sv.qr.solve(rhs);
    // m12 = products of {1, cos(-q2), sin(-q2)} x {1, cos(-q1), sin(-q1)} without the constant.
    const double t1 = -std::atan2(m12(1), m12(0)), t2 = -std::atan2(m12(5), m12(2));
    // q6 from the closure: Rz(q6) = (Rz(q1) L01 ... L45)^-1 G'.
    const double t[5] = {t1, t2, t3, t4, t5};
    Rigid Hc = rot_z(std::cos(t1), std::sin(t1));
    for (int j = 0; j < 5; ++j) {
      Hc = compose(Hc, sv.L[j]);
      if (j + 1 < 5) Hc = compose(Hc, rot_z(std::cos(t[j + 1]), std::sin(t[j + 1])));
    }
    const Rigid R6 = compose(inverse(Hc), sv.L[5]);
    const double t6 = std::atan2(R6.R[1][0], R6.R[0][0]);
    const double ts[6] = {t1, t2, t3, t4, t5, t6};
    ik_detail::Angle<double> x[6];
    for (int i = 0; i < 6; ++i) x[(sv.shift + i) % 6] = ik_detail::angle_of(ts[i]);
    col.add(x);
  }
}

// A candidate in the arm's joint order: polished by Gauss-Newton on the arm's forward() and
// jacobian() (a few steps at most, while they halve the residual), then handed to the
// closed-form Collector, which checks it, wraps it and keeps it once.
template <class S, class Col, class Fk, class Jac>
struct Polisher {
  const S* T;
  Fk& fk;
  Jac& jac;
  Col& col;
  int n = 0;
  void add(const ik_detail::Angle<double>* c) {
    S x[6], F[16];
    for (int k = 0; k < 6; ++k) x[k] = S(c[k].t);
    S err = ik_detail::pose_residual(T, fk, x, F);
    for (int it = 0; it < 4 && err > S(16) * ik_detail::eps<S>(); ++it) {
      const S before = err;
      err = ik_detail::polish(T, fk, jac, x, err);
      if (!(err < S(0.5) * before)) break;
    }
    ik_detail::Angle<S> a[6];
    for (int k = 0; k < 6; ++k) a[k] = ik_detail::angle_of(x[k]);
    col.add(a);
    n = col.n;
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
// where Q is rank-deficient there.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_general_6r(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                       Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  using namespace ik6r;
  double Td[16];
  for (int k = 0; k < 16; ++k) Td[k] = double(T[k]);
  const ik_detail::Problem<double> P = ik_problem<double>(h, o, M, Td);
  using Col = ik_detail::Collector<S, Fk, Jac, FkTrig>;
  Col col{T, fk, jac, fk_trig, q, 0, capacity};
  Polisher<S, Col, Fk, Jac> pol{T, fk, jac, col};
  Rigid C[6];
  Solver::loop_links(P, C);
  int order[6] = {0, 1, 2, 3, 4, 5};
  double score[6];
  for (int k = 0; k < 6; ++k) score[k] = Solver::generality(C[k]);
  for (int i = 1; i < 6; ++i)  // by generality, joint 1 first among equals
    for (int j = i; j > 0 && score[order[j]] > score[order[j - 1]]; --j) {
      const int tmp = order[j];
      order[j] = order[j - 1];
      order[j - 1] = tmp;
    }
  Solver sv;
  for (int i = 0; i < 6; ++i) {
    sv.build(C, order[i]);
    if (q_ratio(sv) > 1e-9) break;
  }
  solve(sv, pol);
  return col.n;
}

}  // namespace kinegen::runtime
