#include "app/overlay_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/exit_code.h"
#include "app/run_outputs.h"
#include "app/run_summary.h"
#include "outputs/run_directory_reader.h"
#include "outputs/run_plots.h"

namespace testbed::app {
namespace {

// The legend of run k: its scene's name, with its plant and directory when another run
// has the same name.
std::string Label(const std::vector<outputs::RunOnDisk>& runs, const std::vector<std::string>& dirs, size_t k) {
  const std::string& name = runs[k].scene.name;
  const auto same_name = [&name](const outputs::RunOnDisk& o) { return o.scene.name == name; };
  if (std::count_if(runs.begin(), runs.end(), same_name) == 1) return name;
  return name + " (" + std::string(ToString(runs[k].scene.plant)) + ", " + dirs[k] + ")";
}

}  // namespace

CLI::App* AddOverlayCommand(CLI::App* app, OverlayArgs* a) {
  CLI::App* overlay = app->add_subcommand(
      "overlay", "Draw several runs' figures on one set of axes (route, position, state, input, clearance), "
                 "each run labelled by its scene's name");
  overlay->add_option("runs", a->runs, "Run output directories (as `run` wrote them: scene.yaml, "
                                       "trajectory.csv, metrics.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  overlay->add_option("--out,-o", a->out, "Output directory for the figures (default: out/overlay-<first scene name>)");
  overlay->add_flag("--quiet,-q", a->quiet, "Print nothing on success");
  return overlay;
}

int RunOverlayCommand(const OverlayArgs& a) {
  std::vector<outputs::RunOnDisk> runs;
  for (const std::string& d : a.runs) runs.push_back(outputs::ReadRunDirectory(d));
  scene::Scene scene = runs.front().scene;
  for (const auto& r : runs) scene.duration = std::max(scene.duration, r.scene.duration);
  const std::string first_name = scene.name;
  scene.name = "overlay of " + std::to_string(runs.size()) + " runs";  // the figures' titles
  std::vector<outputs::PlotRun> plotted;
  for (size_t k = 0; k < runs.size(); ++k) plotted.push_back({Label(runs, a.runs, k), &runs[k].result});
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path("out") / ("overlay-" + first_name)
                                                  : std::filesystem::path(a.out);
  outputs::OutputDirectory dir =
      outputs::OutputDirectory::Claim(out, outputs::PlotFileNames(scene, plotted));  // refused: exit 2
  Writing(dir, [&] { return outputs::WritePlots(scene, plotted, dir.staging()); });
  Commit(dir);
  if (!a.quiet) {
    std::printf("overlay of %zu runs\n", runs.size());
    for (const auto& p : plotted) std::printf("  %s\n", p.label.c_str());
    outputs::OutputReport report;
    report.plots = true;
    std::printf("%s", PlotsLine(scene, report, out).c_str());
  }
  return kExitOk;
}

}  // namespace testbed::app
