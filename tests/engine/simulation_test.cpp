// Whole runs on the kinematic plant: closed-loop convergence, zero-order hold at the
// control period, collision outcomes, metrics definitions, determinism; and a free
// obstacle on both plants.
#include "engine/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/kinematic_plant.h"


namespace testbed::engine {
namespace {

scene::Scene StraightRun(double obstacle_y, const controllers::CostConfig& cost) {
  scene::Scene scene;
  scene.name = "straight";
  scene.duration = 12.0;
  scene.goal.position = {6, 0};
  scene::ObstacleConfig ob;
  ob.name = "ob";
  ob.motion = scene::FixedMotion{{3, obstacle_y}};
  scene.obstacles.push_back(ob);
  scene.controller.law = controllers::SdreConfig{cost};
  return scene;
}

TEST(Simulation, PlainSdreReachesTheGoalStably) {
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.goal.position = {3, 1};
  scene.start = controllers::StateVector(-3, 3, 0, 0, 0);
  const RunResult r = RunScene(scene);
  EXPECT_LT(r.metrics.final_error, scene.goal.tolerance);
  ASSERT_TRUE(r.metrics.settle_time.has_value());
  EXPECT_GE(*r.metrics.settle_time, *r.metrics.reach_time);
  EXPECT_EQ(r.metrics.LawValue("riccati_failures"), 0.0);
  EXPECT_FALSE(r.metrics.numerical_failure.has_value());
  EXPECT_EQ(r.metrics.control_steps, 1200);
  EXPECT_EQ(r.trajectory.size(), 1200u);
}

TEST(Simulation, ObstacleOnTheLineCollidesAndOffTheLineDoesNot) {
  const RunResult on = RunScene(StraightRun(0.0, controllers::NoCost{}));
  ASSERT_TRUE(on.metrics.collision);
  EXPECT_EQ(on.metrics.collisions.front().name, "ob");
  EXPECT_LE(on.metrics.min_clearance, 0.0);
  // Body front reaches the cylinder when the rear axle is at 3 − 0.25 − 0.6.
  const RunResult off = RunScene(StraightRun(1.5, controllers::NoCost{}));
  EXPECT_FALSE(off.metrics.collision);
  EXPECT_NEAR(off.metrics.min_clearance, 1.5 - 0.25 - 0.225, 0.02);
}

// A free obstacle (mass given) on the line: on the dynamic plant what the controller and
// the trajectory see is where Bullet has pushed it; the kinematic plant cannot push, so
// there it stays on its (fixed) motion.
TEST(Simulation, FreeObstacleIsSeenWhereThePlantHasIt) {
  scene::Scene scene = StraightRun(0.0, controllers::NoCost{});
  scene.duration = 6.0;
  scene.obstacles[0].shape.type = scene::ShapeType::kBox;
  scene.obstacles[0].shape.size = Eigen::Vector3d(0.4, 0.4, 0.4);
  scene.obstacles[0].mass = 2.0;
  scene.plant = scene::PlantType::kDynamic;
  const RunResult dyn = RunScene(scene);
  ASSERT_TRUE(dyn.metrics.collision);
  EXPECT_GT(dyn.trajectory.back().obstacles[0].x(), 3.5);  // shoved ahead of the robot
  EXPECT_GT(dyn.trajectory.back().obstacles[0].x(), dyn.trajectory.back().state[0]);
  scene.plant = scene::PlantType::kKinematic;
  const RunResult kin = RunScene(scene);
  EXPECT_TRUE(kin.metrics.collision);
  EXPECT_EQ(kin.trajectory.back().obstacles[0], Eigen::Vector2d(3.0, 0.0));
}

TEST(Simulation, StopOnCollisionEndsTheRun) {
  scene::Scene scene = StraightRun(0.0, controllers::NoCost{});
  scene.stop_on_collision = true;
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.collision);
  EXPECT_TRUE(r.metrics.stopped_early);
  EXPECT_NEAR(r.metrics.simulated_time, r.metrics.collisions.front().time, 1.5e-3);
}

// The run's end is the state at t = duration: the last control step's state carried by its
// applied input over that control period's physics steps, exactly (kinematic plant).
TEST(Simulation, TheEndIsTheStateAtTheDurationAfterTheLastHeldInput) {
  scene::Scene scene = StraightRun(0.4, controllers::PpfCost{});
  scene.duration = 2.0;
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.end.has_value());
  EXPECT_EQ(r.end->time, 2.0);
  EXPECT_EQ(r.trajectory.back().time, 1.99);
  KinematicPlantState state{0, r.trajectory.back().state};
  const KinematicPlantModel model{scene.robot.wheelbase, scene.robot.max_steer, scene.dt};
  for (int k = 0; k < 10; ++k) StepKinematic(model, r.trajectory.back().applied, &state);
  EXPECT_EQ(r.end->state, state.s);
  EXPECT_TRUE(r.end->commanded.array().isNaN().all());
  EXPECT_TRUE(r.end->applied.array().isNaN().all());
  EXPECT_TRUE(r.end->law_values.empty());
  ASSERT_EQ(r.end->obstacles.size(), 1u);
  EXPECT_EQ(r.end->obstacles[0], Eigen::Vector2d(3, 0.4));
  EXPECT_EQ(r.end->clearances.size(), 1u);
}

