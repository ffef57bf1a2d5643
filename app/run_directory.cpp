#include "app/run_directory.h"

#include "app/render_loader.h"
#include "app/render_run.h"
#include "app/run_outputs.h"

namespace testbed::app {
namespace {

std::unique_ptr<render::RenderSession> SessionFor(const scene::Scene& scene, const std::string& assets) {
  if (!scene.output.render.enabled) return nullptr;
  return OpenRenderSession(scene, assets);
}

}  // namespace

RunDirectory::RunDirectory(const scene::ValidScene& scene, const std::filesystem::path& out, const std::string& assets)
    : scene_(scene),
      session_(SessionFor(*scene, assets)),
      recorder_(session_ ? session_->MakeRecorder(*scene) : nullptr),
      dir_(outputs::OutputDirectory::Claim(out, RunNames(true))) {}

RunDirectory::~RunDirectory() = default;

outputs::OutputReport RunDirectory::Write(const engine::RunResult& result, ProgressBar::Mode progress,
                                          const std::function<void(const outputs::OutputReport&)>& written) {
  const scene::Scene& scene = *scene_;
  outputs::OutputRequest request;
  request.runs.push_back({dir_.staging(), &scene, &result, std::string(ToString(scene.plant))});
  request.plots_dir = dir_.staging() / outputs::kPlotsDir;
  request.written = written;
  if (recorder_) {
    request.render = [&](const outputs::RunArtefacts& r) {
      return RenderRun(r, dir_, *session_, *recorder_, progress);
    };
  }
  const outputs::OutputReport report = Writing(dir_, [&] { return outputs::WriteOutputs(request); });
  Commit(dir_);
  return report;
}

}  // namespace testbed::app
