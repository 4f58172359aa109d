// The general 6R solver's deflation (kinegen/runtime/ik_general_6r.hpp): the eight spurious roots
// y = +-i removed from the matrix polynomial before the eigenproblem, which then is 16 x 16.
#pragma once

#include <algorithm>
#include <kinegen/runtime/ik_general_6r_equations.hpp>
#include <kinegen/runtime/small_householder.hpp>
#include <limits>

namespace kinegen::runtime::ik6r {

// The eight spurious roots y = +-i (det Sigma = (1 + y^2)^4 g(y)) removed before the eigenproblem,
// as Manocha and Canny do by shifted QR steps, here by rows. At y = i the six rows Sigma6(y) (in
// {1, c4, s4} x {1, c5, s5}) are 2 e^(-i delta) (Rc + i Rs), of rank at most 4: each vector
// equation's x and y rows agree there up to the factor i. So two left kernel vectors w make
// w^T Sigma6(y) divisible by y - i; the real and imaginary parts of the quotient are two real rows
// of degree 1. A kernel vector that is real (w^T Rc = w^T Rs = 0, as on arms with special twists)
// makes its row divisible by 1 + y^2, a row of degree 0 that removes two columns instead. With the
// rows that complete them the six rows lose (1 + y^2)^2, and the 12 x 12 matrix polynomial (each
// row again times x4) becomes one whose linearization is 16 x 16, not 24 x 24: v = (u, s), m = Z u
// (Z the kernel of the degree-0 rows), s = y A2 m over the rows of degree 2.
struct Deflation {
  int n0 = 0;                     // real kernel vectors (rows of degree 0)
  Eigen::Matrix<double, 6, 6> G;  // rows: n0 real, then Re/Im pairs, then the complement
  Eigen::Matrix<std::complex<double>, 6, 2> w;  // the complex kernel vectors used (2 - n0)
  bool ok = false;
};

// Whether the symmetric positive semidefinite 6 x 6 matrix a has lambda_min > 1e-14 lambda_max
// for certain (a numeric filter before the eigensolver, which decides where this cannot): its
// LDL^T with diagonal pivoting has |L_ij| <= 1, so ||L^-1||^2 <= 459 (the entries of L^-1 are at
// most 2^(i - j - 1)) and lambda_max <= trace <= 36 d_max: lambda_min / lambda_max >=
// d_min / (459 * 36 d_max) > 6e-13 where d_min > 1e-8 d_max.
inline bool clearly_definite(Eigen::Matrix<double, 6, 6> a) {
  double dmax = 0;
  for (int k = 0; k < 6; ++k) {
    int p = k;
    for (int i = k + 1; i < 6; ++i)
      if (a(i, i) > a(p, p)) p = i;
    if (p != k) {
      a.row(k).swap(a.row(p));
      a.col(k).swap(a.col(p));
    }
    const double d = a(k, k);
    if (k == 0) dmax = d;
    if (!(d > 1e-8 * dmax) || !(dmax > 0)) return false;
    for (int i = k + 1; i < 6; ++i) {
      const double l = a(i, k) / d;
      for (int j = k + 1; j < 6; ++j) a(i, j) -= l * a(k, j);
    }
  }
  return true;
}

inline Deflation deflation(const Solver& sv) {
  using Cx = std::complex<double>;
  Deflation d;
  // Real kernel vectors: the kernel of Rc Rc^T + Rs Rs^T (a rank decision only chooses the
  // formulation; a wrong one shows as a failed check below or a polished-away error of the order
  // of the threshold, never as a wrong solution, which the Collector rejects).
  const Eigen::Matrix<double, 6, 6> Gram = sv.Rc * sv.Rc.transpose() + sv.Rs * sv.Rs.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> ge;
  if (!clearly_definite(Gram)) {  // the general arm's case is not: no kernel
    ge.compute(Gram);
    const auto& lam = ge.eigenvalues();  // ascending
    while (d.n0 < 2 && lam(d.n0) < 1e-14 * lam(5)) ++d.n0;
  }
  // The complex kernel (exactly two-dimensional by the structure): w^T K = 0, i.e. conj(w) is
  // orthogonal to K's range, the last two columns of the orthogonal factor of K's pivoted QR
  // (four steps: the rank).
  const Eigen::Matrix<Cx, 6, 9> K = sv.Rc.cast<Cx>() + Cx(0, 1) * sv.Rs.cast<Cx>();
  const small_qr::HouseholderSteps<Cx, 6, 9> kq(K, 4, true);
  Eigen::Matrix<Cx, 6, 2> w;
  for (int j = 0; j < 2; ++j) w.col(j) = kq.q_col(4 + j).conjugate();
  // The rows' span: the n0 real kernel vectors, then Re and Im of the complex ones (4 - n0 columns,
  // zero padded: Q's first columns span S's first columns whatever the padding, so its last
  // 6 - used complete them).
  Eigen::Matrix<double, 6, 4> S = Eigen::Matrix<double, 6, 4>::Zero();
  int cols = 0;
  for (int k = 0; k < d.n0; ++k) S.col(cols++) = ge.eigenvectors().col(k);
  if (d.n0 == 1) {
    // The complex kernel vector least along the real one.
    const Eigen::Matrix<Cx, 6, 1> r = S.col(0).cast<Cx>();
    double size = -1;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Matrix<Cx, 6, 1> v = w.col(k) - r * (r.transpose() * w.col(k))(0);
      if (v.norm() > size) size = v.norm(), w.col(0) = v / v.norm();
    }
  }
  for (int k = 0; k < 2 - d.n0; ++k) {
    S.col(cols++) = w.col(k).real();
    S.col(cols++) = w.col(k).imag();
  }
  const int used = cols;  // 4 - n0
  const small_qr::HouseholderSteps<double, 6, 4> sq(S, used, false);
  double dmin = sq.rdiag[0], dmax = sq.rdiag[0];
  for (int k = 1; k < used; ++k)
    dmin = std::min(dmin, sq.rdiag[k]), dmax = std::max(dmax, sq.rdiag[k]);
  if (!(dmin > 1e-8 * dmax)) return d;
  d.G.leftCols(used) = S.leftCols(used);
  for (int j = used; j < 6; ++j) d.G.col(j) = sq.q_col(j);
  d.w = w;
  d.ok = true;
  return d;
}

