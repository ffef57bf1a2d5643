// The plug-in crossing: the same law (pure pursuit with time-to-collision braking) compiled
// in and as the example plug-in (examples/controllers/pure_pursuit/), called on the same
// recorded observations of a 5-obstacle run, interleaved pass by pass. The difference of
// the per-call medians is what crossing the C interface costs (building the C observation,
// the call through the table, reading the result back); the target: ≤ 100 ns.
//   plugin_bench [LIBRARY]   (default: the example plug-in built with the tests)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/five_obstacle_scene.h"
#include "controllers/plugin_controller.h"
#include "controllers/pure_pursuit_controller.h"
#include "engine/run_observer.h"
#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace {

using Clock = std::chrono::steady_clock;
using testbed::controllers::Controller;
using testbed::controllers::Observation;

const std::string kScene = testbed::bench::FiveObstacleScene("controller: {type: pure_pursuit}\n");

struct Recorder final : testbed::engine::RunObserver {
  std::vector<Observation> observations;
  void OnObservation(const Observation& o) override { observations.push_back(o); }
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Nanoseconds per call over every observation, one pass.
double Pass(const Controller& law, const std::vector<Observation>& observations, double* sink) {
  const std::unique_ptr<testbed::controllers::ControllerState> state = law.MakeState();
  const Clock::time_point t0 = Clock::now();
  for (const Observation& o : observations) *sink += law.Compute(o, state.get()).u[0];
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
  return ns / static_cast<double>(observations.size());
}

}  // namespace

int main(int argc, char** argv) {
#ifdef TESTBED_EXAMPLE_PLUGIN
  const std::string library = argc > 1 ? argv[1] : TESTBED_EXAMPLE_PLUGIN;
#else
  if (argc < 2) {
    std::fprintf(stderr, "usage: plugin_bench LIBRARY (the example plug-in)\n");
    return 2;
  }
  const std::string library = argv[1];
#endif
  const testbed::scene::ValidScene scene = testbed::scene::LoadSceneFromString(kScene, "plugin-bench");
  Recorder recorder;
  testbed::engine::RunScene(scene, &recorder);
  testbed::controllers::ControllerConfig plugin;
  testbed::controllers::PluginConfig p;
  p.library = library;
  plugin.law = p;
  const testbed::controllers::PurePursuitController in_tree(scene->controller, scene->robot.wheelbase);
  const testbed::controllers::PluginController crossing(plugin, scene->robot.wheelbase);

  constexpr int kPasses = 200;
  std::vector<double> tree_ns, plugin_ns, difference;
  double sink = 0.0;
  for (int k = 0; k < 20; ++k) Pass(in_tree, recorder.observations, &sink), Pass(crossing, recorder.observations, &sink);
  for (int k = 0; k < kPasses; ++k) {
    tree_ns.push_back(Pass(in_tree, recorder.observations, &sink));
    plugin_ns.push_back(Pass(crossing, recorder.observations, &sink));
    difference.push_back(plugin_ns.back() - tree_ns.back());
  }
  std::printf("plugin_bench: %zu observations of 5 obstacles, %d interleaved passes (checksum %.3g)\n",
              recorder.observations.size(), kPasses, sink);
  std::printf("  in-tree law   median %7.1f ns per call\n", Median(tree_ns));
  std::printf("  plug-in       median %7.1f ns per call (%.2f x the in-tree law)\n", Median(plugin_ns),
              Median(plugin_ns) / Median(tree_ns));
  std::printf("  crossing      median %7.1f ns per call (plug-in - in-tree, per pass; target <= 100 ns)\n",
              Median(difference));
  return 0;
}
