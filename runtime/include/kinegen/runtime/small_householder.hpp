// Householder QR of a small fixed-size matrix, real or complex, for the general 6R solver: Q's QR
// (Solver::factor, 14 x 8) and the deflation's kernels
// (kinegen/runtime/ik_general_6r_deflation.hpp, 6 x 9 complex and 6 x 4, 12 x 4 real): the first
// few steps only, with or without column pivoting, and the orthogonal factor's columns one at a
// time. Hand-written because at these sizes Eigen's general-size blocked kernels and forming the
// whole factor cost several times the arithmetic.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <utility>

namespace kinegen::runtime::small_qr {

inline double conj(double x) { return x; }
inline std::complex<double> conj(const std::complex<double>& x) { return std::conj(x); }
inline double abs2(double x) { return x * x; }
inline double abs2(const std::complex<double>& x) { return std::norm(x); }
// x / |x| (1 for x = 0).
inline double phase(double x) { return x < 0 ? -1.0 : 1.0; }
inline std::complex<double> phase(const std::complex<double>& x) {
  const double a = std::abs(x);
  return a > 0 ? x / a : std::complex<double>(1);
}

// Q^H A = R for the first `steps` columns (pivoted: each step on the remaining column of largest
// norm), Q = H_0 ... H_{steps-1}, H_k = I - f_k u_k u_k^H on rows k .. M - 1, H_k x = beta_k e_k
// with beta_k = -phase(x_k) |x| (no cancellation in u_k's first entry).
template <class T, int M, int N>
struct HouseholderSteps {
  T a[N][M] = {};        // the columns, reflected in place (column-major): R in a[c][0 .. c]
  T u[N][M] = {};        // u_k on rows k .. M - 1
  double f[N] = {};      // 2 / (u_k^H u_k); 0 where the column was already zero
  double rdiag[N] = {};  // |beta_k|, R's diagonal in magnitude
  int perm[N] = {};      // column k of the reduced matrix is A's column perm[k]
  int steps = 0;

  HouseholderSteps() = default;
  HouseholderSteps(const Eigen::Matrix<T, M, N>& A, int steps_, bool pivot) {
    compute(A, steps_, pivot);
  }
  void compute(const Eigen::Matrix<T, M, N>& A, int steps_, bool pivot) {
    steps = steps_;
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < M; ++r) a[c][r] = A(r, c);
    for (int c = 0; c < N; ++c) perm[c] = c;
    for (int k = 0; k < steps; ++k) {
      if (pivot) {
        int best = k;
        double size = -1;
        for (int c = k; c < N; ++c) {
          double s = 0;
          for (int r = k; r < M; ++r) s += abs2(a[c][r]);
          if (s > size) size = s, best = c;
        }
        if (best != k) std::swap(a[k], a[best]), std::swap(perm[k], perm[best]);
      }
      double norm2 = 0;
      for (int r = k; r < M; ++r) norm2 += abs2(a[k][r]);
      const double norm = std::sqrt(norm2);
      rdiag[k] = norm;
      f[k] = 0;
      if (!(norm > 0)) continue;  // f = 0: the identity
      const T beta = -phase(a[k][k]) * norm;
      for (int r = k; r < M; ++r) u[k][r] = a[k][r];
      u[k][k] -= beta;
      double uu = 0;
      for (int r = k; r < M; ++r) uu += abs2(u[k][r]);
      f[k] = 2 / uu;
      a[k][k] = beta;
      for (int r = k + 1; r < M; ++r) a[k][r] = T(0);
      for (int c = k + 1; c < N; ++c) reflect(k, a[c]);
    }
  }

  // x = H_k x (H_k Hermitian: the same applies Q and Q^H step by step).
  void reflect(int k, T* x) const {
    if (f[k] == 0) return;
    T s = T(0);
    for (int r = k; r < M; ++r) s += conj(u[k][r]) * x[r];
    s *= f[k];
    for (int r = k; r < M; ++r) x[r] -= s * u[k][r];
  }

  // Column j of Q: H_0 ... H_{steps-1} e_j.
  Eigen::Matrix<T, M, 1> q_col(int j) const {
    T x[M] = {};
    x[j] = T(1);
    for (int k = steps - 1; k >= 0; --k) reflect(k, x);
    Eigen::Matrix<T, M, 1> out;
    for (int r = 0; r < M; ++r) out(r) = x[r];
    return out;
  }
};

}  // namespace kinegen::runtime::small_qr
