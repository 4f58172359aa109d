// The general 6R solver's eigenproblem (kinegen/runtime/ik_general_6r.hpp): the real eigenvalues
// of a small dense matrix and their eigenvectors, by a fixed-size Householder Hessenberg reduction,
// Francis double-shift QR for the eigenvalues only and inverse iteration on the Hessenberg form for
// the vectors of the real ones (typically 2 to 8 of 16 are real; only those give solutions).
// Eigen's EigenSolver computes the Schur vectors and every eigenvector, which cost three times the
// eigenvalues, and its general-size block kernels dominate at this size. Inverse iteration cannot
// separate two nearly equal eigenvalues (its vector is then a mixture, which back-substitution
// turns into one solution of the two), so such a matrix goes to Eigen's solver.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace kinegen::runtime::ik6r {

template <int N>
struct RealEigen {
  static_assert(N >= 3);
  // Column-major like Eigen: a(r, c) = a_[c][r].
  double hess[N][N] = {};  // the Hessenberg form of A / scale
  double ess[N][N] = {};   // reflector k: (1, ess[k][k + 2 .. N - 1]) acting on rows k + 1 .. N - 1
  double tau[N] = {};
  double scale = 1;
  double wr[N] = {}, wi[N] = {};  // the eigenvalues (of A, not of A / scale)
  bool ok = false;