// A run that stopped before its duration has no end: its last state is the last control
// step's (the metrics keep when it stopped).
TEST(Simulation, ARunStoppedEarlyHasNoEnd) {
  scene::Scene scene = StraightRun(0.0, controllers::NoCost{});
  scene.stop_on_collision = true;
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.stopped_early);
  EXPECT_FALSE(r.end.has_value());
}

TEST(Simulation, InputIsHeldBetweenControlSteps) {
  scene::Scene scene = StraightRun(5.0, controllers::PpfCost{});
  scene.duration = 1.0;
  scene.control_period = 0.05;
  struct Recorder : RunObserver {
    std::vector<double> control_times;
    std::vector<double> state_times;
    void OnControlStep(const ControlSample& s) override { control_times.push_back(s.time); }
    void OnPhysicsStep(double t, const controllers::StateVector&,
                       const std::vector<Eigen::Vector2d>&) override { state_times.push_back(t); }
  } rec;
  RunScene(scene, &rec);
  ASSERT_EQ(rec.control_times.size(), 20u);
  EXPECT_NEAR(rec.control_times[1], 0.05, 1e-12);
  // The start (t = 0), then every one of the 1000 physics steps.
  ASSERT_EQ(rec.state_times.size(), 1001u);
  EXPECT_EQ(rec.state_times.front(), 0.0);
  EXPECT_NEAR(rec.state_times.back(), 1.0, 1e-12);
}

TEST(Simulation, PathLengthOfAStraightRunIsTheTotalVariationOfX) {
  const RunResult r = RunScene(StraightRun(5.0, controllers::NoCost{}));
  double max_abs_y = 0.0, variation = 0.0;
  for (size_t k = 1; k < r.trajectory.size(); ++k) {
    variation += std::abs(r.trajectory[k].state[0] - r.trajectory[k - 1].state[0]);
    max_abs_y = std::max(max_abs_y, std::abs(r.trajectory[k].state[1]));
  }
  EXPECT_LT(max_abs_y, 1e-9);  // the x and y chains decouple at θ = 0
  // Along a line the path length is Σ|Δx|; the 10 ms samples miss at most the last step.
  EXPECT_NEAR(r.metrics.path_length, variation, 2e-3);
  EXPECT_GT(r.metrics.path_length, 6.0 - r.metrics.final_error);
}

TEST(Simulation, SaturationClipsAndIsCounted) {
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.robot.saturate_inputs = true;
  scene.robot.max_accel = 0.2;
  const RunResult r = RunScene(scene);
  EXPECT_GT(r.metrics.saturated_steps, 0);
  for (const ControlSample& s : r.trajectory) EXPECT_LE(std::abs(s.applied[0]), 0.2);
  EXPECT_TRUE(r.metrics.admissible);
}

TEST(Simulation, InadmissibleInputsAreReported) {
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.robot.max_accel = 0.01;  // far below what the controller commands
  const RunResult r = RunScene(scene);
  EXPECT_FALSE(r.metrics.admissible);
  // Counted in control steps (each breaking a limit in one of its physics steps), per limit.
  EXPECT_GT(r.metrics.inadmissible_control_steps, 0);
  EXPECT_LE(r.metrics.inadmissible_control_steps, r.metrics.control_steps);
  const LimitRecord& a = r.metrics.limits[static_cast<int>(Limit::kAccel)];
  EXPECT_EQ(a.limit, 0.01);
  EXPECT_EQ(a.control_steps, r.metrics.inadmissible_control_steps);
  EXPECT_GT(a.worst, 0.01);
  ASSERT_TRUE(a.first_time);
  double worst = 0.0;
  for (const ControlSample& s : r.trajectory) worst = std::max(worst, std::abs(s.applied[0]));
  EXPECT_EQ(a.worst, worst);  // applied inputs are held over their control step
  EXPECT_EQ(r.metrics.limits[static_cast<int>(Limit::kSteer)].control_steps, 0);
  EXPECT_FALSE(r.metrics.limits[static_cast<int>(Limit::kSteer)].first_time);
}