// The reduced problem for the shift delta: u's matrix M (16 x 16, eigenvalues the genuine roots
// y), Z (m = Z u), and the pivot ratio of the leading matrix (its conditioning).
struct Reduced {
  Eigen::Matrix<double, 16, 16> M;
  Mat12 Z;  // its first nc columns (the rest zero): fixed size, for Eigen's small-matrix kernels
  int nc = 12;
  double ratio = 0;
};

// The linearization of the reduced rows (in u, NC columns: fixed sizes for each case of n0).
template <int NC>
inline void reduce_tail(const Mat12& AZ, const Mat12& BZ, const Mat12& CZ, const int* deg,
                        Reduced& out) {
  constexpr int NQ = 16 - NC;
  int lin[12], quad[12], nl = 0, nq = 0;
  for (int r = 0; r < 12; ++r) {
    const int dr = deg[r % 6];
    if (dr == 1) lin[nl++] = r;
    if (dr == 2) quad[nq++] = r;
  }
  // y E v + F v = 0, v = (u, s), s = y A_q Z u:
  //   rows l:  y B_l Z u + C_l Z u = 0
  //   rows q:  y (s + B_q Z u) + C_q Z u = 0
  //   s:       y A_q Z u - s = 0
  // E v' = r is Lead u' = (r_l; r_s) with Lead = (B_l Z; A_q Z), s' = r_q - B_q Z u'.
  // Lead X = Fr by partial-pivot LU, row-major, by hand at this fixed size (Eigen's
  // general-size triangular solves cost more than the arithmetic here).
  double lead[NC][NC], X[NC][16] = {};
  for (int k = 0; k < nl; ++k)
    for (int c = 0; c < NC; ++c) lead[k][c] = BZ(lin[k], c), X[k][c] = CZ(lin[k], c);
  for (int k = 0; k < NQ; ++k) {
    for (int c = 0; c < NC; ++c) lead[nl + k][c] = AZ(quad[k], c);
    X[nl + k][NC + k] = -1;
  }
  double pmin = std::numeric_limits<double>::infinity(), pmax = 0;
  for (int k = 0; k < NC; ++k) {
    int p = k;
    for (int r = k + 1; r < NC; ++r)
      if (std::fabs(lead[r][k]) > std::fabs(lead[p][k])) p = r;
    if (p != k) {
      for (int c = 0; c < NC; ++c) std::swap(lead[k][c], lead[p][c]);
      for (int c = 0; c < 16; ++c) std::swap(X[k][c], X[p][c]);
    }
    const double piv = lead[k][k];
    pmin = std::min(pmin, std::fabs(piv)), pmax = std::max(pmax, std::fabs(piv));
    if (piv == 0) {  // singular: this shift is not used (ratio 0)
      out.ratio = 0;
      out.M.setZero();
      return;
    }
    const double inv = 1 / piv;
    for (int r = k + 1; r < NC; ++r) {
      const double f = lead[r][k] * inv;
      for (int c = k + 1; c < NC; ++c) lead[r][c] -= f * lead[k][c];
      for (int c = 0; c < 16; ++c) X[r][c] -= f * X[k][c];
    }
  }
  out.ratio = pmin / pmax;
  for (int k = NC - 1; k >= 0; --k) {
    for (int j = k + 1; j < NC; ++j)
      for (int c = 0; c < 16; ++c) X[k][c] -= lead[k][j] * X[j][c];
    const double inv = 1 / lead[k][k];
    for (int c = 0; c < 16; ++c) X[k][c] *= inv;
  }
  for (int r = 0; r < NC; ++r)
    for (int c = 0; c < 16; ++c) out.M(r, c) = -X[r][c];
  for (int k = 0; k < NQ; ++k) {
    double row[16] = {};
    for (int c = 0; c < NC; ++c) row[c] = -CZ(quad[k], c);
    for (int j = 0; j < NC; ++j) {
      const double b = BZ(quad[k], j);
      for (int c = 0; c < 16; ++c) row[c] += b * X[j][c];
    }
    for (int c = 0; c < 16; ++c) out.M(NC + k, c) = row[c];
  }
}