  explicit RealEigen(const Eigen::Matrix<double, N, N>& A) {
    scale = A.cwiseAbs().maxCoeff();
    if (!(scale > 0) || !std::isfinite(scale)) return;
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) hess[c][r] = A(r, c) / scale;
    hessenberg();
    double t[N][N];
    std::copy(&hess[0][0], &hess[0][0] + N * N, &t[0][0]);
    ok = francis(t);
    for (int k = 0; k < N; ++k) wr[k] *= scale, wi[k] *= scale;
  }

  // The eigenvectors of B real eigenvalues lambda[i] (of wr with wi = 0, or the real part
  // of a nearly real pair) at once, normalized to unit length, to x[i]: one step of inverse
  // iteration on the Hessenberg form. lambda is accurate to rounding, so the step amplifies its
  // eigenvector over every other by the gap over eps |A|: at the relative gap of 1e-4 that
  // real_eigenpairs() requires, what is left of the others is below 1e-11, which the Gauss-Newton
  // polish removes. cond[i]: the eigenvalue's reciprocal condition |y^T x| / (|y| |x|) (y the
  // left eigenvector, by the same LU transposed); its rounding error is about eps |A| over it.
  // The steps for one eigenvalue form long chains of dependent operations (the LU's pivots, the
  // triangular solves, the reflectors back); the batch runs kBatch of them side by side, the
  // innermost index the eigenvalue, so that their chains overlap. Each eigenvalue gets the same
  // operations as alone.
  template <int B>
  void vectors(const double (&lambda)[B], double (*x)[N], double (&cond)[B]) const {
    double mu[B], norm[B] = {};
    for (int i = 0; i < B; ++i) mu[i] = lambda[i] / scale;
    // Partial-pivot LU of hess - mu I: the row swaps only ever pair k with k + 1.
    // Column-major, upper triangular after the elimination; below the subdiagonal never read
    // (zero in the Hessenberg form, and the elimination only touches rows k and k + 1 of
    // columns c >= k).
    double u[N][N][B];
    double l[N][B] = {};
    bool swapped[N][B] = {};
    for (int c = 0; c < N; ++c)
      for (int r = 0; r <= std::min(N - 1, c + 1); ++r)
        for (int i = 0; i < B; ++i) {
          u[c][r][i] = hess[c][r] - (r == c ? mu[i] : 0.0);
          norm[i] = std::max(norm[i], std::fabs(u[c][r][i]));
        }
    // A pivot of exactly zero (lambda an eigenvalue to the last bit) is replaced by a tiny one, as
    // LAPACK's hein does: the solve then returns the eigenvector, scaled up.
    double tiny[B];
    for (int i = 0; i < B; ++i)
      tiny[i] = std::max(norm[i], 1.0) * std::numeric_limits<double>::epsilon();
    for (int k = 0; k + 1 < N; ++k) {
      for (int i = 0; i < B; ++i) swapped[k][i] = std::fabs(u[k][k + 1][i]) > std::fabs(u[k][k][i]);
      for (int c = k; c < N; ++c)
        for (int i = 0; i < B; ++i) {
          const double a = u[c][k][i], b = u[c][k + 1][i];
          u[c][k][i] = swapped[k][i] ? b : a;
          u[c][k + 1][i] = swapped[k][i] ? a : b;
        }
      for (int i = 0; i < B; ++i) {
        if (u[k][k][i] == 0) u[k][k][i] = tiny[i];
        l[k][i] = u[k][k + 1][i] / u[k][k][i];
        u[k][k + 1][i] = 0;
      }
      for (int c = k + 1; c < N; ++c)
        for (int i = 0; i < B; ++i) u[c][k + 1][i] -= l[k][i] * u[c][k][i];
    }
    for (int i = 0; i < B; ++i)
      if (u[N - 1][N - 1][i] == 0) u[N - 1][N - 1][i] = tiny[i];
    // The pivots' reciprocals, independent of each other: the two solves below then have no
    // division in their chains of dependent steps.
    double pinv[N][B];
    for (int k = 0; k < N; ++k)
      for (int i = 0; i < B; ++i) pinv[k][i] = 1 / u[k][k][i];
    // U z = 1 (L^-1 1 would be as good a start), column by column.
    double z[N][B];
    for (int r = 0; r < N; ++r)
      for (int i = 0; i < B; ++i) z[r][i] = 1;
    for (int c = N - 1; c >= 0; --c) {
      for (int i = 0; i < B; ++i) z[c][i] *= pinv[c][i];
      for (int r = 0; r < c; ++r)
        for (int i = 0; i < B; ++i) z[r][i] -= u[c][r][i] * z[c][i];
    }
    // The left vector: (hess - mu I)^T y = 1 is U^T w = 1, then y = E_0^T ... E_{N-2}^T w with
    // E_k = L_k P_k the k-th elimination step.
    double y[N][B];
    for (int k = 0; k < N; ++k) {
      double s[B];
      for (int i = 0; i < B; ++i) s[i] = 1;
      for (int r = 0; r < k; ++r)
        for (int i = 0; i < B; ++i) s[i] -= u[k][r][i] * y[r][i];
      for (int i = 0; i < B; ++i) y[k][i] = s[i] * pinv[k][i];
    }
    for (int k = N - 2; k >= 0; --k)
      for (int i = 0; i < B; ++i) {
        y[k][i] -= l[k][i] * y[k + 1][i];
        const double a = y[k][i], b = y[k + 1][i];
        y[k][i] = swapped[k][i] ? b : a;
        y[k + 1][i] = swapped[k][i] ? a : b;
      }
    double yx[B] = {}, yy[B] = {}, zz[B] = {};
    for (int r = 0; r < N; ++r)
      for (int i = 0; i < B; ++i)
        yx[i] += y[r][i] * z[r][i], yy[i] += y[r][i] * y[r][i], zz[i] += z[r][i] * z[r][i];
    for (int i = 0; i < B; ++i)
      cond[i] = yy[i] > 0 && zz[i] > 0 && std::isfinite(yy[i] * zz[i])
                    ? std::fabs(yx[i]) / std::sqrt(yy[i] * zz[i])
                    : 0.0;
    // Back to A's basis: x = H_0 H_1 ... H_{N-3} z.
    for (int k = N - 3; k >= 0; --k) {
      if (tau[k] == 0) continue;
      double s[B];
      for (int i = 0; i < B; ++i) s[i] = z[k + 1][i];
      for (int r = k + 2; r < N; ++r)
        for (int i = 0; i < B; ++i) s[i] += ess[k][r] * z[r][i];
      for (int i = 0; i < B; ++i) s[i] *= tau[k], z[k + 1][i] -= s[i];
      for (int r = k + 2; r < N; ++r)
        for (int i = 0; i < B; ++i) z[r][i] -= s[i] * ess[k][r];
    }
    double n2[B] = {};
    for (int r = 0; r < N; ++r)
      for (int i = 0; i < B; ++i) n2[i] += z[r][i] * z[r][i];
    for (int i = 0; i < B; ++i) {
      const double inv = n2[i] > 0 ? 1 / std::sqrt(n2[i]) : 1.0;
      for (int r = 0; r < N; ++r) x[i][r] = z[r][i] * inv;
    }
  }

 private:
  // Householder reflectors as Eigen's makeHouseholder: (I - tau v v^T) x = (beta, 0, ...).
  void hessenberg() {
    for (int k = 0; k + 2 < N; ++k) {
      double* col = hess[k];
      const double c0 = col[k + 1];
      double tail = 0;
      for (int r = k + 2; r < N; ++r) tail += col[r] * col[r];
      if (tail <= std::numeric_limits<double>::min()) continue;  // tau[k] = 0
      double beta = std::sqrt(c0 * c0 + tail);
      if (c0 >= 0) beta = -beta;
      double* v = ess[k];
      const double inv = 1 / (c0 - beta);
      for (int r = k + 2; r < N; ++r) v[r] = col[r] * inv, col[r] = 0;
      tau[k] = (beta - c0) / beta;
      col[k + 1] = beta;
      // From the left on columns k + 1 ..: each column c -= tau (v . c) v.
      for (int c = k + 1; c < N; ++c) {
        double* a = hess[c];
        double s = a[k + 1];
        for (int r = k + 2; r < N; ++r) s += v[r] * a[r];
        s *= tau[k];
        a[k + 1] -= s;
        for (int r = k + 2; r < N; ++r) a[r] -= s * v[r];
      }
      // From the right on every row: w = A v, then A -= tau w v^T (column by column, contiguous).
      double w[N];
      for (int r = 0; r < N; ++r) w[r] = hess[k + 1][r];
      for (int c = k + 2; c < N; ++c)
        for (int r = 0; r < N; ++r) w[r] += hess[c][r] * v[c];
      for (int r = 0; r < N; ++r) hess[k + 1][r] -= tau[k] * w[r];
      for (int c = k + 2; c < N; ++c)
        for (int r = 0; r < N; ++r) hess[c][r] -= tau[k] * v[c] * w[r];
    }
  }

  // Eigen's RealSchur iteration (from EISPACK's hqr: the same deflation test, shifts and
  // exceptional shifts) without the Schur vectors and, as LAPACK's dlahqr does when only
  // eigenvalues are wanted, updating only the active block [il, iu] (the rest of the Schur form
  // is never read).
  bool francis(double (&t)[N][N]) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    double norm = 0;
    for (int c = 0; c < N; ++c)
      for (int r = 0; r <= std::min(N - 1, c + 1); ++r) norm += std::fabs(t[c][r]);
    if (norm == 0) {
      return true;  // all eigenvalues 0 (wr, wi zero)
    }
    const double zero = std::max(norm * eps * eps, std::numeric_limits<double>::min());
    const int max_iter = 40 * N;
    int iu = N - 1, iter = 0, total = 0;
    double exshift = 0;
    while (iu >= 0) {
      int il = iu;
      while (il > 0) {
        const double s =
            std::max((std::fabs(t[il - 1][il - 1]) + std::fabs(t[il][il])) * eps, zero);
        if (std::fabs(t[il - 1][il]) <= s) break;
        --il;
      }
      if (il == iu) {
        wr[iu] = t[iu][iu] + exshift, wi[iu] = 0;
        --iu, iter = 0;
      } else if (il == iu - 1) {
        split_two(t, iu, exshift);
        iu -= 2, iter = 0;
      } else {
        double shift[3];
        compute_shift(t, iu, iter, exshift, shift);
        ++iter;
        if (++total > max_iter) return false;
        double v[3];
        int im;
        for (im = iu - 2; im >= il; --im) {
          const double tmm = t[im][im], r = shift[0] - tmm, s = shift[1] - tmm;
          v[0] = (r * s - shift[2]) / t[im][im + 1] + t[im + 1][im];
          v[1] = t[im + 1][im + 1] - tmm - r - s;
          v[2] = t[im + 1][im + 2];
          if (im == il) break;
          const double lhs = t[im - 1][im] * (std::fabs(v[1]) + std::fabs(v[2]));
          const double rhs =
              v[0] * (std::fabs(t[im - 1][im - 1]) + std::fabs(tmm) + std::fabs(t[im + 1][im + 1]));
          if (std::fabs(lhs) < eps * rhs) break;
        }
        francis_step(t, il, im, iu, v);
      }
    }
    return true;
  }

  void split_two(double (&t)[N][N], int iu, double exshift) {
    const double a = t[iu - 1][iu - 1], b = t[iu][iu - 1], c = t[iu - 1][iu], d = t[iu][iu];
    const double p = 0.5 * (a - d), q = p * p + b * c;
    if (q >= 0) {
      // Two real eigenvalues: the larger one in magnitude by the stable formula, the other from
      // the determinant (as hqr does).
      const double z = p + std::copysign(std::sqrt(q), p);
      const double x = d + exshift;
      wr[iu - 1] = x + z;
      wr[iu] = z != 0 ? x - b * c / z : x + z;
      wi[iu - 1] = wi[iu] = 0;
    } else {
      const double z = std::sqrt(-q);
      wr[iu - 1] = wr[iu] = d + p + exshift;
      wi[iu - 1] = z, wi[iu] = -z;
    }
  }

  static void compute_shift(double (&t)[N][N], int iu, int iter, double& exshift,
                            double (&shift)[3]) {
    shift[0] = t[iu][iu];
    shift[1] = t[iu - 1][iu - 1];
    shift[2] = t[iu - 1][iu] * t[iu][iu - 1];
    if (iter == 10) {
      exshift += shift[0];
      for (int i = 0; i <= iu; ++i) t[i][i] -= shift[0];
      const double s = std::fabs(t[iu - 1][iu]) + std::fabs(t[iu - 2][iu - 1]);
      shift[0] = shift[1] = 0.75 * s;
      shift[2] = -0.4375 * s * s;
    }
    if (iter == 30) {
      double s = (shift[1] - shift[0]) / 2;
      s = s * s + shift[2];
      if (s > 0) {
        s = std::sqrt(s);
        if (shift[1] < shift[0]) s = -s;
        s = s + (shift[1] - shift[0]) / 2;
        s = shift[0] - shift[2] / s;
        exshift += s;
        for (int i = 0; i <= iu; ++i) t[i][i] -= s;
        shift[0] = shift[1] = shift[2] = 0.964;
      }
    }
  }

  // One implicit double-shift step on rows and columns il .. iu, bulge chased from im.
  static void francis_step(double (&t)[N][N], int il, int im, int iu, const double (&first)[3]) {
    for (int k = im; k <= iu - 2; ++k) {
      const bool first_iter = k == im;
      double v0 = first_iter ? first[0] : t[k - 1][k];
      double v1 = first_iter ? first[1] : t[k - 1][k + 1];
      double v2 = first_iter ? first[2] : t[k - 1][k + 2];
      const double tail = v1 * v1 + v2 * v2;
      if (tail <= std::numeric_limits<double>::min()) continue;  // beta = v0, nothing to do
      double beta = std::sqrt(v0 * v0 + tail);
      if (v0 >= 0) beta = -beta;
      // One division for the reflector's two entries (the chase waits on each step's reflector).
      const double inv = 1 / (v0 - beta);
      const double e1 = v1 * inv, e2 = v2 * inv, tau = (beta - v0) / beta;
      if (first_iter && k > il)
        t[k - 1][k] = -t[k - 1][k];
      else if (!first_iter) {
        t[k - 1][k] = beta;
        t[k - 1][k + 1] = t[k - 1][k + 2] = 0;
      }
      for (int c = k; c <= iu; ++c) {
        double* a = t[c];
        const double s = tau * (a[k] + e1 * a[k + 1] + e2 * a[k + 2]);
        a[k] -= s, a[k + 1] -= s * e1, a[k + 2] -= s * e2;
      }
      const int rmax = std::min(iu, k + 3);
      double* c0 = t[k];
      double* c1 = t[k + 1];
      double* c2 = t[k + 2];
      for (int r = il; r <= rmax; ++r) {
        const double s = tau * (c0[r] + e1 * c1[r] + e2 * c2[r]);
        c0[r] -= s, c1[r] -= s * e1, c2[r] -= s * e2;
      }
    }
    {
      const double v0 = t[iu - 2][iu - 1], v1 = t[iu - 2][iu];
      const double tail = v1 * v1;
      if (tail > std::numeric_limits<double>::min()) {
        double beta = std::sqrt(v0 * v0 + tail);
        if (v0 >= 0) beta = -beta;
        const double e1 = v1 / (v0 - beta), tau = (beta - v0) / beta;
        t[iu - 2][iu - 1] = beta;
        t[iu - 2][iu] = 0;
        for (int c = iu - 1; c <= iu; ++c) {
          double* a = t[c];
          const double s = tau * (a[iu - 1] + e1 * a[iu]);
          a[iu - 1] -= s, a[iu] -= s * e1;
        }
        for (int r = il; r <= iu; ++r) {
          const double s = tau * (t[iu - 1][r] + e1 * t[iu][r]);
          t[iu - 1][r] -= s, t[iu][r] -= s * e1;
        }
      }
    }
    for (int i = im + 2; i <= iu; ++i) {
      t[i - 2][i] = 0;
      if (i > im + 2) t[i - 3][i] = 0;
    }
  }
};

