// The CBF safety filter (controllers/cbf_filter.h) per control step, on a recorded
// trajectory: a run of a 5-obstacle scene with the filter on (the paper's ppf cost as the
// nominal law) records every observation and nominal input; then the filter is called on
// the 999 steps after t = 0, 5 passes. Reported: the median of the per-pass medians and of
// the per-pass 99th percentiles, over all steps and over the steps that needed the QP (the
// others only check the rows). The issue's targets: ≤ 5 µs and ≤ 20 µs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/five_obstacle_scene.h"
#include "controllers/cbf_filter.h"
#include "engine/run_observer.h"
#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace {

using Clock = std::chrono::steady_clock;
using testbed::controllers::Observation;

const std::string kScene = testbed::bench::FiveObstacleScene(R"(controller:
  type: sdre
  cost: ppf
  safety_filter: {type: cbf}
)");

struct Recorder final : testbed::engine::RunObserver {
  std::vector<Observation> observations;
  std::vector<testbed::controllers::InputVector> nominal;
  void OnObservation(const Observation& o) override { observations.push_back(o); }
  void OnControlStep(const testbed::engine::ControlSample& s) override { nominal.push_back(s.nominal); }
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

double Median(std::vector<double> v) { return Percentile(std::move(v), 0.5); }

}  // namespace

int main() {
  const testbed::scene::Scene scene = testbed::scene::LoadSceneFromString(kScene, "cbf_bench");
  Recorder rec;
  testbed::engine::RunScene(scene, &rec);
  const auto& cbf = std::get<testbed::controllers::CbfFilterConfig>(scene.controller.safety_filter);
  const testbed::controllers::CbfFilter filter(cbf, testbed::scene::InputLimitsOf(scene.robot),
                                               scene.robot.wheelbase, scene.control_period);
  const auto state = filter.MakeState();
  constexpr int kPasses = 5;
  const size_t steps = std::min<size_t>(rec.observations.size(), 1000);
  std::vector<double> medians, p99s, qp_medians, qp_p99s;
  size_t qp_steps = 0, slack_steps = 0, rows = 0;
  for (int pass = 0; pass < kPasses; ++pass) {
    std::vector<double> all, qp;
    for (size_t k = 1; k < steps; ++k) {
      testbed::controllers::ControlOutput out;
      out.u = rec.nominal[k];
      const auto t0 = Clock::now();
      filter.Filter(rec.observations[k], &out, state.get());
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      all.push_back(us);
      const bool solved = !(out.u.array() == rec.nominal[k].array()).all() || out.filter.failed;
      if (solved) qp.push_back(us);
      if (pass == 0) {
        qp_steps += solved;
        slack_steps += out.filter.max_slack > 0;
        rows += static_cast<size_t>(out.filter.obstacle_rows);
      }
    }
    medians.push_back(Median(all));
    p99s.push_back(Percentile(all, 0.99));
    qp_medians.push_back(Median(qp));
    qp_p99s.push_back(Percentile(qp, 0.99));
  }
  std::printf("cbf_bench: %zu steps of a recorded 5-obstacle run (%zu changed by the QP, %zu of them with slack; "
              "%.2f obstacle rows per step), %d passes\n",
              steps - 1, qp_steps, slack_steps, static_cast<double>(rows) / static_cast<double>(steps - 1), kPasses);
  std::printf("  all steps:  median of medians %.2f us, median of p99s %.2f us\n", Median(medians), Median(p99s));
  std::printf("  QP steps:   median of medians %.2f us, median of p99s %.2f us\n", Median(qp_medians),
              Median(qp_p99s));
  return 0;
}
