// The CARE solver on the SDRE's own problems (the SDC pair A(s), B with the paper's
// weights): the pair's singular states reported as such (never a huge-norm P with status
// kOk), warm and cold paths agreeing, warm falling back to cold, warm starts handed along
// a sequence of states, honest closed-loop reporting.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/sdc_factorization.h"
#include "math/care_solver.h"
#include "tests/math/care_checks.h"

namespace testbed::math {
namespace {

using Eigen::MatrixXd;
using care_checks::ExpectValidSolution;
using care_checks::Margin;
using care_checks::MaxRealClosedLoop;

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
  CareWarmStart5x2 warm;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k;
    const SdreProblem p = AtState(0.8 * std::sin(t), 1.0 - 0.3 * t, 0.4 * std::cos(3 * t));
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, &warm);
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    ASSERT_EQ(r.status, CareStatus::kOk) << "k=" << k;
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_LE((MatrixXd(r.P) - cold.P).norm(), 1e-8 * cold.P.norm()) << "k=" << k;
    EXPECT_EQ(r.used_warm_start, k > 0) << "k=" << k;
    EXPECT_TRUE(warm.has_p());
    EXPECT_TRUE(warm.has_operator() || k == 0) << "k=" << k;
    EXPECT_EQ(warm.P(), r.P);
  }
}

// A copy of a warm start is a whole, independent one (its operators included): the same
// problem solved from the original in place and from a copy gives the same bits and
// leaves equal warm starts, step after step of a sequence.
TEST(CareSolver, InPlaceWarmStartMatchesItsCopy) {
  CareWarmStart5x2 warm;
  for (int k = 0; k < 50; ++k) {
    const SdreProblem p = AtState(0.5 * std::sin(0.05 * k), 1.0, 0.2 * std::cos(0.1 * k));
    const CareWarmStart5x2 copy = warm;
    const CareResult5x2 a = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, &warm);
    CareWarmStart5x2 again = copy;
    const CareResult5x2 b = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, &again);
    ASSERT_EQ(a.status, CareStatus::kOk) << "k=" << k;
    EXPECT_EQ(a.P, b.P) << "k=" << k;
    EXPECT_EQ(a.iterations, b.iterations) << "k=" << k;
    EXPECT_EQ(warm.P(), again.P());
    EXPECT_EQ(warm.has_operator(), again.has_operator());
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
    CareWarmStart5x2 unrelated;
    ASSERT_EQ(SolveCareWarm5x2(far.A, b, 1.1 * far_q, far.R, &unrelated).status,
              CareStatus::kOk);
    ASSERT_EQ(SolveCareWarm5x2(far.A, b, far_q, far.R, &unrelated).status, CareStatus::kOk);
    ASSERT_TRUE(unrelated.has_operator());
    const SdreProblem p = AtState(0.6, 0.8, -0.2);
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, &unrelated);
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
    CareWarmStart5x2 start;
    if (SolveCareWarm5x2(1.01 * far.A, far.B, far_q, far.R, &start).status != CareStatus::kOk ||
        SolveCareWarm5x2(far.A, far.B, far_q, far.R, &start).status != CareStatus::kOk) {
      continue;
    }
    const SdreProblem p = AtState(th(rng), vel(rng), st(rng));
    const CareResult cold = SolveCare(p.A, p.B, p.Q, p.R);
    const CareResult5x2 r = SolveCareWarm5x2(p.A, p.B, p.Q, p.R, &start);
    ASSERT_EQ(r.status, cold.status) << "i=" << i;
    if (cold.status != CareStatus::kOk) continue;
    ExpectValidSolution(r, p.A, p.B, p.Q, p.R);
    EXPECT_LE((MatrixXd(r.P) - cold.P).norm(), 1e-8 * cold.P.norm()) << "i=" << i;
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

// No stabilising solution: the warm start is left as it was, so that the next step
// retries from the last good P.
TEST(CareSolver, SequenceFailureLeavesTheWarmStart) {
  const SdreProblem good = AtState(0.3, 1.0, 0.1);
  CareWarmStart5x2 warm;
  ASSERT_EQ(SolveCareWarm5x2(good.A, good.B, good.Q, good.R, &warm).status, CareStatus::kOk);
  ASSERT_EQ(SolveCareWarm5x2(good.A, good.B, 2.0 * good.Q, good.R, &warm).status,
            CareStatus::kOk);
  const CareWarmStart5x2 before = warm;
  const SdreProblem singular = AtState(std::numbers::pi, 1.0, 0.1);
  const CareResult5x2 r = SolveCareWarm5x2(singular.A, singular.B, singular.Q, singular.R, &warm);
  EXPECT_NE(r.status, CareStatus::kOk);
  EXPECT_FALSE(r.P.allFinite());
  EXPECT_TRUE(warm.has_p());
  EXPECT_EQ(warm.P(), before.P());
  EXPECT_EQ(warm.has_operator(), before.has_operator());
  // Its operator still serves: the next solve gives what the saved copy gives.
  CareWarmStart5x2 copy = before;
  const CareResult5x2 next = SolveCareWarm5x2(good.A, good.B, 1.5 * good.Q, good.R, &warm);
  const CareResult5x2 from_copy = SolveCareWarm5x2(good.A, good.B, 1.5 * good.Q, good.R, &copy);
  ASSERT_EQ(next.status, CareStatus::kOk);
  EXPECT_EQ(next.P, from_copy.P);
  EXPECT_EQ(next.iterations, from_copy.iterations);
}

TEST(CareSolver, SequenceNeedsAWarmStart) {
  const SdreProblem p = AtState(0.3, 1.0, 0.1);
  try {
    SolveCareWarm5x2(p.A, p.B, p.Q, p.R, nullptr);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SolveCareWarm5x2: the warm start is null");
  }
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
