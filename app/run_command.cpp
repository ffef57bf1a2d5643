#include "app/run_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/assets_option.h"
#include "app/exit_code.h"
#include "app/progress_option.h"
#include "app/run_directory.h"
#include "app/run_summary.h"
#include "app/timed_run.h"
#include "outputs/output_stage.h"
#include "scene/law_loader.h"
#include "scene/scene_loader.h"

namespace testbed::app {

CLI::App* AddRunCommand(CLI::App* app, RunArgs* a) {
  CLI::App* run = app->add_subcommand(
      "run", "Run one scene; write metrics.json, trajectory.csv, plots/ and, with --render, video.mp4 and frames/");
  run->add_option("scene", a->scene, "Scene file (YAML, see docs/scene-format.md; - reads standard input)")
      ->required();
  run->add_option("--out,-o", a->out, "Output directory (default: out/<scene name>)");
  AddPlantOption(run, &a->overrides);
  AddOverrideOptions(run, &a->overrides);
  run->add_flag("--quiet,-q", a->quiet, "Print nothing on success (no progress either)");
  AddProgressOption(run, &a->progress);
  AddOutputFlags(run, &a->overrides,
                 "Render the run (OSMesa): video.mp4 and frames/ as the scene's output.render says "
                 "(same as --set output.render.enabled=true)");
  AddAssetsOption(run, &a->assets);
  return run;
}

int RunRunCommand(const RunArgs& a) {
  const scene::ValidScene valid = scene::LoadScene(a.scene, a.overrides);
  const std::shared_ptr<const controllers::Controller> law = scene::LoadLaw(valid);  // a bad plug-in: exit 2, nothing run
  const scene::Scene& scene = valid;
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path("out") / scene.name
                                                  : std::filesystem::path(a.out);
  const ProgressBar::Mode progress = ProgressMode(a.quiet, a.progress);
  RunDirectory dir(valid, out, a.assets);  // a bad mesh, a refused directory: exit 2, nothing run
  const TimedRun run = RunTimed(valid, law, progress, "simulating", dir.recorder());
  const outputs::OutputReport report = dir.Write(run.result, progress, [&](const outputs::OutputReport&) {
    if (a.quiet) return;
    PrintSummary(scene, run.result.metrics, run.wall_s);
    PrintFilterSummary(run.result);
    PrintSensingSummary(run.result.metrics);
  });
  if (!a.quiet) {
    std::printf("  outputs         %s/{metrics.json%s}\n%s%s", out.string().c_str(),
                scene.output.trajectory ? ",trajectory.csv" : "", PlotsLine(scene, report, out / outputs::kPlotsDir).c_str(),
                report.rendered.c_str());
  }
  return run.result.metrics.numerical_failure ? kExitFailed : kExitOk;
}

}  // namespace testbed::app
