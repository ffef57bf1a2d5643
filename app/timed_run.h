// One simulation as the commands run it: the scene's run with a progress bar of its
// simulated time, and the wall time it took (printed, never written to a file).
#pragma once

#include <memory>
#include <string>

#include "app/progress_bar.h"
#include "engine/simulation.h"

namespace testbed::app {

struct TimedRun {
  engine::RunResult result;
  double wall_s;
};

// Runs `scene` (checked once, when it was loaded) with its law (scene::LoadLaw's), its
// events forwarded to `observer` (if any); `what` labels the bar.
TimedRun RunTimed(const scene::ValidScene& scene, std::shared_ptr<const controllers::Controller> law,
                  ProgressBar::Mode progress, const std::string& what, engine::RunObserver* observer = nullptr);

}  // namespace testbed::app
