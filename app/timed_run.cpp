#include "app/timed_run.h"

#include <chrono>

namespace testbed::app {

TimedRun RunTimed(const scene::ValidScene& scene, std::shared_ptr<const controllers::Controller> law,
                  ProgressBar::Mode progress, const std::string& what, engine::RunObserver* observer) {
  RunProgress shown(observer, what, scene->duration, progress);
  const auto t0 = std::chrono::steady_clock::now();
  engine::RunResult result = engine::RunScene(scene, &shown, std::move(law));
  const auto t1 = std::chrono::steady_clock::now();
  shown.Finish();
  return {std::move(result), std::chrono::duration<double>(t1 - t0).count()};
}

}  // namespace testbed::app
