#include "app/run_outputs.h"

#include <cstdio>

#include "outputs/output_stage.h"
#include "render/render_module.h"

namespace testbed::app {

std::vector<std::string> RunNames(bool drawn) {
  std::vector<std::string> names = {outputs::kSceneFile, outputs::kTrajectoryFile, outputs::kMetricsFile};
  if (drawn) names.insert(names.end(), {outputs::kPlotsDir, render::kFramesDir, render::kVideoFile});
  return names;
}

void Commit(outputs::OutputDirectory& dir) {
  const std::string warning = dir.Commit();
  if (!warning.empty()) std::fprintf(stderr, "testbed: warning: %s\n", warning.c_str());
}

}  // namespace testbed::app
