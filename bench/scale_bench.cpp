// How load time and run time grow with the number of obstacles: scenes with 1, 10, 100,
// 1,000 and 10,000 moving obstacles (a grid of constant-velocity posts beside the robot's
// path, so nothing collides), loaded from YAML text and run for 0.2 s (200 physics steps)
// on both plants, plots and files off. Each figure is the median of 7 rounds, each round
// running every size once; the ratios are to the 1,000-obstacle figures of the same
// process, with the targets of the reliability issue (load ≤ 12×, time per physics step
// ≤ 15× at 10,000; linear is 10×). Each size is loaded twice in a round and the second
// load timed: the first faults in fresh pages (their number grows linearly, 560 against
// 6,600 for 1,000 and 10,000 obstacles), whose cost depended on what the heap kept from
// the size run before it and moved the load ratio by ±15%.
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

#include "engine/simulation.h"
#include "scene/scene_loader.h"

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

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {
  int obstacles;
  double load_s, step_s;
};

// Every size once per round, rounds repeated: the sizes see the same minutes of the
// machine (whose speed drifts), and each figure is the median over the rounds.
std::vector<Row> Measure(const std::vector<int>& sizes, const char* plant, int rounds) {
  std::vector<std::string> texts;
  for (int n : sizes) texts.push_back(SceneText(n, plant));
  std::vector<std::vector<double>> load(sizes.size()), run(sizes.size());
  long steps = 0;
  for (int r = 0; r < rounds; ++r) {
    for (size_t k = 0; k < sizes.size(); ++k) {
      testbed::scene::LoadSceneFromString(texts[k], "scale.yaml");  // warms the heap, see above
      auto t0 = Clock::now();
      const testbed::scene::Scene scene = testbed::scene::LoadSceneFromString(texts[k], "scale.yaml");
      load[k].push_back(Seconds(t0));
      t0 = Clock::now();
      const testbed::engine::RunResult result = testbed::engine::RunScene(scene);
      run[k].push_back(Seconds(t0));
      if (result.metrics.collision || result.metrics.numerical_failure) std::abort();  // not the case measured
      steps = std::lround(scene.duration / scene.dt);
    }
  }
  std::vector<Row> rows;
  for (size_t k = 0; k < sizes.size(); ++k) {
    rows.push_back({sizes[k], Median(load[k]), Median(run[k]) / static_cast<double>(steps)});
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  int max = 10000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--max") == 0) max = std::atoi(argv[i + 1]);
  }
  for (const char* plant : {"kinematic", "dynamic"}) {
    std::vector<int> sizes;
    for (int n = 1; n <= max; n *= 10) sizes.push_back(n);
    const std::vector<Row> rows = Measure(sizes, plant, 7);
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
