// What a run leaves on disk: metrics.json (all metrics, the scene's name and hash) and
// trajectory.csv, each written whole or not at all.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/scene.h"
#include "engine/simulation.h"

namespace testbed::engine {

// metrics.json content; keys in a fixed order, no wall-clock values (same run, same bytes).
nlohmann::ordered_json MetricsJson(const Scene& scene, const RunMetrics& metrics);

// Creates `out_dir` if needed and writes metrics.json and (if enabled) trajectory.csv.
// Throws std::runtime_error naming the path on failure.
void WriteRunOutputs(const Scene& scene, const RunResult& result,
                     const std::filesystem::path& out_dir);

}  // namespace testbed::engine
