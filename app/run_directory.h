// One run's output directory as `testbed run` writes it, for any caller that simulates the
// run itself (the command line, the Python module): claimed with the render session opened
// (refusals are bad input, before anything is simulated), a recorder to attach to the run
// when the scene renders, then every output written into the staging and put in place.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/progress_bar.h"
#include "engine/run_observer.h"
#include "engine/simulation.h"
#include "outputs/output_directory.h"
#include "outputs/output_stage.h"
#include "render/render_module.h"
#include "scene/valid_scene.h"

namespace testbed::app {

class RunDirectory {
 public:
  // Opens the render session when the scene renders (a bad mesh: config::InputError) and
  // claims `out` (OutputDirectory::Claim's refusals), in that order; nothing is written.
  RunDirectory(const scene::ValidScene& scene, const std::filesystem::path& out, const std::string& assets);
  RunDirectory(scene::ValidScene&&, const std::filesystem::path&, const std::string&) = delete;  // keeps a reference
  ~RunDirectory();

  // What the run must be shown to (the frames' recorder); null when the scene does not render.
  engine::RunObserver* recorder() const { return recorder_.get(); }

  // Writes every output of `result` (the run of the scene, shown to recorder()) and puts
  // the directory in place; `written` is called once the files are written, before
  // rendering. Errors name the final paths. Call once.
  outputs::OutputReport Write(const engine::RunResult& result, ProgressBar::Mode progress,
                              const std::function<void(const outputs::OutputReport&)>& written = {});

 private:
  const scene::ValidScene& scene_;
  std::unique_ptr<render::RenderSession> session_;
  std::unique_ptr<engine::RunObserver> recorder_;
  outputs::OutputDirectory dir_;
};

}  // namespace testbed::app
