// Loads the scene named on the command line with the installed testbed library, runs it
// and prints its metrics as the command line's metrics.json holds them.
#include <cstdio>
#include <exception>
#include <iostream>

#include "engine/simulation.h"
#include "outputs/metrics_json.h"
#include "scene/scene_loader.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE.yaml\n");
    return 2;
  }
  try {
    const testbed::scene::Scene scene = testbed::scene::LoadScene(argv[1]);
    const testbed::engine::RunResult run = testbed::engine::RunScene(scene);
    std::cout << testbed::outputs::MetricsJson(scene, run.metrics).dump(2) << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
