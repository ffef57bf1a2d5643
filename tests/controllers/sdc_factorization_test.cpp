// Defining properties of the SDC factorisation: A(s)·e = f(s), series accuracy near
// zero, and the controllability rank the spec describes (full, but 3 at rest).
#include "controllers/sdc_factorization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace testbed::controllers {
namespace {

TEST(SdcRatios, SeriesMatchDirectFormulaAcrossThreshold) {
  for (double x : {1e-12, 1e-8, 1e-5, 5e-4, 9.99e-4, 1.001e-3, 1e-2}) {
    for (double sx : {x, -x}) {
      const long double lx = sx;
      // References in long double, cos − 1 without cancellation; relative tolerance.
      const long double h = std::sin(lx / 2);
      const double cos_ref = static_cast<double>(-2.0L * h * h / lx);
      EXPECT_NEAR(CosMinusOneOverX(sx), cos_ref, 4e-16 * std::abs(cos_ref)) << sx;
      EXPECT_NEAR(SinOverX(sx), static_cast<double>(std::sin(lx) / lx), 4e-16) << sx;
      EXPECT_NEAR(TanOverX(sx), static_cast<double>(std::tan(lx) / lx), 4e-16) << sx;
    }
  }
  EXPECT_EQ(CosMinusOneOverX(0.0), 0.0);
  EXPECT_EQ(SinOverX(0.0), 1.0);
  EXPECT_EQ(TanOverX(0.0), 1.0);
}

TEST(SdcFactorization, ReproducesDynamicsOverManyStates) {
  std::mt19937_64 rng(20201928);
  std::uniform_real_distribution<double> pos(-10, 10), ang(-3.2, 3.2), vel(-3, 3), steer(-0.6, 0.6);
  const Eigen::Vector2d goal(1.5, -2.0);
  const SdcParams params;
  const InputVector u(0.3, -0.2);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    StateVector s(pos(rng), pos(rng), ang(rng), vel(rng), steer(rng));
    if (i % 10 == 0) s[kTheta] = 1e-9 * (i % 7);   // exercise the series branch
    if (i % 13 == 0) s[kPhi] = -1e-10 * (i % 5);
    const StateVector e = ErrorCoordinates(s, goal);
    const StateVector lhs = SdcAUnfloored(s, params) * e + SdcB() * u;
    const StateVector rhs = BicycleDynamics(s, u, params.wheelbase);
    const double scale = 1.0 + rhs.norm();
    worst = std::max(worst, (lhs - rhs).norm() / scale);
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(SdcFactorization, ThetaIsWrappedBeforeEnteringA) {
  const SdcParams params;
  StateVector s(0, 0, 0.4, 1.0, 0.1);
  StateVector s_turned = s;
  s_turned[kTheta] += 4 * std::numbers::pi;
  EXPECT_TRUE(SdcA(s, params).isApprox(SdcA(s_turned, params), 1e-12));
  EXPECT_NEAR(ErrorCoordinates(s_turned, {0, 0})[kTheta], 0.4, 1e-12);
}

TEST(SdcFactorization, VelocityFloorKeepsSign) {
  SdcParams params;
  params.v_floor = 0.05;
  const SdcMatrixA at_rest = SdcA(StateVector(0, 0, 0.3, 0.0, 0.2), params);
  const SdcMatrixA reversing = SdcA(StateVector(0, 0, 0.3, -0.001, 0.2), params);
  EXPECT_NEAR(at_rest(1, 2), params.alpha[1] * 0.05 * std::sin(0.3) / 0.3, 1e-15);
  EXPECT_NEAR(reversing(1, 2), -params.alpha[1] * 0.05 * std::sin(0.3) / 0.3, 1e-15);
  const SdcMatrixA fast = SdcA(StateVector(0, 0, 0.3, 2.0, 0.2), params);
  EXPECT_EQ(fast, SdcAUnfloored(StateVector(0, 0, 0.3, 2.0, 0.2), params));
}

TEST(SdcControllability, FullRankAwayFromSingularStates) {
  const SdcParams params;
  for (double theta : {-2.0, -0.5, 0.0, 0.7, 1.5, 2.2}) {
    for (double v : {-1.0, 0.2, 1.42}) {
      for (double phi : {-0.5, 0.0, 0.33}) {
        const StateVector s(0, 0, theta, v, phi);
        EXPECT_EQ(ControllabilityRank(SdcAUnfloored(s, params), SdcB()), 5)
            << "theta=" << theta << " v=" << v << " phi=" << phi;
      }
    }
  }
}

TEST(SdcControllability, RestLosesRankAndFloorRestoresIt) {
  const SdcParams params;
  const StateVector rest(1, 2, 0.4, 0.0, 0.0);
  EXPECT_EQ(ControllabilityRank(SdcAUnfloored(rest, params), SdcB()), 3);
  EXPECT_EQ(ControllabilityRank(SdcA(rest, params), SdcB()), 5);
}

TEST(SdcControllability, SingularHeadingsLoseRank) {
  const SdcParams params;  // alpha = (0.3, 0.7, 0.5)
  const double theta_star = std::acos(-0.75);  // alpha2 + (alpha2 - alpha1)(cos - 1) = 0
  EXPECT_NEAR(theta_star, 2.4189, 1e-4);
  for (double theta : {std::numbers::pi, -std::numbers::pi + 1e-15, theta_star, -theta_star}) {
    const StateVector s(0, 0, theta, 1.0, 0.2);
    EXPECT_LT(ControllabilityRank(SdcA(s, params), SdcB(), 1e-9), 5) << "theta=" << theta;
  }
}

}  // namespace
}  // namespace testbed::controllers
