// SmallCholesky against Eigen's LLT: factor, solves, log-determinant, and refusal of
// matrices that are not positive definite.
#include "core/small_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

namespace adsbtrack {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

Matrix6d RandomSpd(std::mt19937_64* rng, double condition_scale) {
  std::normal_distribution<double> normal;
  Matrix6d a;
  for (int i = 0; i < 36; ++i) a(i) = normal(*rng);
  Matrix6d s = a * a.transpose();
  s.diagonal().array() += 1e-3;
  // Scale rows/columns apart (metres and metres per second differ by 10^2-10^4 in S).
  Eigen::Matrix<double, 6, 1> scale;
  for (int i = 0; i < 6; ++i) scale(i) = std::pow(condition_scale, i / 5.0);
  return scale.asDiagonal() * s * scale.asDiagonal();
}

TEST(SmallCholesky, MatchesEigenLltOnScaledRandomMatrices) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix6d s = RandomSpd(&rng, trial % 2 == 0 ? 1.0 : 1e4);
    SmallCholesky<double, 6> cholesky;
    ASSERT_TRUE(cholesky.Factor(s));
    const Eigen::LLT<Matrix6d> llt(s);
    const Matrix6d l_eigen = llt.matrixL();
    EXPECT_LT((cholesky.matrix_l() - l_eigen).norm(), 1e-12 * l_eigen.norm()) << trial;

    Eigen::Matrix<double, 6, 1> y;
    for (int i = 0; i < 6; ++i) y(i) = normal(rng);
    const Eigen::Matrix<double, 6, 1> w = cholesky.SolveLower(y);
    EXPECT_NEAR(w.squaredNorm(), y.dot(llt.solve(y)), 1e-9 * (1.0 + w.squaredNorm()));
    EXPECT_NEAR(cholesky.LogDeterminant(), std::log(s.determinant()),
                1e-9 * (1.0 + std::abs(std::log(s.determinant()))));

    Eigen::Matrix<double, 12, 6> b;
    for (int i = 0; i < 72; ++i) b(i) = normal(rng);
    Eigen::Matrix<double, 12, 6> x = b;
    cholesky.RightSolveInPlace(&x);  // x = b s^-1
    EXPECT_LT((x * s - b).norm(), 1e-9 * b.norm() * (1.0 + s.norm())) << trial;
  }
}

TEST(SmallCholesky, RefusesIndefiniteSingularAndNonFiniteMatrices) {
  SmallCholesky<double, 6> cholesky;
  Matrix6d s = Matrix6d::Identity();
  s(3, 3) = -1.0;
  EXPECT_FALSE(cholesky.Factor(s));
  s(3, 3) = 0.0;
  EXPECT_FALSE(cholesky.Factor(s));
  s = Matrix6d::Identity();
  s(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cholesky.Factor(s));
  s = Matrix6d::Identity();
  s(5, 0) = 2.0;  // |off-diagonal| > 1 with unit diagonal: not positive definite
  EXPECT_FALSE(cholesky.Factor(s));
  EXPECT_TRUE(cholesky.Factor(Matrix6d::Identity()));
}

}  // namespace
}  // namespace adsbtrack
