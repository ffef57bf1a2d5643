// One run of a scene: the plant stepped at dt, the controller at control_period with a
// zero-order hold, obstacles moved along their motions, Bullet collision detection and
// clearance every physics step, metrics and the per-control-step trajectory recorded.
#pragma once

#include <memory>
#include <vector>

#include "engine/metrics.h"
#include "engine/plant.h"
#include "engine/run_observer.h"
#include "scene/valid_scene.h"

namespace testbed::engine {

struct RunResult {
  RunMetrics metrics;
  std::vector<ControlSample> trajectory;
  // The columns of ControlSample::law_values (the nominal law's step diagnostics).
  std::vector<controllers::DiagnosticColumn> law_columns;
};

// Builds the scene's plant (kinematic or Bullet dynamic), which does not check its part
// of the scene again.
std::unique_ptr<Plant> MakePlant(const scene::ValidScene& scene);

// Runs the scene to its end (or first collision when stop_on_collision); nothing checks
// the scene again. Numerical trouble is reported in the metrics. The nominal law is `law`
// when given (the scene's, built once by scene::LoadLaw, so a plug-in is not loaded again
// per run), else built from the scene now. A law that cannot be built or cannot compute a
// step (a plug-in's error) throws controllers::LawError: the run failed.
RunResult RunScene(const scene::ValidScene& scene, RunObserver* observer = nullptr,
                   std::shared_ptr<const controllers::Controller> law = nullptr);

// A scene built in code: checked once (scene::ValidScene; throws config::ConfigError
// naming its first problem), then run.
RunResult RunScene(const scene::Scene& scene, RunObserver* observer = nullptr);

}  // namespace testbed::engine
