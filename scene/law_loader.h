// Building a scene's nominal law once, before anything runs: for a plug-in this loads the
// library and runs its create() on the scene's params (so a scene from someone else runs
// code here). `run`, `check`, `compare` and the sweep loader call it; `export` and
// `schema` do not.
#pragma once

#include <memory>

#include "controllers/controller.h"
#include "scene/valid_scene.h"

namespace testbed::scene {

// The scene's nominal law. A problem (a library that cannot be loaded, another ABI, params
// the plug-in refuses) is a config::SceneError at the key where the scene wrote it.
std::unique_ptr<controllers::Controller> LoadLaw(const ValidScene& scene);

}  // namespace testbed::scene
