// The SDRE and LQR controllers: the control law u = −R⁻¹BᵀP e, the nearest-obstacle
// rule, the documented fallback when the Riccati equation has no stabilising solution,
// and configuration errors that name the offending value.
#include "controllers/controller.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <numbers>

#include "controllers/lqr_controller.h"

namespace testbed::controllers {
namespace {

Observation At(const StateVector& s, std::vector<Eigen::Vector2d> obstacles = {}) {
  return {s, Eigen::Vector2d(3, 1), std::move(obstacles)};
}

TEST(Controller, SdreLawIsMinusRInverseBTransposePE) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory memory;
  const Observation obs = At(StateVector(-3, 3, 0.2, 0.5, 0.1), {Eigen::Vector2d(0, 2)});
  const ControlOutput out = controller.Compute(obs, &memory);
  ASSERT_EQ(out.status, math::CareStatus::kOk);

  const ControllerConfig& c = controller.config();
  const StateVector e = ErrorCoordinates(obs.state, obs.goal);
  const auto q = ShapedQDiagonal(c.cost, c.cost_params, e, obs.state.head<2>(), obs.obstacles[0]);
  const math::CareResult ref = math::SolveCare(SdcA(obs.state, c.sdc), SdcB(),
                                               Eigen::MatrixXd(q.asDiagonal()),
                                               Eigen::MatrixXd(c.r_diag.asDiagonal()));
  ASSERT_EQ(ref.status, math::CareStatus::kOk);
  const Eigen::Vector2d expected = -(c.r_diag.cwiseInverse().asDiagonal() * SdcB().transpose() * ref.P * e);
  EXPECT_TRUE(out.u.isApprox(expected, 1e-8)) << out.u.transpose() << " vs " << expected.transpose();
  EXPECT_EQ(out.q_diag, q);
  EXPECT_FALSE(out.fallback);
  EXPECT_EQ(memory.failures, 0);
  EXPECT_TRUE(memory.warm_start().has_p());
}

TEST(Controller, WarmStartIsUsedOnTheNextStep) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory memory;
  controller.Compute(At(StateVector(-3, 3, 0.2, 0.5, 0.1)), &memory);
  controller.Compute(At(StateVector(-2.995, 3, 0.2, 0.5, 0.1)), &memory);
  EXPECT_EQ(memory.steps, 2);
  EXPECT_EQ(memory.warm_solves, 1);
}

TEST(Controller, CostUsesTheNearestObstacle) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory m1, m2;
  const StateVector s(0, 0, 0.1, 0.5, 0.0);
  const Eigen::Vector2d near(0.5, 0.5), far(-4, 4);
  const ControlOutput both = controller.Compute(At(s, {far, near}), &m1);
  const ControlOutput only_near = controller.Compute(At(s, {near}), &m2);
  EXPECT_EQ(both.q_diag, only_near.q_diag);
  EXPECT_EQ(both.u, only_near.u);
  EXPECT_EQ(NearestObstacle(Eigen::Vector2d(0, 0), {far, near}), near);
  EXPECT_FALSE(NearestObstacle(Eigen::Vector2d(0, 0), {}).has_value());
}

TEST(Controller, SingularHeadingHoldsPreviousGainAndCounts) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory memory;
  ASSERT_EQ(controller.Compute(At(StateVector(-3, 3, 3.0, 0.5, 0.1)), &memory).status,
            math::CareStatus::kOk);
  const Eigen::Matrix<double, 2, 5> held = *memory.last_k;
  const Observation singular = At(StateVector(-3, 3, std::numbers::pi, 0.5, 0.1));
  const ControlOutput out = controller.Compute(singular, &memory);
  EXPECT_NE(out.status, math::CareStatus::kOk);
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(memory.failures, 1);
  EXPECT_TRUE(out.u.isApprox(-held * ErrorCoordinates(singular.state, singular.goal)));
  EXPECT_TRUE(out.u.allFinite());
}

TEST(Controller, SingularFirstStepCommandsZero) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory memory;
  const ControlOutput out = controller.Compute(At(StateVector(-3, 3, std::numbers::pi, 0.5, 0.1)), &memory);
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.u, InputVector::Zero());
  EXPECT_EQ(memory.failures, 1);
}

TEST(Controller, NonFiniteStateIsSurvived) {
  const Controller controller{ControllerConfig{}};
  ControllerMemory memory;
  const ControlOutput out = controller.Compute(At(StateVector(NAN, 3, 0.2, 0.5, 0.1)), &memory);
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(memory.failures, 1);
}

TEST(Controller, BadConfigurationNamesTheValue) {
  ControllerConfig bad_r;
  bad_r.r_diag = {5.0, -1.0};
  try {
    Controller c(bad_r);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Controller: R must be positive definite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  ControllerConfig bad_alpha;
  bad_alpha.sdc.alpha = {0.5, 0.5, 0.5};
  EXPECT_THROW(Controller{bad_alpha}, std::invalid_argument);
}

TEST(Lqr, JacobianMatchesFiniteDifferences) {
  const WorkingPoint wp;
  const double L = 0.5;
  const StateVector s0(0, 0, wp.theta, wp.v, wp.phi);
  const Eigen::Matrix<double, 5, 5> A = LinearizedA(wp, L);
  for (int j = 0; j < 5; ++j) {
    const double h = 1e-6;
    StateVector plus = s0, minus = s0;
    plus[j] += h;
    minus[j] -= h;
    const StateVector col = (BicycleDynamics(plus, InputVector::Zero(), L) -
                             BicycleDynamics(minus, InputVector::Zero(), L)) / (2 * h);
    EXPECT_TRUE(A.col(j).isApprox(col, 1e-7) || (A.col(j) - col).norm() < 1e-8) << "column " << j;
  }
}

TEST(Lqr, GainStabilisesTheLinearisation) {
  const WorkingPoint wp;
  const Eigen::Matrix<double, 5, 1> q(50, 50, 1, 1, 30);
  const Eigen::Matrix<double, 2, 5> K = LqrGain(wp, 0.5, q, Eigen::Vector2d(5, 5), {});
  const Eigen::Matrix<double, 5, 5> closed = LinearizedA(wp, 0.5) - SdcB() * K;
  EXPECT_LT(closed.eigenvalues().real().maxCoeff(), 0.0);
}

TEST(Lqr, ControllerAppliesConstantGain) {
  ControllerConfig config;
  config.type = ControllerType::kLqr;
  const Controller controller(config);
  ControllerMemory memory;
  const StateVector s1(-3, 3, 0, 0, 0), s2(1, 0.5, 1.0, 0.3, 0.2);
  const auto K = LqrGain(config.working_point, 0.5, config.cost_params.q_base, config.r_diag, {});
  EXPECT_TRUE(controller.Compute(At(s1), &memory).u.isApprox(-K * ErrorCoordinates(s1, {3, 1})));
  EXPECT_TRUE(controller.Compute(At(s2), &memory).u.isApprox(-K * ErrorCoordinates(s2, {3, 1})));
}

}  // namespace
}  // namespace testbed::controllers
