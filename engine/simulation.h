// One run of a scene: the plant stepped at dt, the controller at control_period with a
// zero-order hold, obstacles moved along their motions, Bullet collision detection and
// clearance every physics step, metrics and the per-control-step trajectory recorded.
#pragma once

#include <memory>
#include <vector>

#include "engine/metrics.h"
#include "engine/plant.h"
#include "engine/run_observer.h"
#include "scene/scene.h"

namespace testbed::engine {

struct RunResult {
  RunMetrics metrics;
  std::vector<ControlSample> trajectory;
};

// Builds the scene's plant (kinematic or Bullet dynamic). Throws std::invalid_argument
// for an invalid robot or dynamics configuration.
std::unique_ptr<Plant> MakePlant(const scene::Scene& scene);

// Runs the scene to its end (or first collision when stop_on_collision). Throws
// std::invalid_argument for an invalid scene; numerical trouble is reported in metrics.
RunResult RunScene(const scene::Scene& scene, RunObserver* observer = nullptr);

}  // namespace testbed::engine
