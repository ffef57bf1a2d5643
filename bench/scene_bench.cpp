// Wall time of whole paper scenes on the kinematic and on the Bullet dynamic plant (10 s
// simulated, 1 ms physics step, 10 ms control), reported as a real-time factor. The
// plant-only runs of the same scene (controller and collision queries replaced by a fixed
// input) are the references in the same process, so the ratios tell what control and
// collision detection cost on top of each plant. The same kinematic scene with every
// sensing and actuation source on (docs/sensing.md) against the ideal one tells what the
// sensing model costs.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/dynamic_plant.h"
#include "engine/kinematic_plant.h"
#include "engine/obstacle_motion.h"
#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace {

using testbed::scene::Scene;

Scene Load(const std::string& id) {
  return testbed::scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/" + id + ".yaml");
}

// Runs the scene once per iteration; the counter is simulated time per wall second.
void TimeRuns(benchmark::State& state, const Scene& scene) {
  double simulated = 0;
  for (auto _ : state) {
    const auto result = testbed::engine::RunScene(scene);
    simulated += result.metrics.simulated_time;
    benchmark::DoNotOptimize(result.metrics.path_length);
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_PaperScene(benchmark::State& state, const std::string& id,
                   testbed::scene::PlantType plant) {
  Scene scene = Load(id);
  scene.plant = plant;
  TimeRuns(state, scene);
}

// constant-velocity-ppf, kinematic, with every source of the sensing block on.
void BM_PaperSceneWithSensing(benchmark::State& state) {
  Scene scene = Load("constant-velocity-ppf");
  testbed::scene::SensingConfig& c = scene.sensing;
  c.obstacles.position_std = 0.05;
  c.obstacles.velocity_std = 0.05;
  c.obstacles.range = 8.0;
  c.obstacles.field_of_view = 3.0;
  c.obstacles.dropout = 0.1;
  c.obstacles.on_dropout = testbed::scene::DropoutPolicy::kExtrapolate;
  c.obstacles.latency = 0.05;
  c.state.noise_std.setConstant(0.001);
  c.state.latency = 0.02;
  c.actuation.input_delay = 0.02;
  c.actuation.disturbance.accel_std = 0.1;
  c.actuation.disturbance.yaw_rate_std = 0.01;
  TimeRuns(state, scene);
}

void BM_PlantOnly(benchmark::State& state) {
  const Scene scene = Load("constant-velocity-ppf");
  const long steps = std::lround(scene.duration / scene.dt);
  for (auto _ : state) {
    testbed::engine::KinematicPlantState s;
    s.s = scene.start;
    const testbed::engine::KinematicPlantModel model{scene.robot.wheelbase, scene.robot.max_steer, scene.dt};
    for (long k = 0; k < steps; ++k) testbed::engine::StepKinematic(model, {0.1, 0.01}, &s);
    benchmark::DoNotOptimize(s.s);
  }
  state.counters["x_real_time"] =
      benchmark::Counter(scene.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The dynamic robot alone, driven by a fixed gentle input (a = 0.1 m/s², ω = 0.01 rad/s)
// with the scene's obstacles parked at their starts.
void BM_DynamicPlantOnly(benchmark::State& state) {
  const Scene scene = Load("constant-velocity-ppf");
  const long steps = std::lround(scene.duration / scene.dt);
  std::vector<Eigen::Vector2d> centres, velocities;
  for (const auto& o : scene.obstacles) {
    centres.push_back(testbed::engine::MotionStart(o.motion));
    velocities.push_back(Eigen::Vector2d::Zero());
  }
  for (auto _ : state) {
    testbed::engine::DynamicPlant plant(
        {scene.robot, scene.dynamics, scene.obstacles, scene.dt}, scene.start);
    for (long k = 0; k < steps; ++k) {
      plant.SetObstacles(centres, velocities);
      plant.Step({0.1, 0.01});
    }
    benchmark::DoNotOptimize(plant.Measured());
  }
  state.counters["x_real_time"] =
      benchmark::Counter(scene.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

using testbed::scene::PlantType;
#define PAPER_SCENE(name, id)                                                              \
  BENCHMARK_CAPTURE(BM_PaperScene, name##_kinematic, std::string(id), PlantType::kKinematic) \
      ->Unit(benchmark::kMillisecond);                                                     \
  BENCHMARK_CAPTURE(BM_PaperScene, name##_dynamic, std::string(id), PlantType::kDynamic)   \
      ->Unit(benchmark::kMillisecond)
PAPER_SCENE(constant_velocity_ppf, "constant-velocity-ppf");
PAPER_SCENE(constant_acceleration_ppf, "constant-acceleration-ppf");
PAPER_SCENE(circular_ppf, "circular-ppf");
PAPER_SCENE(constant_velocity_lqr, "constant-velocity-lqr");
BENCHMARK(BM_PaperSceneWithSensing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlantOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DynamicPlantOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
