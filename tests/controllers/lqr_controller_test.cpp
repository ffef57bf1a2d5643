// The LQR baseline: the Jacobian at the working point, a stabilising gain, the constant
// law on the error coordinates, and a working point without a stabilising solution.
#include "controllers/lqr_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "controllers/sdc_factorization.h"

namespace testbed::controllers {
namespace {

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
  const LqrSolution lqr = SolveLqr(wp, 0.5, q, Eigen::Vector2d(5, 5), {});
  ASSERT_EQ(lqr.status, math::CareStatus::kOk);
  const Eigen::Matrix<double, 5, 5> closed = LinearizedA(wp, 0.5) - SdcB() * lqr.K;
  EXPECT_LT(closed.eigenvalues().real().maxCoeff(), 0.0);
}

TEST(Lqr, ControllerAppliesConstantGain) {
  ControllerConfig config;
  config.law = LqrConfig{};
  const LqrController controller(config, 0.5);
  const std::unique_ptr<ControllerState> state = controller.MakeState();
  const LqrSolution lqr = SolveLqr(WorkingPoint{}, 0.5, WeightsOf(config.law)->q_base, WeightsOf(config.law)->r_diag, {});
  EXPECT_EQ(controller.gain(), lqr.K);
  for (const StateVector& s : {StateVector(-3, 3, 0, 0, 0), StateVector(1, 0.5, 1.0, 0.3, 0.2)}) {
    Observation obs;
    obs.state = s;
    obs.goal = Eigen::Vector2d(3, 1);
    const ControlOutput out = controller.Compute(obs, state.get());
    EXPECT_TRUE(out.u.isApprox(-lqr.K * ErrorCoordinates(s, obs.goal)));
    EXPECT_EQ(RiccatiStepOf(out).q_diag, WeightsOf(config.law)->q_base);
    EXPECT_FALSE(RiccatiStepOf(out).fallback);
  }
}

TEST(Lqr, UnstabilisableWorkingPointIsAConfigurationError) {
  // With v = 0 and φ = 0 the heading row of the linearisation vanishes: θ is uncontrollable.
  ControllerConfig config;
  config.law = LqrConfig{{0.7, 0.0, 0.0}};
  EXPECT_NE(SolveLqr({0.7, 0.0, 0.0}, 0.5, WeightsOf(config.law)->q_base, WeightsOf(config.law)->r_diag, {}).status, math::CareStatus::kOk);
  try {
    LqrController c(config, 0.5);
    FAIL() << "expected config::ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "working_point");
    EXPECT_NE(std::string(e.what()).find("no stabilising Riccati solution at the working point"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::controllers
