// What a results directory gets once its rows are complete, whoever ran them (`sweep
// run`, `sweep merge`, `sweep summary`, the Python module): summary.json from results.csv
// as checked against the manifest, and unless left out the summary figures in plots/.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

// Writes DIR/summary.json (and with `plots` DIR/plots/) and returns the summary. Throws
// config::InputError when results.csv does not match the manifest, std::runtime_error
// when a file or gnuplot fails.
nlohmann::ordered_json WriteSummaryFiles(const SweepManifest& manifest, const std::filesystem::path& dir, bool plots);

}  // namespace testbed::sweep
