// LyapunovSolver's defining property, MᵀX + XM = C with X symmetric, on random stable M
// of fixed (5) and dynamic sizes, with and without fixed rows; the chord re-solve
// (SolveAgain) against a full one; a singular operator refused; copies independent.
#include "math/lyapunov_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace testbed::math {
namespace {

template <int N>
using Mat = Eigen::Matrix<double, N, N>;

// A random M with its eigenvalues in the left half-plane (a shifted random matrix), and a
// random symmetric C.
template <int N>
std::pair<Mat<N>, Mat<N>> RandomProblem(int n, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Mat<N> M(n, n), C(n, n);
  for (double& x : M.reshaped()) x = normal(*rng);
  for (double& x : C.reshaped()) x = normal(*rng);
  const double shift = Eigen::EigenSolver<Mat<N>>(M).eigenvalues().real().maxCoeff() + 0.5;
  M.diagonal().array() -= shift;
  return {M, 0.5 * (C + C.transpose())};
}

template <int N>
double Residual(const Mat<N>& M, const Mat<N>& C, const Mat<N>& X) {
  return (M.transpose() * X + X * M - C).norm() / (2 * M.norm() * X.norm() + C.norm());
}

TEST(LyapunovSolver, SolvesFixedSizeWithAndWithoutFixedRows) {
  std::mt19937_64 rng(5);
  for (int mask = 0; mask < 32; ++mask) {
    Eigen::Matrix<bool, 5, 1> fixed;
    for (int i = 0; i < 5; ++i) fixed(i) = ((mask >> i) & 1) != 0;
    LyapunovSolver<5> solver(5, fixed);
    // A sequence sharing the fixed rows (the caller's promise), as Newton's steps do.
    auto [M, C] = RandomProblem<5>(5, &rng);
    for (int step = 0; step < 4; ++step) {
      Mat<5> Ms = M;
      for (int i = 0; i < 5; ++i)
        if (!fixed(i)) Ms.row(i) += 0.1 * step * Mat<5>::Identity().row(i);
      Mat<5> X;
      ASSERT_TRUE(solver.Solve(Ms, C, &X)) << "mask " << mask << " step " << step;
      EXPECT_EQ(X, X.transpose());
      EXPECT_LT(Residual<5>(Ms, C, X), 1e-13) << "mask " << mask << " step " << step;
    }
  }
}

TEST(LyapunovSolver, SolvesDynamicSizes) {
  std::mt19937_64 rng(6);
  for (int n : {1, 2, 3, 7, 12}) {
    Eigen::Matrix<bool, Eigen::Dynamic, 1> fixed(n);
    for (int i = 0; i < n; ++i) fixed(i) = i % 3 == 0;
    LyapunovSolver<Eigen::Dynamic> solver(n, fixed);
    const auto [M, C] = RandomProblem<Eigen::Dynamic>(n, &rng);
    Eigen::MatrixXd X(n, n);
    ASSERT_TRUE(solver.Solve(M, C, &X)) << "n=" << n;
    EXPECT_LT(Residual<Eigen::Dynamic>(M, C, X), 1e-12) << "n=" << n;
  }
}

// A chord step's solve: the last factorisation on a new right-hand side gives what a
// full solve of the same operator gives.
TEST(LyapunovSolver, SolveAgainMatchesAFullSolve) {
  std::mt19937_64 rng(7);
  const Eigen::Matrix<bool, 5, 1> fixed(true, true, true, false, false);
  LyapunovSolver<5> solver(5, fixed);
  EXPECT_FALSE(solver.factored());
  const auto [M, C] = RandomProblem<5>(5, &rng);
  Mat<5> X, again, full;
  ASSERT_TRUE(solver.Solve(M, C, &X));
  EXPECT_TRUE(solver.factored());
  const Mat<5> C2 = RandomProblem<5>(5, &rng).second;
  ASSERT_TRUE(solver.SolveAgain(C2, &again));
  LyapunovSolver<5> other(5, fixed);
  ASSERT_TRUE(other.Solve(M, C2, &full));
  EXPECT_EQ(again, full);
  EXPECT_TRUE(solver.SameShape(other));
  EXPECT_FALSE(solver.SameShape(LyapunovSolver<5>(5, Eigen::Matrix<bool, 5, 1>::Zero())));
}

// λᵢ + λⱼ = 0 for M = diag(1, −1, …): the operator is singular and the solve says so.
TEST(LyapunovSolver, RefusesASingularOperator) {
  Mat<5> M = Mat<5>::Zero();
  M.diagonal() << 1, -1, -2, -3, -4;
  LyapunovSolver<5> solver(5, Eigen::Matrix<bool, 5, 1>::Zero());
  Mat<5> X;
  EXPECT_FALSE(solver.Solve(M, Mat<5>::Identity(), &X));
  EXPECT_FALSE(solver.factored());
  EXPECT_FALSE(solver.SolveAgain(Mat<5>::Identity(), &X));
}

// A copy carries the factorisation (the warm start copies its solvers).
TEST(LyapunovSolver, CopyKeepsTheFactorisation) {
  std::mt19937_64 rng(8);
  LyapunovSolver<Eigen::Dynamic> solver(4, Eigen::Matrix<bool, Eigen::Dynamic, 1>::Zero(4));
  const auto [M, C] = RandomProblem<Eigen::Dynamic>(4, &rng);
  Eigen::MatrixXd X(4, 4), a(4, 4), b(4, 4);
  ASSERT_TRUE(solver.Solve(M, C, &X));
  LyapunovSolver<Eigen::Dynamic> copy = solver;
  solver.Reset(4, Eigen::Matrix<bool, Eigen::Dynamic, 1>::Ones(4));
  ASSERT_TRUE(copy.SolveAgain(C, &a));
  EXPECT_EQ(a, X);
  EXPECT_FALSE(solver.SolveAgain(C, &b));  // Reset forgets the factorisation
}

}  // namespace
}  // namespace testbed::math
