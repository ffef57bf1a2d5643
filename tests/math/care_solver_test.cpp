// The CARE solver's defining properties: closed-form cases, residual and Hurwitz closed
// loop on many random stabilisable systems, the SDC pair's singular states reported as
// such (never a huge-norm P with status kOk), warm and cold paths agreeing, warm falling
// back to cold, warm starts handed along a sequence, non-stabilisable pairs, honest
// closed-loop reporting, bad input.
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

#include "controllers/cost_shaping.h"
#include "controllers/sdc_factorization.h"

namespace testbed::math {
namespace {

using Eigen::MatrixXd;

double MaxRealClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K) {
  return Eigen::EigenSolver<MatrixXd>(A - B * K, false).eigenvalues().real().maxCoeff();
}

// r: a CareResult or a CareResult5x2.
template <class Result>
void ExpectValidSolution(const Result& r, const MatrixXd& A, const MatrixXd& B,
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

// The acceptance margin the solver promises for kOk (CareOptions::stability_margin).
double Margin(const MatrixXd& A, const MatrixXd& B, const MatrixXd& R,
              const CareOptions& o = {}) {
  const MatrixXd G = B * R.llt().solve(B.transpose());
  return o.stability_margin * (1.0 + A.norm() + G.norm());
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
  const double theta_star = std::acos(-0.75);  // α2 + (α2 − α1)(cos θ − 1) = 0
  const struct {
    const char* what;
    SdreProblem p;
  } cases[] = {
      {"v = 0, phi = 0 (no floor): theta row zero", AtState(0.4, 0.0, 0.0, false)},
      {"v = 0, phi = 0.1 (no floor)", AtState(0.4, 0.0, 0.1, false)},
      {"theta = pi", AtState(std::numbers::pi, 1.0, 0.1)},
      {"theta = -pi", AtState(-std::numbers::pi, 0.5, -0.2)},
      {"theta = 2.4189", AtState(theta_star, 1.0, 0.1)},
      {"theta = -2.4189", AtState(-theta_star, 0.3, 0.0)},
  };
  const MatrixXd P0 = SolveCare(AtState(0.3, 1.0, 0.1).A, AtState(0.3, 1.0, 0.1).B,
                                AtState(0.3, 1.0, 0.1).Q, AtState(0.3, 1.0, 0.1).R)
                          .P;
  ASSERT_TRUE(P0.allFinite());
  for (const auto& c : cases) {
    // The setup really is singular (numerically uncontrollable to 1e-9).
    ASSERT_LT(controllers::ControllabilityRank(c.p.A, c.p.B), 5) << c.what;
    const CareResult cold = SolveCare(c.p.A, c.p.B, c.p.Q, c.p.R);
    EXPECT_NE(cold.status, CareStatus::kOk) << c.what << " |P|=" << cold.P.norm();
    EXPECT_FALSE(cold.P.allFinite()) << c.what << ": a rejected P must not look usable";
    EXPECT_FALSE(cold.K.allFinite()) << c.what;
    const CareResult warm = SolveCareWarm(c.p.A, c.p.B, c.p.Q, c.p.R, P0);
    EXPECT_NE(warm.status, CareStatus::kOk) << c.what;
    EXPECT_FALSE(warm.P.allFinite()) << c.what;
    const CareResult5x2 fixed = SolveCareWarm5x2(c.p.A, c.p.B, c.p.Q, c.p.R, P0);
    EXPECT_NE(fixed.status, CareStatus::kOk) << c.what;
    EXPECT_FALSE(fixed.P.allFinite()) << c.what;
  }
}

TEST(CareSolver, NearSingularStatesNeverGiveGarbageWithOk) {
  // Either a verified answer, or a refusal: never kOk with a large residual or a closed
  // loop slower than the margin. A distance δ from a singular heading leaves one mode
  // controllable only at O(δ), so its closed-loop pole is O(δ) (about −0.5δ at θ = π,
  // −1.2δ at 2.4189 for this state): below δ ≈ 1e-8 no solution meets the margin
  // (≈ 2.5e-8 here) and the solver must refuse.
  const double theta_star = std::acos(-0.75);
  for (double delta : {1e-3, 1e-5, 1e-6, 1e-7, 1e-9, 1e-12}) {
    for (double theta : {std::numbers::pi - delta, -std::numbers::pi + delta,
                         theta_star + delta, theta_star - delta, -theta_star + delta}) {
      const SdreProblem p = AtState(theta, 1.0, 0.1);
      for (const CareResult& r : {SolveCare(p.A, p.B, p.Q, p.R),
                                  SolveCareWarm(p.A, p.B, p.Q, p.R, MatrixXd::Zero(5, 5))}) {
        if (delta <= 1e-9) {
          EXPECT_NE(r.status, CareStatus::kOk) << theta;
        }
        if (r.status == CareStatus::kOk) {
          EXPECT_LE(CareRelativeResidual(p.A, p.B, p.Q, p.R, r.P), 1e-9) << theta;
          EXPECT_LE(MaxRealClosedLoop(p.A, p.B, r.K), -0.5 * Margin(p.A, p.B, p.R)) << theta;
        } else {
          EXPECT_FALSE(r.P.allFinite()) << theta;
        }
      }
    }
  }
  // Far enough from the singular heading the answer is a regular one.
  const SdreProblem p = AtState(std::numbers::pi - 1e-3, 1.0, 0.1);
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, p.R).status, CareStatus::kOk);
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

// The sequence form along a smooth path of SDRE states: every answer valid and equal to
// the cold path's, the first from the cold path (empty start), the others warm, each
// leaving a factored operator for the next (the cold path's sign iterate can be accurate
// enough to need no Newton step, hence no operator, at k = 0).
TEST(CareSolver, SequenceOfWarmStartsAlongAPath) {
  CareWarmStart5x2 a, b;
  CareWarmStart5x2* start = &a;
  CareWarmStart5x2* next = &b;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k;
    const SdreProblem p = AtState(0.8 * std::sin(t), 1.0 - 0.3 * t, 0.4 * std::cos(3 * t));
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, *start, next);
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    ASSERT_EQ(r.status, CareStatus::kOk) << "k=" << k;
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_LE((MatrixXd(r.P) - cold.P).norm(), 1e-8 * cold.P.norm()) << "k=" << k;
    EXPECT_EQ(r.used_warm_start, k > 0) << "k=" << k;
    EXPECT_TRUE(next->has_p());
    EXPECT_TRUE(next->has_operator() || k == 0) << "k=" << k;
    EXPECT_EQ(next->P(), r.P);
    std::swap(start, next);
  }
}

