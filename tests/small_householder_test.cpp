// The general 6R deflation's Householder steps (kinegen/runtime/small_householder.hpp) against
// their definition, checked numerically: Q unitary, Q^H A upper triangular in the columns reduced
// (with the pivoting), |R_kk| as reported, and on a rank-4 matrix (the deflation's case) the last
// columns of Q orthogonal to its range.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <kinegen/runtime/small_householder.hpp>
#include <random>

namespace {

using Cx = std::complex<double>;
using kinegen::runtime::small_qr::HouseholderSteps;

template <class T, int M, int N>
Eigen::Matrix<T, M, M> q_of(const HouseholderSteps<T, M, N>& qr) {
  Eigen::Matrix<T, M, M> Q;
  for (int j = 0; j < M; ++j) Q.col(j) = qr.q_col(j);
  return Q;
}

Eigen::Matrix<Cx, 6, 9> random_complex(std::mt19937_64& rng, int rank) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix<Cx, 6, Eigen::Dynamic> L(6, rank);
  Eigen::Matrix<Cx, Eigen::Dynamic, 9> R(rank, 9);
  for (int i = 0; i < L.size(); ++i) L(i) = Cx(u(rng), u(rng));
  for (int i = 0; i < R.size(); ++i) R(i) = Cx(u(rng), u(rng));
  return L * R;
}

TEST(SmallHouseholder, RankFourComplexKernelIsOrthogonalToTheRange) {
  std::mt19937_64 rng(20261217);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix<Cx, 6, 9> K = random_complex(rng, 4);
    const HouseholderSteps<Cx, 6, 9> qr(K, 4, true);
    const Eigen::Matrix<Cx, 6, 6> Q = q_of(qr);
    EXPECT_LT((Q.adjoint() * Q - Eigen::Matrix<Cx, 6, 6>::Identity()).norm(), 1e-14) << trial;
    // conj(w) for w^T K = 0: Q's last two columns against every column of K.
    const double scale = K.norm();
    EXPECT_LT((Q.rightCols<2>().adjoint() * K).norm(), 1e-13 * scale) << trial;
    // R's diagonal: the pivoted column norms, nonincreasing, the fifth one noise.
    const Eigen::Matrix<Cx, 6, 9> QK = Q.adjoint() * K;
    for (int k = 0; k < 4; ++k) {
      const auto r = QK.col(qr.perm[k]);  // R's column k
      for (int i = k + 1; i < 6; ++i) EXPECT_LT(std::abs(r(i)), 1e-13 * scale) << trial;
      EXPECT_NEAR(std::abs(r(k)), qr.rdiag[k], 1e-13 * scale) << trial;
      if (k > 0) {
        EXPECT_LE(qr.rdiag[k], qr.rdiag[k - 1] * (1 + 1e-12)) << trial;
      }
    }
  }
}

TEST(SmallHouseholder, UnpivotedRealStepsMatchEigensQr) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix<double, 6, 4> S;
    for (int i = 0; i < S.size(); ++i) S(i) = u(rng);
    const int used = 2 + trial % 3;
    const HouseholderSteps<double, 6, 4> qr(S, used, false);
    const Eigen::Matrix<double, 6, 6> Q = q_of(qr);
    EXPECT_LT((Q.transpose() * Q - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 1e-14);
    const Eigen::Matrix<double, 6, 4> R = Q.transpose() * S;
    for (int c = 0; c < used; ++c)
      for (int r = c + 1; r < 6; ++r) EXPECT_NEAR(R(r, c), 0, 1e-14) << trial;
    // The first `used` columns of Q span those of S (Eigen's QR: the same |R_kk|).
    const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 4>> ref(S);
    for (int k = 0; k < used; ++k)
      EXPECT_NEAR(qr.rdiag[k], std::abs(ref.matrixQR()(k, k)), 1e-13) << trial;
  }
}

}  // namespace
