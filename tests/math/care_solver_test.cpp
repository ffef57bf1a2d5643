// The CARE solver's defining properties: closed-form cases, residual and Hurwitz closed
// loop on many random stabilisable systems, the SDC pair's singular states reported as
// such (never a huge-norm P with status kOk), warm and cold paths agreeing, bad input.
#include "math/care_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>

#include "controllers/cost_shaping.h"
#include "controllers/sdc_factorization.h"

namespace testbed::math {
namespace {

using Eigen::MatrixXd;

double MaxRealClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K) {
  return Eigen::EigenSolver<MatrixXd>(A - B * K, false).eigenvalues().real().maxCoeff();
}

void ExpectValidSolution(const CareResult& r, const MatrixXd& A, const MatrixXd& B,
                         const MatrixXd& Q, const MatrixXd& R, double tol = 1e-9) {
  ASSERT_EQ(r.status, CareStatus::kOk) << ToString(r.status);
  EXPECT_LE(CareRelativeResidual(A, B, Q, R, r.P), tol);
  EXPECT_LE((r.P - r.P.transpose()).norm(), 1e-12 * (1 + r.P.norm()));
  EXPECT_LT(MaxRealClosedLoop(A, B, r.K), 0.0);
  EXPECT_TRUE(r.K.isApprox(R.llt().solve(B.transpose() * r.P), 1e-10));
}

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

// Random systems with stabilisability guaranteed: (A, B) random with B of full column
// rank is controllable with probability one; Q = CᵀC + δI keeps detectability.
TEST(CareSolver, ThousandRandomStabilisableSystems) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> nd(1, 12);
  std::normal_distribution<double> g(0.0, 1.0);
  int solved = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 1200; ++trial) {
    const int n = nd(rng);
    const int m = std::uniform_int_distribution<int>(1, std::min(n, 6))(rng);
    MatrixXd A(n, n), B(n, m), C(n, n), S(m, m);
    for (auto* X : {&A, &B, &C, &S}) {
      for (Eigen::Index i = 0; i < X->size(); ++i) X->data()[i] = g(rng);
    }
    const bool definite = trial % 2 == 0;
    const MatrixXd Q = C.transpose() * C + (definite ? 0.1 : 0.0) * MatrixXd::Identity(n, n);
    const MatrixXd R = S * S.transpose() + 0.5 * MatrixXd::Identity(m, m);
    const CareResult res = SolveCare(A, B, Q, R);
    ASSERT_EQ(res.status, CareStatus::kOk) << "trial " << trial << " n=" << n << " m=" << m;
    const double rr = CareRelativeResidual(A, B, Q, R, res.P);
    worst = std::max(worst, rr);
    ASSERT_LE(rr, 1e-9) << "trial " << trial;
    ASSERT_LT(MaxRealClosedLoop(A, B, res.K), 0.0) << "trial " << trial;
    ++solved;
  }
  EXPECT_EQ(solved, 1200);
  RecordProperty("worst_relative_residual", std::to_string(worst));
}

struct SdreProblem {
  MatrixXd A, B, Q, R;
};

SdreProblem AtState(double theta, double v, double phi, bool floored = true) {
  controllers::SdcParams p;
  const controllers::StateVector s(-1.0, 2.0, theta, v, phi);
  SdreProblem out;
  out.A = floored ? controllers::SdcA(s, p) : controllers::SdcAUnfloored(s, p);
  out.B = controllers::SdcB();
  out.Q = Eigen::Matrix<double, 5, 1>(50, 50, 1, 1, 30).asDiagonal();
  out.R = Eigen::Vector2d(5, 5).asDiagonal();
  return out;
}

TEST(CareSolver, SingularStatesOfTheSdcPairAreReported) {
  const double theta_star = std::acos(-0.75);
  const struct {
    const char* what;
    SdreProblem p;
  } cases[] = {
      {"v = 0 (no floor)", AtState(0.4, 0.0, 0.1, false)},
      {"theta = pi", AtState(std::numbers::pi, 1.0, 0.1)},
      {"theta = -pi", AtState(-std::numbers::pi, 0.5, -0.2)},
      {"theta = 2.4189", AtState(theta_star, 1.0, 0.1)},
      {"theta = -2.4189", AtState(-theta_star, 0.3, 0.0)},
  };
  for (const auto& c : cases) {
    const CareResult cold = SolveCare(c.p.A, c.p.B, c.p.Q, c.p.R);
    EXPECT_NE(cold.status, CareStatus::kOk) << c.what << " |P|=" << cold.P.norm();
    EXPECT_FALSE(cold.P.allFinite()) << c.what << ": a rejected P must not look usable";
    const MatrixXd P0 = SolveCare(AtState(0.3, 1.0, 0.1).A, c.p.B, c.p.Q, c.p.R).P;
    EXPECT_NE(SolveCareWarm(c.p.A, c.p.B, c.p.Q, c.p.R, P0).status, CareStatus::kOk) << c.what;
  }
}

