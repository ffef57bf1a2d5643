// The one way a command writes what its runs leave on disk (run, compare, check, and the
// coming sweep): each run's effective scene (scene.yaml), metrics.json and trajectory.csv
// (as its scene's `output` says) in its own directory, the runs' plots overlaid where asked, comparison.json of two
// plants, and whatever the caller renders (video, frames) per run.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "outputs/plant_comparison.h"
#include "scene/scene.h"

namespace testbed::outputs {

// What each run's directory holds, and the names a command gives its other outputs.
inline constexpr const char* kSceneFile = "scene.yaml";
inline constexpr const char* kTrajectoryFile = "trajectory.csv";
inline constexpr const char* kMetricsFile = "metrics.json";
inline constexpr const char* kComparisonFile = "comparison.json";
inline constexpr const char* kPlotsDir = "plots";

// One run's artefacts.
struct RunArtefacts {
  std::filesystem::path dir;  // metrics.json, trajectory.csv (and what `render` writes)
  const scene::Scene* scene = nullptr;
  const engine::RunResult* result = nullptr;
  std::string label;  // its legend in overlaid plots ("kinematic", "dynamic")
};

struct OutputRequest {
  std::vector<RunArtefacts> runs;
  // Draw every run's plots, overlaid, into this directory (when the first run's scene has
  // output.plots.enabled).
  std::optional<std::filesystem::path> plots_dir;
  // comparison.json of runs[0] (kinematic) and runs[1] (dynamic) for this scene, here.
  std::optional<std::filesystem::path> comparison_file;
  const scene::Scene* comparison_scene = nullptr;
  // Called once the files above are written, before rendering (to print summaries).
  std::function<void(const struct OutputReport&)> written;
  // Called last, for each run (frames and video); returns lines to print. Empty: nothing
  // rendered.
  std::function<std::string(const RunArtefacts&)> render;
};

struct OutputReport {
  std::vector<std::filesystem::path> files;  // written, in order
  bool plots = false;                        // plots_dir got its figures
  std::optional<PlantComparison> comparison;
  std::string rendered;                      // what `render` returned, run by run
};

// Writes everything the request names. Throws std::runtime_error naming the path when a
// file or a tool (gnuplot) fails; what was written whole stays.
OutputReport WriteOutputs(const OutputRequest& request);

}  // namespace testbed::outputs
