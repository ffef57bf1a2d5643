// The CARE solver's defining properties on general systems: closed-form cases, residual
// and Hurwitz closed loop on many random stabilisable systems (with and without
// unactuated states), warm paths from perturbed solutions, non-stabilisable pairs, bad
// input. Its behaviour on the SDRE's own problems is tested beside the SDC factorisation
// (tests/controllers/sdre_riccati_test.cpp).
#include "math/care_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tests/math/care_checks.h"

namespace testbed::math {
namespace {

using Eigen::MatrixXd;
using care_checks::ExpectValidSolution;
using care_checks::Margin;
using care_checks::MaxRealClosedLoop;

TEST(CareSolver, ScalarClosedForm) {
  // a p + p a − p² b²/r + q = 0 → p = r (a + √(a² + b² q / r)) / b².
  for (double a : {-2.0, 0.0, 1.5}) {
    const double b = 0.7, q = 3.0, r = 2.0;
    const MatrixXd A{{a}}, B{{b}}, Q{{q}}, R{{r}};
    const CareResult res = SolveCare(A, B, Q, R);
    ASSERT_EQ(res.status, CareStatus::kOk);
    EXPECT_NEAR(res.P(0, 0), r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b), 1e-12);
  }
}

// A well-posed problem whose closed loop is slower than the acceptance margin: ẋ = b u
// with b = 1e-9 has P = 1/b exactly and the closed-loop pole −b = −1e-9, inside the
// default margin 1e-8·(1 + ‖A‖ + ‖G‖) = 1e-8. Rejected, although P is accurate; accepted
// when the margin is switched off.
TEST(CareSolver, ClosedLoopSlowerThanTheMarginIsRejected) {
  const MatrixXd A{{0.0}}, B{{1e-9}}, Q{{1.0}}, R{{1.0}};
  const CareResult r = SolveCare(A, B, Q, R);
  EXPECT_EQ(r.status, CareStatus::kNotStabilising);
  EXPECT_FALSE(r.P.allFinite());
  EXPECT_FALSE(r.K.allFinite());
  EXPECT_NE(SolveCareWarm(A, B, Q, R, MatrixXd{{1e9}}).status, CareStatus::kOk);
  CareOptions no_margin;
  no_margin.stability_margin = 0;
  const CareResult ok = SolveCare(A, B, Q, R, no_margin);
  ASSERT_EQ(ok.status, CareStatus::kOk);
  EXPECT_NEAR(ok.P(0, 0), 1e9, 1e9 * 1e-10);
  // The same structure with b = 1e-6 (pole −1e-6) passes the default margin.
  EXPECT_EQ(SolveCare(A, MatrixXd{{1e-6}}, Q, R).status, CareStatus::kOk);
}

// A residual tolerance no floating-point answer can meet is reported, not waved through.
TEST(CareSolver, UnattainableResidualToleranceIsReported) {
  const MatrixXd A{{0, 1}, {2, -1}}, B{{0}, {1}};
  const MatrixXd Q = MatrixXd::Identity(2, 2), R{{1.0}};
  CareOptions strict;
  strict.residual_tolerance = 1e-30;
  const CareResult cold = SolveCare(A, B, Q, R, strict);
  EXPECT_EQ(cold.status, CareStatus::kResidualTooLarge);
  EXPECT_GT(cold.relative_residual, 1e-30);
  EXPECT_FALSE(cold.P.allFinite());
  const CareResult good = SolveCare(A, B, Q, R);
  ASSERT_EQ(good.status, CareStatus::kOk);
  EXPECT_NE(SolveCareWarm(A, B, Q, R, good.P, strict).status, CareStatus::kOk);
}

TEST(CareSolver, DoubleIntegratorClosedForm) {
  // ẍ = u, Q = diag(q1, q2), R = r: P = [√(q1)·√(q2 + 2√(q1 r)), √(q1 r); √(q1 r), √(r(q2 + 2√(q1 r)))].
  const double q1 = 4.0, q2 = 1.0, r = 0.5;
  const MatrixXd A{{0, 1}, {0, 0}}, B{{0}, {1}};
  const MatrixXd Q = Eigen::Vector2d(q1, q2).asDiagonal();
  const MatrixXd R{{r}};
  const double s = std::sqrt(q2 + 2 * std::sqrt(q1 * r));
  const MatrixXd expected{{std::sqrt(q1) * s, std::sqrt(q1 * r)}, {std::sqrt(q1 * r), std::sqrt(r) * s}};
  const CareResult res = SolveCare(A, B, Q, R);
  ExpectValidSolution(res, A, B, Q, R);
  EXPECT_TRUE(res.P.isApprox(expected, 1e-12)) << res.P;
}

// Random systems, stabilisable and detectable with probability one: (A, B) Gaussian is
// controllable, and Q = CᵀC with Gaussian C (p×n) makes (C, A) observable. Half the
// trials have a rank-deficient Q (p < n: PSD, not PD), half Q = CᵀC + 0.1 I (PD).
TEST(CareSolver, ThousandRandomStabilisableSystems) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> nd(1, 12), md(1, 6);
  std::normal_distribution<double> g(0.0, 1.0);
  int solved = 0, semidefinite = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 1200; ++trial) {
    const int n = nd(rng);
    const int m = md(rng);
    const bool definite = trial % 2 == 0 || n == 1;
    const int p = definite ? n : std::uniform_int_distribution<int>(1, n - 1)(rng);
    MatrixXd A(n, n), B(n, m), C(p, n), S(m, m);
    for (auto* X : {&A, &B, &C, &S}) {
      for (Eigen::Index i = 0; i < X->size(); ++i) X->data()[i] = g(rng);
    }
    const MatrixXd Q = C.transpose() * C + (definite ? 0.1 : 0.0) * MatrixXd::Identity(n, n);
    const MatrixXd R = S * S.transpose() + 0.5 * MatrixXd::Identity(m, m);
    semidefinite += definite ? 0 : 1;
    const CareResult res = SolveCare(A, B, Q, R);
    ASSERT_EQ(res.status, CareStatus::kOk) << "trial " << trial << " n=" << n << " m=" << m;
    const double rr = CareRelativeResidual(A, B, Q, R, res.P);
    worst = std::max(worst, rr);
    ASSERT_LE(rr, 1e-9) << "trial " << trial;
    ASSERT_LE(MaxRealClosedLoop(A, B, res.K), -0.5 * Margin(A, B, R)) << "trial " << trial;
    ASSERT_TRUE(res.P.isApprox(res.P.transpose(), 1e-12)) << "trial " << trial;
    ASSERT_TRUE(res.K.isApprox(R.llt().solve(B.transpose() * res.P), 1e-8)) << "trial " << trial;
    // The stabilising solution of a CARE with Q ⪰ 0 is positive semidefinite.
    const double min_eig = Eigen::SelfAdjointEigenSolver<MatrixXd>(res.P).eigenvalues()(0);
    ASSERT_GE(min_eig, -1e-9 * res.P.norm()) << "trial " << trial;
    ++solved;
  }
  EXPECT_EQ(solved, 1200);
  EXPECT_GT(semidefinite, 500);
  RecordProperty("worst_relative_residual", std::to_string(worst));
}

