// Reads a run back from its output directory (what `run` or `compare` wrote there): the
// effective scene from scene.yaml, the per-control-step series from trajectory.csv and
// the collisions from metrics.json, as a RunResult that the figures can draw again
// (`testbed overlay`). Only what those files hold is filled in.
#pragma once

#include <filesystem>

#include "engine/simulation.h"
#include "scene/scene.h"

namespace testbed::outputs {

struct RunOnDisk {
  scene::Scene scene;
  // trajectory (time, state, inputs, obstacles, clearances) and its end, collisions, reach time
  engine::RunResult result;
};

// Throws config::InputError naming the file when a file is missing, is not the testbed's
// format, or does not match the scene (exit 2); a bad scene.yaml is a SceneError.
RunOnDisk ReadRunDirectory(const std::filesystem::path& dir);

}  // namespace testbed::outputs
