// What the command line asks of render/, behind an interface, so that render/ (OSMesa,
// LLVM, assimp) is a module opened on demand and a run without rendering never loads it:
// a RenderSession holds one scene's meshes (loaded once), makes a recorder per run and
// renders each run's frames and video. This header needs nothing from libtestbed_render.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/run_observer.h"
#include "scene/scene.h"

namespace testbed::render {

// What a rendered run adds to its directory.
inline constexpr const char* kFramesDir = "frames";
inline constexpr const char* kVideoFile = "video.mp4";

struct RenderReport {
  int frames = 0;                           // rendered
  std::vector<std::filesystem::path> pngs;  // frames/ kept
  std::optional<std::filesystem::path> video;
  double render_seconds = 0, encode_seconds = 0;  // wall time (s)
  std::string note;  // what the user should know (e.g. the overlay left out), or ""
};

// Called after each frame with (done, total); may be empty.
using RenderProgress = std::function<void(int done, int total)>;

class RenderSession {
 public:
  virtual ~RenderSession() = default;
  // An observer for one run of `scene` (what RunScene is given) that records its frames.
  // Throws config::ConfigError for a render configuration ValidateRenderOutput rejects.
  virtual std::unique_ptr<engine::RunObserver> MakeRecorder(const scene::Scene& scene) const = 0;
  // Renders the run `recorder` (made by this session) recorded into out_dir, as the
  // scene's output.render says; reach_time (s, RunMetrics::reach_time) bounds the default
  // view region (scene::ViewRegion). Throws std::runtime_error when the context, a file or
  // ffmpeg fails.
  virtual RenderReport Render(const scene::Scene& scene, const engine::RunObserver& recorder,
                              std::optional<double> reach_time, const std::filesystem::path& out_dir,
                              const RenderProgress& progress) const = 0;
};

// The name of the module's entry point (below), for dlsym.
inline constexpr const char* kRenderEntryPoint = "testbed_render_open_session";

}  // namespace testbed::render

// The module's entry point, with C linkage so that a caller finds it by name: a new
// session (the caller owns it) with the scene's meshes and the project's, each from the
// first of `asset_dirs` that holds it. Throws as render::LoadMeshes does.
extern "C" testbed::render::RenderSession* testbed_render_open_session(
    const testbed::scene::Scene& scene, const std::vector<std::filesystem::path>& asset_dirs);