// The warm path on the same kind of systems, started from a perturbed solution: the
// same answer, and the warm start is kept exactly when it stabilises (A − G·P0 Hurwitz;
// for ill-conditioned draws a 1e-3 perturbation is enough to destabilise).
TEST(CareSolver, WarmPathOnRandomSystemsFromPerturbedSolution) {
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<int> nd(1, 12), md(1, 6);
  std::normal_distribution<double> g(0.0, 1.0);
  int stabilising_starts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = nd(rng), m = md(rng);
    MatrixXd A(n, n), B(n, m), C(n, n), S(m, m), E(n, n);
    for (auto* X : {&A, &B, &C, &S, &E}) {
      for (Eigen::Index i = 0; i < X->size(); ++i) X->data()[i] = g(rng);
    }
    const MatrixXd Q = C.transpose() * C + 0.1 * MatrixXd::Identity(n, n);
    const MatrixXd R = S * S.transpose() + 0.5 * MatrixXd::Identity(m, m);
    const CareResult cold = SolveCare(A, B, Q, R);
    ASSERT_EQ(cold.status, CareStatus::kOk) << trial;
    const MatrixXd P0 = cold.P + 1e-3 * cold.P.norm() / n * (E + E.transpose());
    const CareResult r = SolveCareWarm(A, B, Q, R, P0);
    ASSERT_EQ(r.status, CareStatus::kOk) << trial;
    EXPECT_LE(CareRelativeResidual(A, B, Q, R, r.P), 1e-9) << trial;
    EXPECT_LE(MaxRealClosedLoop(A, B, r.K), -0.5 * Margin(A, B, R)) << trial;
    const double start = MaxRealClosedLoop(A, B, R.llt().solve(B.transpose() * P0));
    if (start < -1e-6) {
      ++stabilising_starts;
      EXPECT_TRUE(r.used_warm_start) << trial << ": stabilising start not used";
    } else if (start > 1e-6) {
      EXPECT_FALSE(r.used_warm_start) << trial << ": non-stabilising start used";
    }
  }
  EXPECT_GE(stabilising_starts, 200);
}

