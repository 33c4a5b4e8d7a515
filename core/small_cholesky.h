// Cholesky factorisation and solves for small fixed-size SPD matrices, templated on the
// scalar (double, ceres::Jet), written out so that every loop bound is a compile-time
// constant: at the 6 x 6 of an ADS-B innovation covariance Eigen's LLT and its triangular
// solves dispatch to the blocked dynamic-size kernels, which cost more than the arithmetic.
//
//   S = L L^T, L lower triangular with L_jj > 0 (Golub & Van Loan, 4th ed., Alg. 4.2.2):
//     L_jj = sqrt(S_jj - sum_{k<j} L_jk^2),  L_ij = (S_ij - sum_{k<j} L_ik L_jk) / L_jj.
//   Forward solve L w = y (the whitened innovation), and the right solve X S = B for an
//   n x N matrix B (the Kalman gain K = P H^T S^-1), as two column sweeps:
//     Z L^T = B:  z_j = (b_j - sum_{k<j} L_jk z_k) / L_jj,   j = 0..N-1,
//     X L   = Z:  x_j = (z_j - sum_{k>j} L_kj x_k) / L_jj,   j = N-1..0,
//   each column a contiguous n-vector (vectorised axpy). No inverse is ever formed.
//
// WARNING: only the lower triangle of S is read; a non-positive pivot (S not positive
//          definite, or NaN) makes Factor return false and leaves the factor unusable.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace adsbtrack {

template <typename T, int N>
class SmallCholesky {
 public:
  using Matrix = Eigen::Matrix<T, N, N>;
  using Vector = Eigen::Matrix<T, N, 1>;

  // Factors S; false when a pivot is not > 0 (S not positive definite) or not finite.
  bool Factor(const Matrix& s) {
    using std::sqrt;
    for (int j = 0; j < N; ++j) {
      T pivot = s(j, j);
      for (int k = 0; k < j; ++k) pivot -= l_(j, k) * l_(j, k);
      if (!(pivot > T(0.0))) return false;  // also rejects NaN
      l_(j, j) = sqrt(pivot);
      const T inverse = T(1.0) / l_(j, j);
      inverse_diagonal_(j) = inverse;
      for (int i = j + 1; i < N; ++i) {
        T sum = s(i, j);
        for (int k = 0; k < j; ++k) sum -= l_(i, k) * l_(j, k);
        l_(i, j) = sum * inverse;
      }
    }
    return true;
  }

  // Lower factor; entries above the diagonal are zero.
  const Matrix& matrix_l() const { return l_; }

  // w = L^-1 y, so that y^T S^-1 y = |w|^2.
  Vector SolveLower(const Vector& y) const {
    Vector w;
    for (int j = 0; j < N; ++j) {
      T sum = y(j);
      for (int k = 0; k < j; ++k) sum -= l_(j, k) * w(k);
      w(j) = sum * inverse_diagonal_(j);
    }
    return w;
  }

  // log det S = 2 sum_j log L_jj.
  T LogDeterminant() const {
    using std::log;
    T diagonal_product = T(1.0);
    for (int j = 0; j < N; ++j) diagonal_product *= l_(j, j);
    return T(2.0) * log(diagonal_product);
  }

  // X = B S^-1 for an n x N matrix B (in place).
  template <int Rows>
  void RightSolveInPlace(Eigen::Matrix<T, Rows, N>* b) const {
    for (int j = 0; j < N; ++j) {
      for (int k = 0; k < j; ++k) b->col(j) -= l_(j, k) * b->col(k);
      b->col(j) *= inverse_diagonal_(j);
    }
    for (int j = N - 1; j >= 0; --j) {
      for (int k = j + 1; k < N; ++k) b->col(j) -= l_(k, j) * b->col(k);
      b->col(j) *= inverse_diagonal_(j);
    }
  }

 private:
  Matrix l_ = Matrix::Zero();
  Vector inverse_diagonal_ = Vector::Zero();  // 1 / L_jj: one division per pivot
};

}  // namespace adsbtrack
