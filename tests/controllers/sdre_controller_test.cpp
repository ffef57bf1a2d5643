// The SDRE controller: the control law u = −R⁻¹BᵀP e, the nearest-obstacle rule, the warm
// start, the documented fallback when the Riccati equation has no stabilising solution,
// and a non-finite measurement survived.
#include "controllers/sdre_controller.h"

#include <gtest/gtest.h>

#include <numbers>

#include "controllers/cost_shaping.h"

namespace testbed::controllers {
namespace {

constexpr double kWheelbase = 0.5;

Observation At(const StateVector& s, const std::vector<Eigen::Vector2d>& centres = {}) {
  Observation obs;
  obs.state = s;
  obs.goal = Eigen::Vector2d(3, 1);
  for (const Eigen::Vector2d& c : centres) {
    ObstacleObservation o;
    o.centre = c;
    obs.obstacles.push_back(o);
  }
  return obs;
}

struct Sdre {
  SdreController controller{ControllerConfig{}, kWheelbase};
  std::unique_ptr<ControllerState> state = controller.MakeState();
  SdreState& memory() { return static_cast<SdreState&>(*state); }
  ControlOutput Step(const Observation& obs) { return controller.Compute(obs, state.get()); }
};

TEST(SdreController, LawIsMinusRInverseBTransposePE) {
  Sdre sdre;
  const Observation obs = At(StateVector(-3, 3, 0.2, 0.5, 0.1), {Eigen::Vector2d(0, 2)});
  const ControlOutput out = sdre.Step(obs);
  ASSERT_EQ(RiccatiStepOf(out).status, math::CareStatus::kOk);

  const ControllerConfig& c = sdre.controller.config();
  const SdreConfig& law = std::get<SdreConfig>(c.law);
  const StateVector e = ErrorCoordinates(obs.state, obs.goal);
  const QDiagonal q =
      ShapedQDiagonal(law.cost, {WeightsOf(c.law)->q_base, law.epsilon, e, obs.state.head<2>(), obs.obstacles[0].centre});
  const math::CareResult ref = math::SolveCare(SdcA(obs.state, sdre.controller.sdc()), SdcB(),
                                               Eigen::MatrixXd(q.asDiagonal()),
                                               Eigen::MatrixXd(WeightsOf(c.law)->r_diag.asDiagonal()));
  ASSERT_EQ(ref.status, math::CareStatus::kOk);
  const Eigen::Vector2d expected = -(WeightsOf(c.law)->r_diag.cwiseInverse().asDiagonal() * SdcB().transpose() * ref.P * e);
  EXPECT_TRUE(out.u.isApprox(expected, 1e-8)) << out.u.transpose() << " vs " << expected.transpose();
  EXPECT_EQ(RiccatiStepOf(out).q_diag, q);
  EXPECT_FALSE(RiccatiStepOf(out).fallback);
  EXPECT_TRUE(sdre.memory().care.has_p());
}

TEST(SdreController, UsesTheRobotsWheelbaseAndTheConfiguredAlpha) {
  ControllerConfig config;
  std::get<SdreConfig>(config.law).alpha = {0.2, 0.8, 0.4};
  std::get<SdreConfig>(config.law).v_floor = 0.05;
  const SdreController controller(config, 0.7);
  EXPECT_EQ(controller.sdc().wheelbase, 0.7);
  EXPECT_EQ(controller.sdc().alpha, Eigen::Vector3d(0.2, 0.8, 0.4));
  EXPECT_EQ(controller.sdc().v_floor, 0.05);
}

TEST(SdreController, WarmStartIsUsedOnTheNextStep) {
  Sdre sdre;
  EXPECT_FALSE(sdre.Step(At(StateVector(-3, 3, 0.2, 0.5, 0.1))).warm_solve);
  EXPECT_TRUE(sdre.Step(At(StateVector(-2.995, 3, 0.2, 0.5, 0.1))).warm_solve);
}

TEST(SdreController, CostUsesTheNearestObstacleHeldOnesIncluded) {
  Sdre a, b, c;
  const StateVector s(0, 0, 0.1, 0.5, 0.0);
  const Eigen::Vector2d near(0.5, 0.5), far(-4, 4);
  const ControlOutput both = a.Step(At(s, {far, near}));
  const ControlOutput only_near = b.Step(At(s, {near}));
  EXPECT_EQ(RiccatiStepOf(both).q_diag, RiccatiStepOf(only_near).q_diag);
  EXPECT_EQ(both.u, only_near.u);
  // A held measurement (this step's was lost) is still the best estimate there is.
  Observation near_held = At(s, {far, near});
  near_held.obstacles[1].seen = false;
  near_held.obstacles[1].age = 0.05;
  EXPECT_EQ(RiccatiStepOf(c.Step(near_held)).q_diag, RiccatiStepOf(both).q_diag);
  EXPECT_EQ(NearestObstacleCentre(Eigen::Vector2d(0, 0), At(s, {far, near}).obstacles), near);
  EXPECT_EQ(NearestObstacleCentre(Eigen::Vector2d(0, 0), near_held.obstacles), near);
  EXPECT_FALSE(NearestObstacleCentre(Eigen::Vector2d(0, 0), {}).has_value());
}

TEST(SdreController, SingularHeadingHoldsPreviousGain) {
  Sdre sdre;
  ASSERT_EQ(RiccatiStepOf(sdre.Step(At(StateVector(-3, 3, 3.0, 0.5, 0.1)))).status, math::CareStatus::kOk);
  const Eigen::Matrix<double, 2, 5> held = *sdre.memory().last_k;
  const Observation singular = At(StateVector(-3, 3, std::numbers::pi, 0.5, 0.1));
  const ControlOutput out = sdre.Step(singular);
  EXPECT_NE(RiccatiStepOf(out).status, math::CareStatus::kOk);
  EXPECT_TRUE(RiccatiStepOf(out).fallback);
  EXPECT_TRUE(out.u.isApprox(-held * ErrorCoordinates(singular.state, singular.goal)));
  EXPECT_TRUE(out.u.allFinite());
}

TEST(SdreController, SingularFirstStepCommandsZero) {
  Sdre sdre;
  const ControlOutput out = sdre.Step(At(StateVector(-3, 3, std::numbers::pi, 0.5, 0.1)));
  EXPECT_TRUE(RiccatiStepOf(out).fallback);
  EXPECT_EQ(out.u, InputVector::Zero());
}

TEST(SdreController, NonFiniteStateIsSurvived) {
  Sdre sdre;
  const ControlOutput out = sdre.Step(At(StateVector(NAN, 3, 0.2, 0.5, 0.1)));
  EXPECT_TRUE(RiccatiStepOf(out).fallback);
  EXPECT_EQ(RiccatiStepOf(out).status, math::CareStatus::kInvalidInput);
  EXPECT_EQ(out.u, InputVector::Zero());
}

// On the start–goal line, headed at the goal with straight wheels (θ = φ = e_y = 0), and
// the obstacle on that line too, every cost steers not at all: the cost sees the obstacle
// only through a scalar distance, so it cannot tell on which side to pass, and A(x) there
// splits into an x chain (e_x, v) and a y chain (e_y, θ, φ) that Q(e), diagonal, does not
// couple; the y chain's state is zero, so ω = 0 (docs/paper.md, "Why the costs do not
// steer"). Off the line the same costs do steer: the test could fail.
TEST(SdreController, OnTheStartGoalLineNoCostSteers) {
  const std::vector<CostConfig> costs = {PpfCost{}, Mohammadi2016Cost{}, Rostami2018Cost{}, NoCost{}};
  for (const CostConfig& cost : costs) {
    ControllerConfig config;
    std::get<SdreConfig>(config.law).cost = cost;
    const SdreController controller(config, kWheelbase);
    for (const double x : {-3.0, 0.0, 2.5}) {
      for (const double v : {0.0, 0.5, 2.0}) {
        for (const double obstacle_x : {-4.0, 0.4, 1.5, 2.9}) {
          const Observation obs = At(StateVector(x, 1, 0, v, 0), {Eigen::Vector2d(obstacle_x, 1)});  // goal (3, 1)
          const std::unique_ptr<ControllerState> state = controller.MakeState();
          const ControlOutput out = controller.Compute(obs, state.get());
          ASSERT_EQ(RiccatiStepOf(out).status, math::CareStatus::kOk) << CostName(cost);
          EXPECT_LE(std::abs(out.u[1]), 1e-12) << CostName(cost) << " x " << x << " v " << v << " obstacle " << obstacle_x;
          EXPECT_GT(std::abs(out.u[0]), 0.0) << CostName(cost);  // it does drive towards the goal
        }
      }
    }
    // Beside the line (e_y = 0.3) the same law steers.
    const std::unique_ptr<ControllerState> state = controller.MakeState();
    const ControlOutput off = controller.Compute(At(StateVector(-3, 1.3, 0, 0.5, 0), {Eigen::Vector2d(0.4, 1)}), state.get());
    EXPECT_GT(std::abs(off.u[1]), 1e-3) << CostName(cost);
  }
}

TEST(SdreController, RejectsWhatValidateControllerRejects) {
  ControllerConfig bad_r;
  WeightsOf(&bad_r.law)->r_diag = {5.0, -1.0};
  try {
    SdreController c(bad_r, kWheelbase);
    FAIL() << "expected config::ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "R[1]");
    EXPECT_NE(std::string(e.what()).find("SdreController: R[1]: must be > 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("found -1"), std::string::npos) << e.what();
  }
  ControllerConfig bad_alpha;
  std::get<SdreConfig>(bad_alpha.law).alpha = {0.5, 0.5, 0.5};
  EXPECT_THROW(SdreController(bad_alpha, kWheelbase), config::ConfigError);
  ControllerConfig lqr;
  lqr.law = LqrConfig{};
  EXPECT_THROW(SdreController(lqr, kWheelbase), config::ConfigError);
}

}  // namespace
}  // namespace testbed::controllers
