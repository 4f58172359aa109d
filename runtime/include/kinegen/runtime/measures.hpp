// Numeric measures of a Jacobian used to judge singularity claims: the SVD-based ones are the
// trustworthy reference, the determinant is what generated det_jacobian() is compared against.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace kinegen::runtime {

// Smallest singular value (of min(rows, cols) values); 0 for an empty matrix.
inline double sigma_min(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return 0.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  return svd.singularValues().minCoeff();
}

// Number of singular values above rel_tol * sigma_max (relative, so that it does not depend on
// the unit of length the table happens to use) and above abs_tol: a J that is exactly zero but
// evaluated in floating point (cos(pi/2) = 6e-17) is round-off only, and has rank 0, not full.
inline int numeric_rank(const Eigen::MatrixXd& m, double rel_tol = 1e-9, double abs_tol = 1e-12) {
  if (m.size() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const Eigen::VectorXd& s = svd.singularValues();
  const double threshold = std::max(rel_tol * s.maxCoeff(), abs_tol);
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s(i) > threshold) ++rank;
  }
  return rank;
}

// Full pivoting rather than partial: near the singular configurations this library exists to
// check, it keeps the tiny determinant accurate instead of amplifying an early bad pivot.
inline double determinant(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("determinant: matrix is not square");
  if (m.size() == 0) return 1.0;
  return Eigen::FullPivLU<Eigen::MatrixXd>(m).determinant();
}

}  // namespace kinegen::runtime
