// The Riccati solver's small kernels: factorisations reproduce their matrix, triangular
// solves invert, the checks accept and refuse what they should.
#include "math/dense_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

namespace testbed::math {
namespace {

using Mat4 = Eigen::Matrix4d;

Mat4 RandomSpd(std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Mat4 G;
  for (double& x : G.reshaped()) x = normal(*rng);
  return G * G.transpose() + 0.1 * Mat4::Identity();
}

TEST(DenseKernels, CholeskyAndLdltReproduceTheirMatrix) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Mat4 S = RandomSpd(&rng);
    Mat4 L = Mat4::Zero();
    ASSERT_TRUE(Cholesky(S, &L));
    const Mat4 Ll = L.triangularView<Eigen::Lower>();
    EXPECT_LT((Ll * Ll.transpose() - S).norm(), 1e-13 * S.norm());
    Mat4 U = Mat4::Zero();
    Eigen::Vector4d d;
    ASSERT_TRUE(Ldlt(S, &U, &d));
    const Mat4 Lu = U.triangularView<Eigen::UnitLower>();
    EXPECT_LT((Lu * d.asDiagonal() * Lu.transpose() - S).norm(), 1e-13 * S.norm());
    // ‖R⁻¹‖_F² for R = L·D^{1/2} is trace (RRᵀ)⁻¹ = trace S⁻¹.
    EXPECT_NEAR(InverseSquaredNorm(U, d), S.inverse().trace(), 1e-10 * S.inverse().trace());
  }
}

TEST(DenseKernels, FactorisationsRefuseIndefiniteOrNonFinite) {
  Mat4 S = Mat4::Identity();
  S(2, 2) = -1;
  Mat4 L;
  Eigen::Vector4d d;
  EXPECT_FALSE(Cholesky(S, &L));
  EXPECT_FALSE(Ldlt(S, &L, &d));
  EXPECT_FALSE(PositiveDefinite(S));
  S(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PositiveDefinite(S));
  EXPECT_FALSE(Finite(S));
  EXPECT_TRUE(Finite(Mat4::Identity()));
}

TEST(DenseKernels, TriangularSolvesInvert) {
  std::mt19937_64 rng(2);
  Mat4 L = Mat4::Zero();
  ASSERT_TRUE(Cholesky(RandomSpd(&rng), &L));
  const Eigen::Matrix<double, 4, 3> Y0 = Eigen::Matrix<double, 4, 3>::Random();
  Eigen::Matrix<double, 4, 3> Y = Y0;
  SolveLower(L, &Y);
  EXPECT_LT((L * Y - Y0).norm(), 1e-13 * Y0.norm() * L.norm());
  Y = Y0;
  SolveLowerTransposed(L, &Y);
  EXPECT_LT((L.transpose() * Y - Y0).norm(), 1e-13 * Y0.norm() * L.norm());
}

TEST(DenseKernels, SemidefiniteAndSymmetryChecks) {
  bool definite = true;
  Mat4 Q = Eigen::Vector4d(1, 0, 2, 3).asDiagonal();
  EXPECT_TRUE(PositiveSemidefinite(Q, 1e-12, &definite));
  EXPECT_FALSE(definite);
  Q(1, 1) = -1e-3;
  EXPECT_FALSE(PositiveSemidefinite(Q, 1e-12, &definite));
  // A dense rank-one Q ⪰ 0: accepted within the tolerance, not definite.
  const Eigen::Vector4d v(1, 2, 3, 4);
  EXPECT_TRUE(PositiveSemidefinite(Mat4(v * v.transpose()), 1e-12, &definite));
  EXPECT_FALSE(definite);
  Mat4 A = Mat4::Identity();
  A(0, 1) = 1e-14;
  EXPECT_TRUE(NearlySymmetric(A, 1e-12));
  A(0, 1) = 1e-6;
  EXPECT_FALSE(NearlySymmetric(A, 1e-12));
}

}  // namespace
}  // namespace testbed::math