// A start's operator is only a trial step: one from an unrelated problem, or from a pair
// with another B, leaves the answer as good as without it.
TEST(CareSolver, UnrelatedWarmStartOperatorIsHarmless) {
  const SdreProblem far = AtState(-2.0, -1.5, 0.5);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 5, 2> dense_b;
  for (double& x : dense_b.reshaped()) x = normal(rng);
  const Eigen::Matrix<double, 5, 5> far_q = 1e3 * far.Q;
  for (const Eigen::Matrix<double, 5, 2>& b : {Eigen::Matrix<double, 5, 2>(far.B), dense_b}) {
    // A warm solve of a nearby problem factors an operator for `far`.
    CareWarmStart5x2 nearby, unrelated, scratch;
    ASSERT_EQ(SolveCareWarm5x2(far.A, b, 1.1 * far_q, far.R, CareWarmStart5x2(), &nearby).status,
              CareStatus::kOk);
    ASSERT_EQ(SolveCareWarm5x2(far.A, b, far_q, far.R, nearby, &unrelated).status,
              CareStatus::kOk);
    ASSERT_TRUE(unrelated.has_operator());
    const SdreProblem p = AtState(0.6, 0.8, -0.2);
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, unrelated, &scratch);
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_LE((MatrixXd(r.P) - cold.P).norm(), 1e-8 * cold.P.norm());
  }
}

// The same over random pairs of SDRE states and Q scales: whatever the start, the answer
// is the cold path's. (About a quarter of these starts' chord steps lower the residual yet
// lead to a start the Kleinman gate rejects, so Newton is rerun from the start's P.)
TEST(CareSolver, RandomUnrelatedWarmStartsGiveTheColdAnswer) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> th(-3, 3), vel(-2, 2), st(-0.6, 0.6), scale(-3, 3);
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const SdreProblem far = AtState(th(rng), vel(rng), st(rng));
    const Eigen::Matrix<double, 5, 5> far_q = std::pow(10.0, scale(rng)) * far.Q;
    CareWarmStart5x2 nearby, start, out;
    if (SolveCareWarm5x2(1.01 * far.A, far.B, far_q, far.R, CareWarmStart5x2(), &nearby).status !=
            CareStatus::kOk ||
        SolveCareWarm5x2(far.A, far.B, far_q, far.R, nearby, &start).status != CareStatus::kOk) {
      continue;
    }
    const SdreProblem p = AtState(th(rng), vel(rng), st(rng));
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, start, &out);
    ASSERT_EQ(r.status, cold.status) << "i=" << i;
    if (cold.status != CareStatus::kOk) continue;
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_LE((MatrixXd(r.P) - cold.P).norm(), 1e-8 * cold.P.norm()) << "i=" << i;
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

