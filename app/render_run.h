// Rendering one run's frames and video as its scene's output.render says, with a progress
// bar of the frames, into the run's directory inside a command's staging; what was made
// comes back as the lines `run` and `compare` print.
#pragma once

#include <string>

#include "app/progress_bar.h"
#include "engine/run_observer.h"
#include "outputs/output_directory.h"
#include "outputs/output_stage.h"
#include "render/render_module.h"

namespace testbed::app {

// `recorder` is the session's recorder of this run; paths are printed as `dir` will name
// them once committed.
std::string RenderRun(const outputs::RunArtefacts& run, const outputs::OutputDirectory& dir,
                      const render::RenderSession& session, const engine::RunObserver& recorder,
                      ProgressBar::Mode progress);

}  // namespace testbed::app
