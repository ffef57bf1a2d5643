#include "outputs/output_stage.h"

#include <algorithm>

#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "outputs/metrics_json.h"
#include "outputs/run_plots.h"
#include "outputs/trajectory_csv.h"
#include "scene/canonical_scene.h"

namespace testbed::outputs {
namespace {

void WriteRun(const RunArtefacts& run, OutputReport* report) {
  std::error_code ec;
  std::filesystem::create_directories(run.dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + run.dir.string() + "'");
  // What ran, after --set and the plant of a comparison: `testbed run` on it runs it again.
  const std::filesystem::path scene = run.dir / kSceneFile;
  common::WriteFileAtomically(scene, scene::CanonicalSceneYaml(*run.scene));
  report->files.push_back(scene);
  if (run.scene->output.trajectory) {
    const std::filesystem::path csv = run.dir / kTrajectoryFile;
    common::WriteFileAtomically(csv, TrajectoryCsv(*run.scene, *run.result));
    report->files.push_back(csv);
  }
  const std::filesystem::path metrics = run.dir / kMetricsFile;
  common::WriteFileAtomically(metrics, MetricsJson(*run.scene, run.result->metrics).dump(2) + "\n");
  report->files.push_back(metrics);
}

}  // namespace

OutputReport WriteOutputs(const OutputRequest& request) {
  if (request.runs.empty()) throw std::invalid_argument("WriteOutputs: no runs");
  OutputReport report;
  for (const RunArtefacts& run : request.runs) WriteRun(run, &report);
  if (request.comparison_file) {
    if (request.runs.size() != 2 || !request.comparison_scene) {
      throw std::invalid_argument("WriteOutputs: a comparison needs two runs and its scene");
    }
    report.comparison = ComparePlants(*request.runs[0].result, *request.runs[1].result);
    common::WriteFileAtomically(*request.comparison_file,
                                ComparisonJson(*request.comparison_scene, *report.comparison).dump(2) + "\n");
    report.files.push_back(*request.comparison_file);
  }
  // A run that ended before its first control step (a collision stop or a diverged
  // obstacle at t = 0) has no trajectory to draw: then no plots, not an error.
  const bool drawable = std::all_of(request.runs.begin(), request.runs.end(),
                                    [](const RunArtefacts& r) { return !r.result->trajectory.empty(); });
  if (request.plots_dir && request.runs.front().scene->output.plots.enabled && drawable) {
    std::vector<PlotRun> plotted;
    for (const RunArtefacts& run : request.runs) plotted.push_back({run.label, run.result});
    for (const std::filesystem::path& f : WritePlots(*request.runs.front().scene, plotted, *request.plots_dir)) {
      report.files.push_back(f);
    }
    report.plots = true;
  }
  if (request.written) request.written(report);
  if (request.render) {
    for (const RunArtefacts& run : request.runs) report.rendered += request.render(run);
  }
  return report;
}

}  // namespace testbed::outputs
