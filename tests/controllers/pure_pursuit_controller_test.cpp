// Pure pursuit with time-to-collision braking: the time to collision of the defining
// cases (closing head-on, overlapping, receding, standing still), braking exactly while it
// is below ttc_brake, steering towards the goal, and inputs within the limits shown.
#include "controllers/pure_pursuit_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace testbed::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The robot at the origin heading +x at speed v, its bounding disc centred on the body box.
Observation Robot(double v) {
  Observation obs;
  obs.state << 0, 0, 0, v, 0;
  obs.goal = {10, 0};
  return obs;
}

// The robot's body-box centre and bounding radius for the default geometry (m).
double CentreX(const Observation& o) { return o.robot.body_length / 2 - o.robot.body_rear_overhang; }
double Radius(const Observation& o) { return 0.5 * std::hypot(o.robot.body_length, o.robot.body_width); }

ObstacleObservation Disc(double x, double y, double vx, double vy, double r = 0.25) {
  ObstacleObservation ob;
  ob.centre = {x, y};
  ob.velocity = {vx, vy};
  ob.footprint.radius = r;
  return ob;
}

TEST(TimeToCollision, ClosingHeadOnIsTheGapOverTheClosingSpeed) {
  Observation o = Robot(1.0);
  o.obstacles = {Disc(5.0, 0.0, -1.0, 0.0)};
  const double gap = 5.0 - CentreX(o) - (Radius(o) + 0.25 + 0.1);
  EXPECT_NEAR(TimeToCollision(o, 0.1), gap / 2.0, 1e-12);
}

TEST(TimeToCollision, OverlappingIsZeroRecedingOrStillIsInfinite) {
  Observation o = Robot(1.0);
  o.obstacles = {Disc(CentreX(o) + 0.3, 0.0, 0.0, 0.0)};
  EXPECT_EQ(TimeToCollision(o, 0.0), 0.0);
  o.obstacles = {Disc(5.0, 0.0, 2.0, 0.0)};  // faster away than the robot follows
  EXPECT_EQ(TimeToCollision(o, 0.0), kInf);
  o = Robot(0.0);
  o.obstacles = {Disc(5.0, 0.0, 0.0, 0.0)};
  EXPECT_EQ(TimeToCollision(o, 0.0), kInf);
  o.obstacles = {Disc(5.0, 3.0, -1.0, 0.0)};  // passes wide
  EXPECT_EQ(TimeToCollision(o, 0.0), kInf);
  o.obstacles = {};
  EXPECT_EQ(TimeToCollision(o, 0.0), kInf);
}

struct Law {
  ControllerConfig config = [] {
    ControllerConfig c;
    c.law = PurePursuitConfig{};
    return c;
  }();
  PurePursuitController controller{config, 0.5};
  std::unique_ptr<ControllerState> state = controller.MakeState();
  ControlOutput Step(const Observation& o) { return controller.Compute(o, state.get()); }
};

TEST(PurePursuitController, BrakesExactlyWhileTheTimeToCollisionIsBelowTtcBrake) {
  Law law;
  Observation o = Robot(1.0);
  o.obstacles = {Disc(3.0, 0.0, -1.0, 0.0)};  // ttc well below 1.5 s
  ControlOutput out = law.Step(o);
  EXPECT_EQ(out.step_values[1], 1.0);
  EXPECT_LT(out.u[kAccel], 0.0);
  o.obstacles = {Disc(30.0, 0.0, -1.0, 0.0)};  // far
  out = law.Step(o);
  EXPECT_EQ(out.step_values[1], 0.0);
  EXPECT_EQ(out.step_values[0], TimeToCollision(o, 0.1));
  EXPECT_EQ(law.controller.RunValues(*law.state), std::vector<double>{1.0});
  ASSERT_EQ(law.controller.Diagnostics().step.size(), 2u);
  EXPECT_EQ(law.controller.Diagnostics().run[0].name, "braking_steps");
}

TEST(PurePursuitController, SteersTowardsTheGoalWithinTheLimitsItIsShown) {
  Law law;
  Observation o = Robot(0.5);
  o.goal = {2.0, 3.0};  // ahead on the left
  o.limits.max_steer_rate = 0.2;
  o.limits.max_accel = 0.3;
  const ControlOutput left = law.Step(o);
  EXPECT_DOUBLE_EQ(left.u[kSteerRate], 0.2);  // clamped to the limit shown
  EXPECT_LE(std::abs(left.u[kAccel]), 0.3);
  o.goal = {2.0, -3.0};
  EXPECT_DOUBLE_EQ(law.Step(o).u[kSteerRate], -0.2);
  o.goal = {0.05, 0.0};  // inside the goal tolerance: stop
  o.state[kV] = 0.0;
  EXPECT_EQ(law.Step(o).u[kAccel], 0.0);
}

}  // namespace
}  // namespace testbed::controllers
