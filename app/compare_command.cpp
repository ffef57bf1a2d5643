#include "app/compare_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/assets_option.h"
#include "app/exit_code.h"
#include "app/progress_option.h"
#include "app/render_loader.h"
#include "app/render_run.h"
#include "app/run_outputs.h"
#include "app/run_summary.h"
#include "app/timed_run.h"
#include "outputs/output_stage.h"
#include "scene/law_loader.h"
#include "scene/scene_loader.h"

namespace testbed::app {
namespace {

// The scene as the overrides make it, on `plant`: `given` itself when it is on that plant,
// else loaded again with its plant set (each plant's rules are checked at load).
scene::ValidScene OnPlant(const scene::ValidScene& given, const std::string& scene_path, Overrides overrides,
                          scene::PlantType plant) {
  if (given->plant == plant) return given;
  const std::string name(ToString(plant));
  overrides.push_back(config::Set("plant=" + name, "compare (" + name + " plant): --set plant=" + name));
  return scene::LoadScene(scene_path, overrides);
}

}  // namespace

CLI::App* AddCompareCommand(CLI::App* app, CompareArgs* a) {
  CLI::App* compare = app->add_subcommand(
      "compare", "Run one scene on the kinematic and the dynamic plant; write both runs and comparison.json");
  compare->add_option("scene", a->scene, "Scene file (YAML)")->required();
  compare->add_option("--out,-o", a->out,
                      "Output directory (default: out/<scene name>-compare): kinematic/, dynamic/, comparison.json");
  AddOverrideOptions(compare, &a->overrides);
  compare->add_flag("--quiet,-q", a->quiet, "Print nothing on success (no progress either)");
  AddProgressOption(compare, &a->progress);
  AddOutputFlags(compare, &a->overrides,
                 "Render both runs (OSMesa): kinematic/ and dynamic/ each get video.mp4 and frames/ "
                 "(same as --set output.render.enabled=true)");
  AddAssetsOption(compare, &a->assets);
  return compare;
}

int RunCompareCommand(const CompareArgs& a) {
  const scene::ValidScene given = scene::LoadScene(a.scene, a.overrides);
  // Built once: the two plants' scenes differ only in their plant. A bad plug-in: exit 2, nothing run.
  const std::shared_ptr<const controllers::Controller> law = scene::LoadLaw(given);
  const scene::Scene& scene = given;
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path("out") / (scene.name + "-compare")
                                                  : std::filesystem::path(a.out);
  const scene::ValidScene kin = OnPlant(given, a.scene, a.overrides, scene::PlantType::kKinematic);
  const scene::ValidScene dyn = OnPlant(given, a.scene, a.overrides, scene::PlantType::kDynamic);
  const ProgressBar::Mode progress = ProgressMode(a.quiet, a.progress);
  std::unique_ptr<render::RenderSession> session;  // one mesh set for both plants
  std::unique_ptr<engine::RunObserver> kin_rec, dyn_rec;
  if (scene.output.render.enabled) {
    session = OpenRenderSession(scene, a.assets);  // a bad mesh: exit 2, nothing run
    kin_rec = session->MakeRecorder(kin);
    dyn_rec = session->MakeRecorder(dyn);
  }
  outputs::OutputDirectory dir = outputs::OutputDirectory::Claim(
      out, {"kinematic", "dynamic", outputs::kComparisonFile, outputs::kPlotsDir});  // refused: exit 2, nothing run
  const std::filesystem::path& staging = dir.staging();
  if (!a.quiet) std::printf("compare %s: running on the kinematic plant...\n", scene.name.c_str());
  const TimedRun k = RunTimed(kin, law, progress, "kinematic", kin_rec.get());
  if (!a.quiet) std::printf("compare %s: running on the dynamic plant...\n", scene.name.c_str());
  const TimedRun d = RunTimed(dyn, law, progress, "dynamic", dyn_rec.get());
  outputs::OutputRequest request;
  request.runs = {{staging / "kinematic", &kin.get(), &k.result, "kinematic"},
                  {staging / "dynamic", &dyn.get(), &d.result, "dynamic"}};
  request.comparison_file = staging / outputs::kComparisonFile;
  request.comparison_scene = &scene;
  request.plots_dir = staging / outputs::kPlotsDir;
  request.written = [&](const outputs::OutputReport& written) {
    if (a.quiet) return;
    std::printf("scene %s: kinematic %.1f ms, dynamic %.1f ms wall\n", scene.name.c_str(), k.wall_s * 1e3,
                d.wall_s * 1e3);
    PrintComparison(*written.comparison);
  };
  if (kin_rec) {
    request.render = [&](const outputs::RunArtefacts& r) {
      return RenderRun(r, dir, *session, r.scene == &kin.get() ? *kin_rec : *dyn_rec, progress);
    };
  }
  const outputs::OutputReport report = Writing(dir, [&] { return outputs::WriteOutputs(request); });
  Commit(dir);
  if (!a.quiet) {
    std::printf("  outputs         %s/{comparison.json,kinematic/,dynamic/}\n%s%s", out.string().c_str(),
                PlotsLine(scene, report, out / outputs::kPlotsDir).c_str(), report.rendered.c_str());
  }
  const bool failed = k.result.metrics.numerical_failure || d.result.metrics.numerical_failure;
  return failed ? kExitFailed : kExitOk;
}

}  // namespace testbed::app