// An eigenvalue re + i im taken as real: |im| <= 1e-3 (1 + |lambda|), a real root that rounding
// may have split into a pair.
inline bool is_real(double re, double im) {
  return std::fabs(im) <= 1e-3 * (1 + std::sqrt(re * re + im * im));
}

// Calls f(lambda, x) for each real eigenvalue lambda of A (or nearly real, is_real()) with an
// eigenvector x (N doubles; scale and sign arbitrary). False where the QR iteration did not
// converge.
template <int N, class F>
inline bool real_eigenpairs(const Eigen::Matrix<double, N, N>& A, F&& f) {
  const RealEigen<N> es(A);
  if (!es.ok) return false;
  // Two eigenvalues closer than kCluster (relative) share their vectors' directions too much for
  // inverse iteration (its error grows as the inverse square of the gap for a near-double root),
  // and so does an eigenvalue of reciprocal condition below kMinCond (a near-defective cluster:
  // on the Jaco-like arm of the tests four real roots within 3e-3, their vectors ill-determined;
  // on random arms 1 pose in 2000). Those matrices go to Eigen's solver, whose vectors the
  // solver was tested with.
  constexpr double kCluster = 1e-4, kMinCond = 1e-6;
  bool clustered = false;
  for (int e = 0; e < N && !clustered; ++e) {
    if (!is_real(es.wr[e], es.wi[e])) continue;
    const double size = 1 + std::sqrt(es.wr[e] * es.wr[e] + es.wi[e] * es.wi[e]);
    const double limit = kCluster * kCluster * size * size;  // distances compared squared
    for (int g = 0; g < N && !clustered; ++g) {
      const double dr = es.wr[e] - es.wr[g], di = es.wi[e] - es.wi[g];
      clustered = g != e && dr * dr + di * di < limit;
    }
  }
  if (!clustered) {
    int lam[N], n = 0;
    for (int e = 0; e < N; ++e)
      if (is_real(es.wr[e], es.wi[e])) lam[n++] = e;
    // In batches of four, the rest in pairs (the last one padded with its first eigenvalue).
    double x[N + 1][N];
    auto batch = [&]<int B>(int k0) {
      double lb[B], cond[B];
      for (int i = 0; i < B; ++i) lb[i] = es.wr[lam[k0 + i < n ? k0 + i : k0]];
      es.template vectors<B>(lb, x + k0, cond);
      for (int i = 0; i < B && k0 + i < n; ++i) clustered = clustered || !(cond[i] > kMinCond);
    };
    int k0 = 0;
    for (; k0 + 4 <= n && !clustered; k0 += 4) batch.template operator()<4>(k0);
    for (; k0 < n && !clustered; k0 += 2) batch.template operator()<2>(k0);
    if (!clustered) {
      for (int k = 0; k < n; ++k) f(es.wr[lam[k]], static_cast<const double*>(x[k]));
      return true;
    }
  }
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> full(A, true);
  if (full.info() != Eigen::Success) return false;
  // eigenvectors() returns a temporary: held here, not referred to through a block of it.
  const Eigen::Matrix<std::complex<double>, N, N> vectors = full.eigenvectors();
  for (int e = 0; e < N; ++e) {
    const std::complex<double> lam = full.eigenvalues()(e);
    if (!is_real(lam.real(), lam.imag())) continue;
    // The complex vector made real by its largest entry.
    const auto v = vectors.col(e);
    int top = 0;
    for (int k = 1; k < N; ++k)
      if (std::abs(v(k)) > std::abs(v(top))) top = k;
    double x[N];
    for (int k = 0; k < N; ++k) x[k] = (v(k) / v(top)).real();
    f(lam.real(), static_cast<const double*>(x));
  }
  return true;
}

}  // namespace kinegen::runtime::ik6r
