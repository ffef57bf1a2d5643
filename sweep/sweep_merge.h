// `testbed sweep merge`: shard directories of one sweep (each complete, every shard
// 0..N-1 once) joined into the directory the unsharded sweep writes: results.csv and
// timings.csv in run-index order, sweep.json as shard 0/1, and the kept runs'
// directories copied into runs/. Mismatched, missing, repeated or unfinished shards are
// config::InputErrors, and nothing is written.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

// Returns the merged manifest; `finish` is called last, with `out` still locked (the
// summary and its figures are written there). Every shard's sweep.json, results.csv and
// timings.csv is checked (sweep/results_check.h) before anything is written.
SweepManifest MergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                          const std::function<void(const SweepManifest&)>& finish = {});

}  // namespace testbed::sweep