// Systems whose B has zero rows (unactuated states, like the SDC pair's B = [0; I₂]):
// the Lyapunov solves then eliminate the unknowns that K cannot change once per solve
// and replay that elimination in every Newton step. Random zero rows (any positions,
// 0 to n − 1 of them), dense Gaussian A (so the pair is controllable with probability
// one): cold and warm answers valid and equal, through the dynamic and the 5×2 API.
TEST(CareSolver, RandomSystemsWithUnactuatedStates) {
  std::mt19937_64 rng(4242);
  std::uniform_int_distribution<int> nd(2, 12);
  std::normal_distribution<double> g(0.0, 1.0);
  int warm_used = 0, zero_rows_seen = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = trial % 4 == 0 ? 5 : nd(rng);
    const int m = trial % 4 == 0 ? 2 : std::uniform_int_distribution<int>(1, n - 1)(rng);
    const int zero_rows = std::uniform_int_distribution<int>(0, n - 1)(rng);
    MatrixXd A(n, n), B(n, m), C(n, n), S(m, m), E(n, n);
    for (auto* X : {&A, &B, &C, &S, &E}) {
      for (Eigen::Index i = 0; i < X->size(); ++i) X->data()[i] = g(rng);
    }
    std::vector<int> rows(n);
    std::iota(rows.begin(), rows.end(), 0);
    std::shuffle(rows.begin(), rows.end(), rng);
    for (int k = 0; k < zero_rows; ++k) B.row(rows[k]).setZero();
    zero_rows_seen += zero_rows;
    const MatrixXd Q = C.transpose() * C + 0.1 * MatrixXd::Identity(n, n);
    const MatrixXd R = S * S.transpose() + 0.5 * MatrixXd::Identity(m, m);
    const CareResult cold = SolveCare(A, B, Q, R);
    ASSERT_NO_FATAL_FAILURE(ExpectValidSolution(cold, A, B, Q, R)) << "trial " << trial;
    const MatrixXd P0 = cold.P + 1e-4 * cold.P.norm() / n * (E + E.transpose());
    const CareResult warm = SolveCareWarm(A, B, Q, R, P0);
    ExpectValidSolution(warm, A, B, Q, R);
    EXPECT_LE((warm.P - cold.P).norm(), 1e-8 * cold.P.norm()) << "trial " << trial;
    warm_used += warm.used_warm_start ? 1 : 0;
    if (n == 5 && m == 2) {
      const CareResult5x2 fixed = SolveCareWarm5x2(A, B, Q, R, P0);
      ASSERT_EQ(fixed.status, CareStatus::kOk) << "trial " << trial;
      EXPECT_TRUE(fixed.P.isApprox(warm.P, 1e-12)) << "trial " << trial;
    }
  }
  EXPECT_GT(zero_rows_seen, 1000);
  EXPECT_GT(warm_used, 300);
}

// With Q only semidefinite the warm start is checked up front (certificate or
// eigenvalues) instead of through the first Newton step: same behaviour.
TEST(CareSolver, WarmFallbackWithSemidefiniteQ) {
  const MatrixXd A{{1.0, 2.0, 0.0}, {0.0, -1.0, 1.0}, {0.5, 0.0, 0.3}};  // unstable
  const MatrixXd B{{0.0}, {1.0}, {1.0}};
  const MatrixXd C{{1.0, 0.0, 1.0}};
  const MatrixXd Q = C.transpose() * C;  // rank 1
  const MatrixXd R{{2.0}};
  const CareResult cold = SolveCare(A, B, Q, R);
  ExpectValidSolution(cold, A, B, Q, R);
  const CareResult from_zero = SolveCareWarm(A, B, Q, R, MatrixXd::Zero(3, 3));
  ExpectValidSolution(from_zero, A, B, Q, R);
  EXPECT_FALSE(from_zero.used_warm_start);
  const CareResult from_good = SolveCareWarm(A, B, Q, R, cold.P * 1.01);
  ExpectValidSolution(from_good, A, B, Q, R);
  EXPECT_TRUE(from_good.used_warm_start);
  EXPECT_TRUE(from_good.P.isApprox(cold.P, 1e-9));
}

TEST(CareSolver, StatusNames) {
  EXPECT_EQ(ToString(CareStatus::kOk), "ok");
  EXPECT_EQ(ToString(CareStatus::kInvalidInput), "invalid_input");
  EXPECT_EQ(ToString(CareStatus::kNotStabilising), "not_stabilising");
  EXPECT_EQ(ToString(CareStatus::kResidualTooLarge), "residual_too_large");
  EXPECT_EQ(ToString(CareStatus::kNoConvergence), "no_convergence");
}

// Pairs without a stabilising solution, away from the SDC model: an uncontrollable
// unstable mode, and an uncontrollable undamped oscillator (Hamiltonian eigenvalues ±i).
TEST(CareSolver, NonStabilisablePairsAreReported) {
  const MatrixXd A1{{1.0, 0.0}, {0.0, -1.0}}, B1{{0.0}, {1.0}};
  const MatrixXd A2{{0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}};
  const MatrixXd B2{{0.0}, {0.0}, {1.0}};
  for (const auto& [A, B] : {std::pair{A1, B1}, std::pair{A2, B2}}) {
    const MatrixXd Q = MatrixXd::Identity(A.rows(), A.rows());
    const MatrixXd R = MatrixXd::Identity(1, 1);
    const CareResult r = SolveCare(A, B, Q, R);
    EXPECT_NE(r.status, CareStatus::kOk) << A;
    EXPECT_NE(r.status, CareStatus::kInvalidInput) << A;
    EXPECT_FALSE(r.P.allFinite());
    EXPECT_NE(SolveCareWarm(A, B, Q, R, Q).status, CareStatus::kOk) << A;
  }
}

}  // namespace
}  // namespace testbed::math