// The safety filter in a run: its metrics are its steps' sums, the commanded input is the
// nominal one bit for bit wherever no row held it, a filtered run is admissible, and a
// scene without obstacles only gets the limits enforced.
// The filtered steps' counts summed, and the steps no row held (u must be u_nom there).
struct FilterTally {
  long active = 0, bound = 0, limit = 0, left_alone = 0;
  double min_barrier = INFINITY;
};

FilterTally TallyFilterSteps(const RunResult& r) {
  FilterTally t;
  for (const ControlSample& s : r.trajectory) {
    EXPECT_TRUE(s.filter.present);
    t.active += s.filter.active_obstacle_rows > 0;
    t.bound += s.filter.input_bound_active;
    t.limit += s.filter.limit_active;
    t.min_barrier = std::min(t.min_barrier, s.filter.min_barrier);
    if (s.filter.active_obstacle_rows == 0 && !s.filter.input_bound_active && !s.filter.limit_active) {
      ++t.left_alone;
      EXPECT_TRUE((s.commanded.array() == s.nominal.array()).all()) << "t = " << s.time;
    }
  }
  return t;
}

TEST(Simulation, SafetyFilterMetricsAreItsStepsSums) {
  long left_alone = 0;
  // ppf drives into an obstacle on its line unfiltered; plain SDRE passes one 1 m off it.
  for (const auto& [y, cost] : {std::pair<double, controllers::CostConfig>{0.0, controllers::PpfCost{}},
                                {1.0, controllers::NoCost{}}}) {
    scene::Scene scene = StraightRun(y, cost);
    scene.controller.safety_filter = controllers::CbfFilterConfig{};
    const RunResult r = RunScene(scene);
    ASSERT_TRUE(r.metrics.filter);
    const FilterMetrics& f = *r.metrics.filter;
    const FilterTally t = TallyFilterSteps(r);
    left_alone += t.left_alone;
    EXPECT_EQ(f.barrier_active_steps, t.active);
    EXPECT_EQ(f.input_bound_active_steps, t.bound);
    EXPECT_EQ(f.limit_active_steps, t.limit);
    EXPECT_EQ(f.min_barrier, t.min_barrier);
    EXPECT_EQ(f.slack_steps, 0);
    EXPECT_EQ(f.failures, 0);
    EXPECT_FALSE(r.metrics.collision) << "obstacle at y = " << y;
    EXPECT_TRUE(r.metrics.admissible);
  }
  EXPECT_GT(left_alone, 0);
  EXPECT_TRUE(RunScene(StraightRun(0.0, controllers::PpfCost{})).metrics.collision);
  EXPECT_FALSE(RunScene(StraightRun(0.0, controllers::PpfCost{})).metrics.filter);
}

TEST(Simulation, SafetyFilterWithoutObstaclesOnlyEnforcesTheLimits) {
  scene::Scene scene;
  scene.name = "bare";
  scene.duration = 3.0;
  scene.goal.position = {6, 0};
  scene.controller.safety_filter = controllers::CbfFilterConfig{};
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.filter);
  EXPECT_EQ(r.metrics.filter->barrier_active_steps, 0);
  EXPECT_GT(r.metrics.filter->input_bound_active_steps, 0);  // the SDRE asks for more than 5 m/s²
  EXPECT_TRUE(std::isinf(r.metrics.filter->min_barrier));
  EXPECT_TRUE(r.metrics.admissible);
  EXPECT_LE(r.metrics.max_abs_a, scene.robot.max_accel);
}

// Times on the step grid are the doubles nearest to their decimal values: 1 ms steps
// sum to 0.01 s per control step exactly as 0.01 is written, never 0.010000000000000002.
TEST(Simulation, TimesLieOnTheDecimalGrid) {
  const RunResult r = RunScene(StraightRun(5.0, controllers::NoCost{}));
  ASSERT_GT(r.trajectory.size(), 100u);
  for (size_t k = 0; k < r.trajectory.size(); ++k) {
    EXPECT_EQ(r.trajectory[k].time, static_cast<double>(k) / 100.0) << k;  // correctly rounded k/100
  }
}

TEST(Simulation, SameSceneGivesIdenticalRuns) {
  const scene::Scene scene = StraightRun(0.8, controllers::PpfCost{});
  const RunResult a = RunScene(scene), b = RunScene(scene);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t k = 0; k < a.trajectory.size(); ++k) {
    EXPECT_EQ(a.trajectory[k].state, b.trajectory[k].state) << k;
    EXPECT_EQ(a.trajectory[k].commanded, b.trajectory[k].commanded) << k;
  }
  EXPECT_EQ(a.metrics.min_clearance, b.metrics.min_clearance);
  EXPECT_EQ(a.metrics.path_length, b.metrics.path_length);
}

