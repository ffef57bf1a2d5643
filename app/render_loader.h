// render/ as a module opened on demand: the first rendered run loads
// libtestbed_render.so (and with it OSMesa, LLVM, assimp) with dlopen, found through the
// run path like the other libraries; every other invocation never maps it.
#pragma once

#include <filesystem>
#include <memory>

#include "render/render_module.h"
#include "scene/scene.h"

namespace testbed::app {

// A render session for `scene` from the module (loaded once per process, never
// unloaded), the project's meshes looked for in AssetSearchPath(assets). Throws
// std::runtime_error naming the library when it cannot be loaded, and whatever the
// module's entry point throws.
std::unique_ptr<render::RenderSession> OpenRenderSession(const scene::Scene& scene,
                                                         const std::filesystem::path& assets);

}  // namespace testbed::app
