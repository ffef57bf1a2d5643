// Wall time of whole paper scenes on the kinematic plant (10 s simulated, 1 ms physics
// step, 10 ms control), reported as a real-time factor. The plant-only run of the same
// scene (controller and collision queries replaced by nothing) is the reference in the
// same process, so the ratio tells what control + collision detection cost.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/kinematic_plant.h"
#include "engine/scene_loader.h"
#include "engine/simulation.h"

namespace {

using testbed::engine::Scene;

Scene Load(const std::string& id) {
  return testbed::engine::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/" + id + ".yaml");
}

void BM_PaperScene(benchmark::State& state, const std::string& id) {
  const Scene scene = Load(id);
  double simulated = 0;
  for (auto _ : state) {
    const auto result = testbed::engine::RunScene(scene);
    simulated += result.metrics.simulated_time;
    benchmark::DoNotOptimize(result.metrics.path_length);
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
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

BENCHMARK_CAPTURE(BM_PaperScene, constant_velocity_ppf, std::string("constant-velocity-ppf"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperScene, constant_acceleration_ppf, std::string("constant-acceleration-ppf"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperScene, circular_ppf, std::string("circular-ppf"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperScene, constant_velocity_lqr, std::string("constant-velocity-lqr"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlantOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