// With a sensing block the controller sees measurements, but contacts and clearance come
// from the truth: a filter shown the obstacle 3 m off the line drives into the real one.
TEST(Simulation, CollisionsAndClearanceUseTheTruthNotTheMeasurement) {
  scene::Scene scene = StraightRun(0.0, controllers::PpfCost{});
  scene.controller.safety_filter = controllers::CbfFilterConfig{};
  ASSERT_FALSE(RunScene(scene).metrics.collision);
  scene.sensing.obstacles.position_bias = {0.0, 3.0};
  const RunResult r = RunScene(scene);
  EXPECT_TRUE(r.metrics.collision);
  EXPECT_LE(r.metrics.min_clearance, 0.0);
  const ControlSample& last = r.trajectory.back();
  EXPECT_EQ(last.obstacles[0], Eigen::Vector2d(3, 0));
  ASSERT_TRUE(last.sensing);
  EXPECT_EQ(last.sensing->obstacles[0].centre, Eigen::Vector2d(3, 3));
  ASSERT_TRUE(r.metrics.sensing);
  EXPECT_NEAR(r.metrics.sensing->position_error_max, 3.0, 1e-12);
}

TEST(Simulation, InputDelayHandsEachCommandKControlPeriodsLater) {
  scene::Scene scene = StraightRun(0.8, controllers::PpfCost{});
  const long k = 3;
  scene.sensing.actuation.input_delay = k * scene.control_period;
  const RunResult r = RunScene(scene);
  ASSERT_GT(r.trajectory.size(), 100u);
  for (size_t j = 0; j < r.trajectory.size(); ++j) {
    const controllers::InputVector expected =
        j < static_cast<size_t>(k) ? controllers::InputVector::Zero() : r.trajectory[j - k].commanded;
    EXPECT_EQ(r.trajectory[j].applied, expected) << "control step " << j;
  }
  EXPECT_NE(r.trajectory[60].commanded, r.trajectory[60].applied);
}

TEST(Simulation, NoisyRunsRepeatBitForBitAndTheSeedChangesThem) {
  scene::Scene scene = StraightRun(0.8, controllers::PpfCost{});
  scene.sensing.obstacles.position_std = 0.05;
  scene.sensing.state.noise_std.setConstant(0.001);
  scene.sensing.actuation.disturbance.accel_std = 0.1;
  const RunResult a = RunScene(scene), b = RunScene(scene);
  scene.seed = 1;
  const RunResult c = RunScene(scene);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t k = 0; k < a.trajectory.size(); ++k) EXPECT_EQ(a.trajectory[k].state, b.trajectory[k].state) << k;
  EXPECT_NE(a.trajectory.back().state, c.trajectory.back().state);
}

TEST(Simulation, SensingAtItsDefaultsIsTheIdealRun) {
  const scene::Scene ideal = StraightRun(0.8, controllers::PpfCost{});
  scene::Scene seeded = ideal;
  seeded.seed = 12;
  const RunResult a = RunScene(ideal), b = RunScene(seeded);
  EXPECT_FALSE(b.metrics.sensing);
  EXPECT_FALSE(b.trajectory.back().sensing);
  EXPECT_EQ(a.trajectory.back().state, b.trajectory.back().state);
}

TEST(Simulation, BadTimingIsRejectedWithTheValues) {
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.control_period = 0.0105;
  try {
    RunScene(scene);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "control_period");
    EXPECT_NE(std::string(e.what()).find("RunScene: control_period: control_period = 0.0105 s is not "
                                         "a whole multiple of dt = 0.001 s (ratio 10.5)"),
              std::string::npos)
        << e.what();
  }
}

// The runner validates a scene built in code with the loader's rules.
TEST(Simulation, InvalidSceneIsRejectedBeforeAnythingRuns) {
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.obstacles.push_back(scene.obstacles.front());  // a second "ob"
  EXPECT_THROW(RunScene(scene), config::ConfigError);
  scene = StraightRun(5.0, controllers::NoCost{});
  scene.start[controllers::kPhi] = 0.7;  // beyond robot.max_steer = 0.6
  try {
    RunScene(scene);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "start.phi");
  }
}

