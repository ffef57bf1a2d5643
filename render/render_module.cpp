// The render module's entry point: RenderSession over MeshLibrary, RunRecorder, RenderRun.
#include "render/render_module.h"

#include <stdexcept>

#include "render/mesh_library.h"
#include "render/run_recorder.h"

namespace testbed::render {
namespace {

class Session final : public RenderSession {
 public:
  Session(const scene::Scene& scene, const std::vector<std::filesystem::path>& asset_dirs)
      : meshes_(LoadMeshes(scene, asset_dirs)) {}

  std::unique_ptr<engine::RunObserver> MakeRecorder(const scene::Scene& scene) const override {
    return std::make_unique<RunRecorder>(scene);
  }

  RenderReport Render(const scene::Scene& scene, const engine::RunObserver& recorder,
                      std::optional<double> reach_time, const std::filesystem::path& out_dir,
                      const RenderProgress& progress) const override {
    const auto* frames = dynamic_cast<const RunRecorder*>(&recorder);
    if (frames == nullptr) {
      throw std::logic_error("RenderSession::Render: the recorder was not made by MakeRecorder");
    }
    return RenderRun(scene, *frames, meshes_, reach_time, out_dir, progress);
  }

 private:
  MeshLibrary meshes_;
};

}  // namespace
}  // namespace testbed::render

extern "C" testbed::render::RenderSession* testbed_render_open_session(
    const testbed::scene::Scene& scene, const std::vector<std::filesystem::path>& asset_dirs) {
  return new testbed::render::Session(scene, asset_dirs);
}