inline Reduced reduce(const Solver& sv, const Deflation& df, double cd, double sd) {
  using Cx = std::complex<double>;
  Eigen::Matrix<double, 6, 9> a, b, c;
  sv.shifted(cd, sd, a, b, c);
  // Six rows (coefficients of y^2, y, 1) and their degrees.
  Eigen::Matrix<double, 6, 9> ra, rb, rc;
  int deg[6];
  int row = 0;
  for (int k = 0; k < df.n0; ++k, ++row) {
    // r^T Sigma6 = (1 + y^2) r^T R0: the quotient r^T R0.
    ra.row(row).setZero(), rb.row(row).setZero();
    rc.row(row) = df.G.col(row).transpose() * sv.R0;
    deg[row] = 0;
  }
  const Cx I(0, 1);
  for (int k = 0; k < 2 - df.n0; ++k, row += 2) {
    // (alpha y^2 + beta y + gamma) / (y - i) = alpha y + (beta + i alpha).
    const Eigen::Matrix<Cx, 1, 9> alpha = df.w.col(k).transpose() * a.cast<Cx>();
    const Eigen::Matrix<Cx, 1, 9> q0 = df.w.col(k).transpose() * b.cast<Cx>() + I * alpha;
    ra.row(row).setZero(), ra.row(row + 1).setZero();
    rb.row(row) = alpha.real(), rb.row(row + 1) = alpha.imag();
    rc.row(row) = q0.real(), rc.row(row + 1) = q0.imag();
    deg[row] = deg[row + 1] = 1;
  }
  for (; row < 6; ++row) {
    ra.row(row) = df.G.col(row).transpose() * a;
    rb.row(row) = df.G.col(row).transpose() * b;
    rc.row(row) = df.G.col(row).transpose() * c;
    deg[row] = 2;
  }
  Mat12 A12, B12, C12;
  Solver::expand(ra, A12);
  Solver::expand(rb, B12);
  Solver::expand(rc, C12);
  Reduced out;
  // Z: the kernel of the degree-0 rows (expand puts row r at r and r + 6).
  const int n0r = 2 * df.n0;
  out.nc = 12 - n0r;
  if (n0r > 0) {
    Eigen::Matrix<double, 12, 4> C0t = Eigen::Matrix<double, 12, 4>::Zero();  // padded as S
    for (int k = 0; k < df.n0; ++k)
      C0t.col(2 * k) = C12.row(k), C0t.col(2 * k + 1) = C12.row(k + 6);
    const small_qr::HouseholderSteps<double, 12, 4> zq(C0t, n0r, false);
    out.Z.setZero();
    for (int j = 0; j < out.nc; ++j) out.Z.col(j) = zq.q_col(n0r + j);
  } else {
    out.Z.setIdentity();
  }
  // Sigma's columns in u (m = Z u); Z = I without degree-0 rows, the general arm's case.
  Mat12 AZ = A12, BZ = B12, CZ = C12;
  if (n0r > 0) {
    AZ.noalias() = A12.lazyProduct(out.Z);
    BZ.noalias() = B12.lazyProduct(out.Z);
    CZ.noalias() = C12.lazyProduct(out.Z);
  }
  switch (out.nc) {
    case 12:
      reduce_tail<12>(AZ, BZ, CZ, deg, out);
      break;
    case 10:
      reduce_tail<10>(AZ, BZ, CZ, deg, out);
      break;
    default:
      reduce_tail<8>(AZ, BZ, CZ, deg, out);
      break;
  }
  return out;
}

}  // namespace kinegen::runtime::ik6r