// Controllers see each obstacle's centre, velocity and footprint, and the robot's size.
TEST(Simulation, ObservationCarriesObstacleVelocityAndShape) {
  struct Recorder final : RunObserver {
    std::vector<controllers::Observation> seen;
    void OnObservation(const controllers::Observation& o) override { seen.push_back(o); }
  } recorder;
  scene::Scene scene = StraightRun(5.0, controllers::NoCost{});
  scene.obstacles[0].motion = scene::ConstantVelocityMotion{{3, 5}, {0.1, -0.2}};
  scene.obstacles[0].shape.type = scene::ShapeType::kBox;
  scene.obstacles[0].shape.size = {0.4, 0.6, 1.0};
  scene.obstacles[0].shape.yaw = 0.3;
  scene.robot.body.length = 0.8;
  scene.duration = 0.05;
  const RunResult r = RunScene(scene, &recorder);
  ASSERT_EQ(recorder.seen.size(), r.trajectory.size());
  for (size_t k = 0; k < r.trajectory.size(); ++k) {
    const controllers::Observation& o = recorder.seen[k];
    EXPECT_EQ(o.time, r.trajectory[k].time);
    EXPECT_EQ(o.state, r.trajectory[k].state);
    EXPECT_EQ(o.goal, scene.goal.position);
    ASSERT_EQ(o.obstacles.size(), 1u);
    EXPECT_EQ(o.obstacles[0].centre, r.trajectory[k].obstacles[0]);
    EXPECT_EQ(o.obstacles[0].velocity, Eigen::Vector2d(0.1, -0.2));
    EXPECT_EQ(o.obstacles[0].footprint.kind, controllers::ObstacleFootprint::Kind::kBox);
    EXPECT_EQ(o.obstacles[0].footprint.half_extents, Eigen::Vector2d(0.2, 0.3));
    EXPECT_EQ(o.obstacles[0].footprint.yaw, 0.3);
    EXPECT_TRUE(o.obstacles[0].seen);
    EXPECT_EQ(o.obstacles[0].age, 0.0);
    EXPECT_EQ(o.robot.wheelbase, scene.robot.wheelbase);
    EXPECT_EQ(o.robot.body_length, 0.8);
  }
}

}  // namespace
}  // namespace testbed::engine

namespace testbed::engine {
namespace {

// Simulation is RunScene stepped from outside: the same run, and the observation pending
// at each control step is the one the law is given.
TEST(SimulationStepping, StepsToTheSameRunAsRunScene) {
  scene::Scene scene = StraightRun(0.1, controllers::PpfCost{});
  scene.duration = 2.0;
  const scene::ValidScene valid(scene);
  const RunResult whole = RunScene(valid);
  Simulation stepped(valid);
  long steps = 0;
  while (const controllers::Observation* pending = stepped.Pending()) {
    EXPECT_DOUBLE_EQ(pending->time, whole.trajectory[static_cast<size_t>(steps)].time);
    EXPECT_EQ(stepped.MetricsSoFar().control_steps, steps);
    stepped.Control();
    ++steps;
  }
  EXPECT_EQ(steps, 200);
  EXPECT_DOUBLE_EQ(stepped.time(), 2.0);
  EXPECT_THROW(stepped.Control(), std::logic_error);
  const RunResult r = stepped.Finish();
  ASSERT_EQ(r.trajectory.size(), whole.trajectory.size());
  for (size_t i = 0; i < r.trajectory.size(); ++i) {
    EXPECT_EQ(r.trajectory[i].state, whole.trajectory[i].state) << i;
    EXPECT_EQ(r.trajectory[i].commanded, whole.trajectory[i].commanded) << i;
  }
  EXPECT_EQ(r.metrics.final_error, whole.metrics.final_error);
  EXPECT_EQ(r.metrics.min_clearance, whole.metrics.min_clearance);
  EXPECT_THROW(stepped.Finish(), std::logic_error);
}

// A collision stop ends the stepping at the step after the contact, as it ends RunScene.
TEST(SimulationStepping, ACollisionStopEndsIt) {
  scene::Scene scene = StraightRun(0.0, controllers::NoCost{});
  scene.stop_on_collision = true;
  const scene::ValidScene valid(scene);
  const RunResult whole = RunScene(valid);
  ASSERT_TRUE(whole.metrics.stopped_early);
  Simulation stepped(valid);
  while (stepped.Pending()) stepped.Control();
  const RunResult r = stepped.Finish();
  EXPECT_TRUE(r.metrics.stopped_early);
  EXPECT_EQ(r.trajectory.size(), whole.trajectory.size());
  EXPECT_EQ(r.metrics.simulated_time, whole.metrics.simulated_time);
}

}  // namespace
}  // namespace testbed::engine