// No stabilising solution: the start is handed on unchanged, so that the next step
// retries from the last good P.
TEST(CareSolver, SequenceFailureHandsTheStartOn) {
  const SdreProblem good = AtState(0.3, 1.0, 0.1);
  CareWarmStart5x2 start, next;
  ASSERT_EQ(SolveCareWarm5x2(good.A, good.B, good.Q, good.R, CareWarmStart5x2(), &start).status,
            CareStatus::kOk);
  const SdreProblem singular = AtState(std::numbers::pi, 1.0, 0.1);
  const CareResult5x2 r = SolveCareWarm5x2(singular.A, singular.B, singular.Q, singular.R, start,
                                           &next);
  EXPECT_NE(r.status, CareStatus::kOk);
  EXPECT_FALSE(r.P.allFinite());
  EXPECT_TRUE(next.has_p());
  EXPECT_EQ(next.P(), start.P());
  EXPECT_EQ(next.has_operator(), start.has_operator());
}

TEST(CareSolver, SequenceNeedsASeparateNext) {
  const SdreProblem p = AtState(0.3, 1.0, 0.1);
  CareWarmStart5x2 start;
  const auto message = [&](CareWarmStart5x2* next) {
    try {
      SolveCareWarm5x2(p.A, p.B, p.Q, p.R, start, next);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message(nullptr),
            "SolveCareWarm5x2: next must be a warm start other than start (got null)");
  EXPECT_EQ(message(&start),
            "SolveCareWarm5x2: next must be a warm start other than start (got &start)");
}

TEST(CareSolver, WarmFallsBackToColdWhenP0DoesNotStabilise) {
  const SdreProblem p = AtState(0.5, 1.0, 0.2);
  const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
  ASSERT_EQ(cold.status, CareStatus::kOk);
  const MatrixXd nan = MatrixXd::Constant(5, 5, NAN);
  const MatrixXd bad_starts[] = {
      MatrixXd::Zero(5, 5),       // K = 0: A is nilpotent, not Hurwitz
      -MatrixXd::Identity(5, 5),  // K pushes the wrong way
      -cold.P,                    // the anti-stabilising direction
      nan,                        // not a usable start at all
  };
  for (const MatrixXd& P0 : bad_starts) {
    const CareResult r = SolveCareWarm(p.A, p.B, p.Q, p.R, P0);
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_FALSE(r.used_warm_start) << P0;
    EXPECT_TRUE(r.P.isApprox(cold.P, 1e-10));
  }
  // And a good start is used (so the checks above can fail).
  EXPECT_TRUE(SolveCareWarm(p.A, p.B, p.Q, p.R, cold.P).used_warm_start);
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

// The SDRE case where the previous P really does not stabilise: the v floor keeps the
// sign of v, so A(2, 4) flips sign when v crosses zero near the goal.
TEST(CareSolver, WarmFallbackAcrossSpeedSignFlip) {
  SdreProblem before = AtState(0.05, 0.004, 0.02);
  SdreProblem after = AtState(0.05, -0.004, 0.02);
  before.Q.diagonal() << 1e7, 6e6, 1, 1, 30;
  after.Q = before.Q;
  const CareResult prev = SolveCare(before.A, before.B, before.Q, before.R);
  ASSERT_EQ(prev.status, CareStatus::kOk);
  // The premise: the previous gain does not stabilise the new pair.
  ASSERT_GT(MaxRealClosedLoop(after.A, after.B, prev.K), 0.0);
  const CareResult cold = SolveCare(after.A, after.B, after.Q, after.R);
  const CareResult warm = SolveCareWarm(after.A, after.B, after.Q, after.R, prev.P);
  ExpectValidSolution(cold, after.A, after.B, after.Q, after.R);
  ExpectValidSolution(warm, after.A, after.B, after.Q, after.R);
  EXPECT_FALSE(warm.used_warm_start);
  EXPECT_LE((warm.P - cold.P).norm(), 1e-8 * cold.P.norm());
}

TEST(CareSolver, LargeDynamicRangeOfQ) {
  // The ppf cost near the goal: Q_x, Q_y up to ~1e7 beside 1.
  SdreProblem p = AtState(0.2, 0.05, 0.01);
  p.Q.diagonal() << 2.5e7, 3e6, 1, 1, 30;
  ExpectValidSolution(SolveCare(p.A, p.B, p.Q, p.R), p.A, p.B, p.Q, p.R);
}

TEST(CareSolver, InvalidInputIsReported) {
  const SdreProblem p = AtState(0.5, 1.0, 0.2);
  const auto with = [](MatrixXd X, int i, int j, double value) {
    X(i, j) = value;
    return X;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    const char* what;
    MatrixXd A, B, Q, R;
  } cases[] = {
      {"NaN in A", with(p.A, 0, 2, NAN), p.B, p.Q, p.R},
      {"Inf in B", p.A, with(p.B, 3, 0, inf), p.Q, p.R},
      {"NaN in Q", p.A, p.B, with(p.Q, 4, 4, NAN), p.R},
      {"Inf in R", p.A, p.B, p.Q, with(p.R, 0, 0, inf)},
      {"R indefinite", p.A, p.B, p.Q, with(p.R, 1, 1, -1)},
      {"R singular", p.A, p.B, p.Q, MatrixXd::Zero(2, 2)},
      {"R not symmetric", p.A, p.B, p.Q, with(p.R, 0, 1, 1.0)},
      {"Q not PSD", p.A, p.B, with(p.Q, 0, 0, -5), p.R},
      {"Q not PSD (off-diagonal)", p.A, p.B, with(with(p.Q, 2, 3, 3.0), 3, 2, 3.0), p.R},
      {"Q not symmetric", p.A, p.B, with(p.Q, 0, 1, 1.0), p.R},
      {"A not square", MatrixXd::Zero(5, 4), p.B, p.Q, p.R},
      {"B rows", p.A, MatrixXd::Zero(4, 2), p.Q, p.R},
      {"Q size", p.A, p.B, MatrixXd::Identity(4, 4), p.R},
      {"R size", p.A, p.B, p.Q, MatrixXd::Identity(3, 3)},
      {"empty", MatrixXd(), MatrixXd(), MatrixXd(), MatrixXd()},
  };
  for (const auto& c : cases) {
    const CareResult cold = SolveCare(c.A, c.B, c.Q, c.R);
    EXPECT_EQ(cold.status, CareStatus::kInvalidInput) << c.what;
    EXPECT_FALSE(cold.P.allFinite() && cold.P.size() > 0) << c.what;
    EXPECT_EQ(SolveCareWarm(c.A, c.B, c.Q, c.R, MatrixXd::Identity(5, 5)).status,
              CareStatus::kInvalidInput)
        << c.what;
    if (c.A.rows() == 5 && c.A.cols() == 5 && c.B.rows() == 5 && c.Q.rows() == 5 &&
        c.Q.cols() == 5 && c.R.rows() == 2 && c.R.cols() == 2) {
      const CareResult5x2 fixed = SolveCare5x2(c.A, c.B, c.Q, c.R);
      EXPECT_EQ(fixed.status, CareStatus::kInvalidInput) << c.what;
      EXPECT_FALSE(fixed.P.allFinite()) << c.what;
    }
  }
  EXPECT_EQ(SolveCareWarm(p.A, p.B, p.Q, p.R, MatrixXd::Zero(3, 3)).status,
            CareStatus::kInvalidInput);
  CareOptions bad;
  bad.residual_tolerance = 0;
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, p.R, bad).status, CareStatus::kInvalidInput);
  bad = {};
  bad.stability_margin = NAN;
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, p.R, bad).status, CareStatus::kInvalidInput);
  EXPECT_TRUE(std::isnan(CareRelativeResidual(p.A, p.B, p.Q, MatrixXd::Zero(2, 2), p.A)));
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

