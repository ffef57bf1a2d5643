// What a results directory read back must hold before a summary or a merge uses it (it may
// come from anyone: a shared drive, an archive, a hand edit): results.csv with this
// sweep's header and its shard's rows in run order (all of them once sweep.json says the
// shard is complete), each cell of its column's kind; timings.csv with its header and rows
// of the shard's runs in order, each a finite wall time >= 0. Every problem is a
// config::InputError naming the file, the line and the column.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/results_table.h"
#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

// DIR/results.csv, checked.
ResultsTable ReadCheckedResults(const std::filesystem::path& dir, const SweepManifest& manifest);

// `table` (read from `label`) checked as above; returned unchanged when it passes.
ResultsTable CheckResults(ResultsTable table, const SweepManifest& manifest, const std::string& label);

// DIR/timings.csv, checked: its rows as written (with their newlines), by run index.
struct TimingRow {
  std::int64_t index = 0;
  std::string line;
};
std::vector<TimingRow> ReadCheckedTimings(const std::filesystem::path& dir, const SweepManifest& manifest);

}  // namespace testbed::sweep
