// How load time and run time grow with the number of obstacles: scenes with 1, 10, 100,
// 1,000 and 10,000 moving obstacles (a grid of constant-velocity posts beside the robot's
// path, so nothing collides), loaded from YAML text and run for 0.2 s (200 physics steps)
// on both plants, plots and files off. Each figure is the median of repeated runs; the
// ratios are to the 1,000-obstacle figures of the same process, with the targets of the
// reliability issue (load ≤ 12×, time per physics step ≤ 15× at 10,000; linear is 10×).
//
// usage: scale_bench [--max N]   (default 10000; scenes may hold at most 10,000 obstacles)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/scene_loader.h"
#include "engine/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;

std::string SceneText(int obstacles, const char* plant) {
  std::string s = "name: scale\nduration: 0.2\ndt: 0.001\ncontrol_period: 0.01\nplant: ";
  s += plant;
  s += "\nstart: {x: 0, y: 0}\ngoal: {x: 5, y: 0}\noutput: {trajectory: false, plots: false}\nobstacles:\n";
  const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(obstacles))));
  char line[160];
  for (int i = 0; i < obstacles; ++i) {
    // 2 m apart, from y = 10 m up: never near the robot, all moving.
    std::snprintf(line, sizeof line, "  - motion: {type: constant_velocity, start: [%d, %d], velocity: [0.1, 0]}\n",
                  -side + 2 * (i % side), 10 + 2 * (i / side));
    s += line;
  }
  return s;
}

template <class F>
double MedianSeconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

struct Row {
  int obstacles;
  double load_s, step_s;
};

Row Measure(int obstacles, const char* plant) {
  const std::string text = SceneText(obstacles, plant);
  const int repeats = obstacles >= 10000 ? 3 : 5;
  testbed::engine::Scene scene;
  const double load = MedianSeconds(repeats, [&] { scene = testbed::engine::LoadSceneFromString(text, "scale.yaml"); });
  const double run = MedianSeconds(repeats, [&] {
    const testbed::engine::RunResult r = testbed::engine::RunScene(scene);
    if (r.metrics.collision || r.metrics.numerical_failure) std::abort();  // not the case measured
  });
  return {obstacles, load, run / std::lround(scene.duration / scene.dt)};
}

}  // namespace

int main(int argc, char** argv) {
  int max = 10000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--max") == 0) max = std::atoi(argv[i + 1]);
  }
  for (const char* plant : {"kinematic", "dynamic"}) {
    std::vector<Row> rows;
    for (int n = 1; n <= max; n *= 10) rows.push_back(Measure(n, plant));
    const auto ref = std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.obstacles == 1000; });
    std::printf("%s plant (0.2 s run, 200 physics steps)\n", plant);
    std::printf("  %9s %12s %14s %12s %14s\n", "obstacles", "load (ms)", "load / 1000", "step (us)", "step / 1000");
    for (const Row& r : rows) {
      if (ref != rows.end()) {
        std::printf("  %9d %12.2f %14.2f %12.2f %14.2f\n", r.obstacles, r.load_s * 1e3, r.load_s / ref->load_s,
                    r.step_s * 1e6, r.step_s / ref->step_s);
      } else {
        std::printf("  %9d %12.2f %14s %12.2f %14s\n", r.obstacles, r.load_s * 1e3, "-", r.step_s * 1e6, "-");
      }
    }
  }
  std::printf("targets at 10000 obstacles: load / 1000 <= 12, step / 1000 <= 15 (linear: 10)\n");
  return 0;
}
