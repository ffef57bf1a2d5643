#include "app/render_run.h"

#include <unistd.h>

#include <cstdio>
#include <optional>

namespace testbed::app {
namespace {

// The lines about what was rendered into `out`.
std::string ReportLines(const render::RenderReport& r, const scene::Scene& scene, const outputs::OutputDirectory& dir,
                        const std::filesystem::path& out) {
  char line[512];
  std::string text;
  if (r.video) {
    std::snprintf(line, sizeof line, "  video           %s (%d frames at %g fps, %dx%d)\n",
                  dir.Shown(*r.video).string().c_str(), r.frames, scene.output.render.fps,
                  scene.output.render.width, scene.output.render.height);
    text += line;
  }
  if (!r.pngs.empty()) {
    std::snprintf(line, sizeof line, "  frames          %zu PNG in %s/frames/\n", r.pngs.size(),
                  dir.Shown(out).string().c_str());
    text += line;
  }
  std::snprintf(line, sizeof line, "  render wall     %.2f s rendering, %.2f s encoding\n",
                r.render_seconds, r.encode_seconds);
  text += line;
  if (!r.note.empty()) text += "  note            " + r.note + "\n";
  return text;
}

}  // namespace

std::string RenderRun(const outputs::RunArtefacts& run, const outputs::OutputDirectory& dir,
                      const render::RenderSession& session, const engine::RunObserver& recorder,
                      ProgressBar::Mode progress) {
  const scene::Scene& scene = *run.scene;
  std::optional<ProgressBar> bar;  // made at the first frame, when the total is known
  const render::RenderReport r = session.Render(
      scene, recorder, run.result->metrics.reach_time, run.dir,
      [progress, &scene, &bar](int done, int total) {
        if (!bar) bar.emplace("rendering", total, "frames", progress);
        bar->Update(done);
        if (done < total) return;
        bar->Finish(done);
        if (scene.output.render.video && progress != ProgressBar::Mode::kOff && isatty(fileno(stderr))) {
          std::fprintf(stderr, "  encoding: waiting for ffmpeg...\n");
        }
      });
  return ReportLines(r, scene, dir, run.dir);
}

}  // namespace testbed::app
