// What the commands print about their runs on stdout: a run's summary (outcome, clearance,
// times, inputs, wall time, and the safety filter's and the sensing model's lines), the
// two plants of `compare` side by side, and the line naming the plots drawn.
#pragma once

#include <filesystem>
#include <string>

#include "engine/simulation.h"
#include "outputs/output_stage.h"
#include "outputs/plant_comparison.h"
#include "scene/scene.h"

namespace testbed::app {

// The scene's line and the run's metrics; `wall_s` is the time the run took.
void PrintSummary(const scene::Scene& scene, const engine::RunMetrics& m, double wall_s);

// The safety filter's lines (when the scene has one): what it did (as in metrics.json) and
// its time per step, which is printed only (it differs between runs).
void PrintFilterSummary(const engine::RunResult& run);

// The sensing model's lines (as in metrics.json), with a sensing block.
void PrintSensingSummary(const engine::RunMetrics& m);

// The kinematic and the dynamic plant's metrics in two columns, and how far they deviate.
void PrintComparison(const outputs::PlantComparison& c);

// The line about the plots, when they were drawn into `plots` ("" when not).
std::string PlotsLine(const scene::Scene& scene, const outputs::OutputReport& report,
                      const std::filesystem::path& plots);

}  // namespace testbed::app