// max_closed_loop_real is what it says: the exact value when computed from eigenvalues,
// a true upper bound (never below the eigenvalues) when it comes from the certificate.
TEST(CareSolver, ReportedClosedLoopValueIsHonest) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> th(-2.0, 2.0), vel(0.1, 2.0), st(-0.6, 0.6);
  int bounds = 0;
  for (int i = 0; i < 100; ++i) {
    const SdreProblem p = AtState(th(rng), vel(rng), st(rng));
    const CareResult r = SolveCare(p.A, p.B, p.Q, p.R);
    ASSERT_EQ(r.status, CareStatus::kOk);
    const double exact = MaxRealClosedLoop(p.A, p.B, r.K);
    if (r.closed_loop_real_is_bound) {
      ++bounds;
      EXPECT_GE(r.max_closed_loop_real, exact - 1e-12 * std::abs(exact)) << i;
      EXPECT_LE(r.max_closed_loop_real, -Margin(p.A, p.B, p.R)) << i;
    } else {
      EXPECT_NEAR(r.max_closed_loop_real, exact, 1e-9 * (1 + std::abs(exact))) << i;
    }
    CareOptions o;
    o.compute_closed_loop_eigenvalues = true;
    const CareResult e = SolveCare(p.A, p.B, p.Q, p.R, o);
    ASSERT_EQ(e.status, CareStatus::kOk);
    EXPECT_FALSE(e.closed_loop_real_is_bound);
    EXPECT_NEAR(e.max_closed_loop_real, MaxRealClosedLoop(p.A, p.B, e.K),
                1e-9 * (1 + std::abs(exact)))
        << i;
  }
  EXPECT_GT(bounds, 50);  // the cheap certificate is what normally decides
}

}  // namespace
}  // namespace testbed::math