TEST(CareSolver, NearSingularStatesNeverGiveGarbageWithOk) {
  // Either a verified answer, or a refusal: never kOk with a large residual.
  for (double delta : {1e-3, 1e-6, 1e-9, 1e-12}) {
    for (double theta : {std::numbers::pi - delta, std::acos(-0.75) + delta}) {
      const SdreProblem p = AtState(theta, 1.0, 0.1);
      const CareResult r = SolveCare(p.A, p.B, p.Q, p.R);
      if (r.status == CareStatus::kOk) {
        EXPECT_LE(CareRelativeResidual(p.A, p.B, p.Q, p.R, r.P), 1e-9) << theta;
        EXPECT_LT(MaxRealClosedLoop(p.A, p.B, r.K), 0.0) << theta;
      } else {
        EXPECT_FALSE(r.P.allFinite()) << theta;
      }
    }
  }
}

TEST(CareSolver, WarmAndColdAgreeOnSdreProblems) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> th(-2.3, 2.3), vel(-2, 2), st(-0.6, 0.6);
  int warm_used = 0;
  for (int i = 0; i < 300; ++i) {
    const double theta = th(rng), v = vel(rng), phi = st(rng);
    const SdreProblem p = AtState(theta, v, phi);
    const SdreProblem nearby = AtState(theta + 0.01, v + 0.01, phi);
    const CareResult prev = SolveCare(nearby.A, nearby.B, nearby.Q, nearby.R);
    ASSERT_EQ(prev.status, CareStatus::kOk);
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    const CareResult warm = SolveCareWarm(p.A, p.B, p.Q, p.R, prev.P);
    ExpectValidSolution(cold, p.A, p.B, p.Q, p.R);
    ExpectValidSolution(warm, p.A, p.B, p.Q, p.R);
    EXPECT_LE((warm.P - cold.P).norm(), 1e-8 * cold.P.norm()) << "i=" << i;
    warm_used += warm.used_warm_start ? 1 : 0;
  }
  EXPECT_GT(warm_used, 250);  // a nearby P is a good start nearly always
}

TEST(CareSolver, FixedSizePathMatchesDynamicApi) {
  const SdreProblem p = AtState(0.8, 1.2, -0.3);
  const CareResult dyn = SolveCare(p.A, p.B, p.Q, p.R);
  const CareResult5x2 fix = SolveCare5x2(p.A, p.B, p.Q, p.R);
  ASSERT_EQ(fix.status, CareStatus::kOk);
  EXPECT_TRUE(fix.P.isApprox(dyn.P, 1e-12));
  const CareResult5x2 warm = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, fix.P);
  EXPECT_TRUE(warm.used_warm_start);
  EXPECT_TRUE(warm.P.isApprox(dyn.P, 1e-10));
}

TEST(CareSolver, WarmFallsBackToColdWhenP0DoesNotStabilise) {
  const SdreProblem p = AtState(0.5, 1.0, 0.2);
  const MatrixXd zero = MatrixXd::Zero(5, 5);  // K = 0: A is nilpotent, not Hurwitz
  const CareResult r = SolveCareWarm(p.A, p.B, p.Q, p.R, zero);
  ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
  EXPECT_FALSE(r.used_warm_start);
}

TEST(CareSolver, LargeDynamicRangeOfQ) {
  // The ppf cost near the goal: Q_x, Q_y up to ~1e7 beside 1.
  SdreProblem p = AtState(0.2, 0.05, 0.01);
  p.Q.diagonal() << 2.5e7, 3e6, 1, 1, 30;
  ExpectValidSolution(SolveCare(p.A, p.B, p.Q, p.R), p.A, p.B, p.Q, p.R);
}

TEST(CareSolver, InvalidInputIsReported) {
  const SdreProblem p = AtState(0.5, 1.0, 0.2);
  MatrixXd nan_a = p.A;
  nan_a(0, 2) = NAN;
  MatrixXd bad_r = p.R;
  bad_r(1, 1) = -1;
  MatrixXd bad_q = p.Q;
  bad_q(0, 0) = -5;
  MatrixXd asym_q = p.Q;
  asym_q(0, 1) = 1.0;
  EXPECT_EQ(SolveCare(nan_a, p.B, p.Q, p.R).status, CareStatus::kInvalidInput);
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, bad_r).status, CareStatus::kInvalidInput);
  EXPECT_EQ(SolveCare(p.A, p.B, bad_q, p.R).status, CareStatus::kInvalidInput);
  EXPECT_EQ(SolveCare(p.A, p.B, asym_q, p.R).status, CareStatus::kInvalidInput);
  EXPECT_EQ(SolveCare(p.A, MatrixXd::Zero(4, 2), p.Q, p.R).status, CareStatus::kInvalidInput);
  EXPECT_EQ(SolveCareWarm(p.A, p.B, p.Q, p.R, MatrixXd::Zero(3, 3)).status, CareStatus::kInvalidInput);
  EXPECT_EQ(ToString(CareStatus::kNotStabilising), "not_stabilising");
}

}  // namespace
}  // namespace testbed::math
