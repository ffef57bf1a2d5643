// `testbed sweep merge`: shard directories of one sweep (each complete, every shard
// 0..N-1 once) joined into the directory the unsharded sweep writes: results.csv and
// timings.csv in run-index order, sweep.json as shard 0/1, and the kept runs'
// directories copied into runs/. Mismatched, missing, repeated or unfinished shards are
// config::InputErrors, and nothing is written. The merged directory is staged as a run's
// outputs are (outputs/output_directory.h): it appears whole or not at all, and a merge
// killed half-way leaves only a hidden staging sibling, which the next merge clears.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

// Called with the merged manifest and the directory being written (the staging
// directory, put in place of `out` once it returns): the summary and its figures go there.
using MergeFinish = std::function<void(const SweepManifest& merged, const std::filesystem::path& dir)>;

// Returns the merged manifest. `out` must be new or empty (else config::InputError, as
// OutputDirectory::Claim's refusals). Every shard's sweep.json, results.csv and
// timings.csv is checked (sweep/results_check.h) before anything is written.
SweepManifest MergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                          const MergeFinish& finish = {});

}  // namespace testbed::sweep
