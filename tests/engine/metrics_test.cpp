// Admissibility is counted in control steps (one breaks a limit when any of its physics
// steps does), per limit with its worst value and first time; the state at t = 0 counts
// with the first control step.
#include "engine/metrics.h"

#include <gtest/gtest.h>

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

TEST(MetricsAccumulator, CountsControlStepsThatBreakALimitPerLimit) {
  scene::Scene scene;
  scene.robot.max_speed = 1.0;
  scene.robot.max_accel = 2.0;
  MetricsAccumulator acc(scene);
  const InputVector within(1.0, 0.0), too_hard(3.0, 0.0);
  const StateVector slow(0, 0, 0, 0.5, 0), fast(0, 0, 0, 1.5, 0);
  acc.OnState(0.0, fast, InputVector::Zero());  // the start, with control step 0
  acc.OnControl(within, false, false);    // control step 0: fine physics steps
  acc.OnState(0.001, slow, within);
  acc.OnControl(too_hard, false, false);  // control step 1: a broken in both steps
  acc.OnState(0.002, slow, too_hard);
  acc.OnState(0.003, fast, too_hard);            // and v in the second
  acc.OnControl(within, false, false);    // control step 2: fine
  acc.OnState(0.004, slow, within);
  const RunMetrics m = acc.Finish();
  EXPECT_FALSE(m.admissible);
  EXPECT_EQ(m.control_steps, 3);
  EXPECT_EQ(m.inadmissible_control_steps, 2);  // steps 0 (its start state) and 1
  const LimitRecord& a = m.limits[static_cast<int>(Limit::kAccel)];
  EXPECT_EQ(a.limit, 2.0);
  EXPECT_EQ(a.control_steps, 1);
  EXPECT_EQ(a.worst, 3.0);
  EXPECT_EQ(a.first_time, 0.002);
  const LimitRecord& v = m.limits[static_cast<int>(Limit::kSpeed)];
  EXPECT_EQ(v.control_steps, 2);
  EXPECT_EQ(v.worst, 1.5);
  EXPECT_EQ(v.first_time, 0.0);
  EXPECT_EQ(m.limits[static_cast<int>(Limit::kSteerRate)].control_steps, 0);
  EXPECT_EQ(m.limits[static_cast<int>(Limit::kSteerRate)].worst, 0.0);
}

TEST(MetricsAccumulator, WithinEveryLimitIsAdmissible) {
  scene::Scene scene;
  MetricsAccumulator acc(scene);
  acc.OnState(0.0, StateVector::Zero(), InputVector::Zero());
  acc.OnControl(InputVector(0.5, 0.5), false, false);
  acc.OnState(0.001, StateVector(0, 0, 0, 0.1, 0.1), InputVector(0.5, 0.5));
  const RunMetrics m = acc.Finish();
  EXPECT_TRUE(m.admissible);
  EXPECT_EQ(m.inadmissible_control_steps, 0);
  for (const LimitRecord& r : m.limits) EXPECT_FALSE(r.first_time);
  EXPECT_STREQ(LimitName(Limit::kSteerRate), "omega");
  EXPECT_STREQ(LimitUnit(Limit::kAccel), "m/s^2");
}

// The measured φ may pass max_steer by kDynamicSteerTolerance on the dynamic plant (its
// joint limit is soft) and by nothing on the kinematic one; the speed has no tolerance on
// either, and the tolerance is reported with its limit.
TEST(MetricsAccumulator, TheSteeringAngleHasATolerance1e3RadOnTheDynamicPlantOnly) {
  const auto steer_broken = [](scene::PlantType plant, double past, Limit limit) {
    scene::Scene scene;
    scene.plant = plant;
    MetricsAccumulator acc(scene);
    StateVector s(0, 0, 0, 0, scene.robot.max_steer + past);
    if (limit == Limit::kSpeed) s = StateVector(0, 0, 0, scene.robot.max_speed + past, 0);
    acc.OnState(0.0, s, InputVector::Zero());
    acc.OnControl(InputVector::Zero(), false, false);
    const RunMetrics m = acc.Finish();
    return std::pair{m.limits[static_cast<int>(limit)].control_steps > 0, m.limits[static_cast<int>(limit)].tolerance};
  };
  EXPECT_EQ(kDynamicSteerTolerance, 1e-3);
  EXPECT_EQ(steer_broken(scene::PlantType::kDynamic, 0.9e-3, Limit::kSteer), std::pair(false, 1e-3));
  EXPECT_EQ(steer_broken(scene::PlantType::kDynamic, 1.1e-3, Limit::kSteer), std::pair(true, 1e-3));
  EXPECT_EQ(steer_broken(scene::PlantType::kKinematic, 1e-6, Limit::kSteer), std::pair(true, 0.0));
  EXPECT_EQ(steer_broken(scene::PlantType::kDynamic, 1e-6, Limit::kSpeed), std::pair(true, 0.0));
}

}  // namespace
}  // namespace testbed::engine
