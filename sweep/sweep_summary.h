// What a study reports, computed from results.csv alone (so a sweep, a resumed sweep and
// a merge of shards give the same bytes): per method, and per method and group value,
// the success rate with its 95% Wilson interval, the rates of each other outcome,
// quantiles of reach time and of minimum clearance, the inadmissible and Riccati-failure
// rates; with a grid, the grid points where a method meets the paper's claim (success
// with admissible inputs) and the best of them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "sweep/results_table.h"
#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

inline constexpr const char* kSummaryName = "summary.json";

// The 95% Wilson score interval of `successes` out of `n` (n > 0): {low, high}.
std::pair<double, double> WilsonInterval(std::int64_t successes, std::int64_t n);

nlohmann::ordered_json Summarize(const SweepManifest& manifest, const ResultsTable& results);

// The printed table of a summary: one line per method (and per group value).
std::string SummaryText(const nlohmann::ordered_json& summary);

}  // namespace testbed::sweep
