#include "sweep/sweep_merge.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "common/atomic_file.h"
#include "common/plural.h"
#include "config/config_issue.h"
#include "outputs/output_directory.h"
#include "sweep/results_check.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_summary.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;

// What a merge writes into its directory (the summary and figures through `finish`).
const std::vector<std::string>& MergedNames() {
  static const std::vector<std::string> names = {kResultsName, kTimingsName, kManifestName,
                                                 kRunsDirName, kSummaryName, kPlotsDirName};
  return names;
}

// Every shard's manifest, read and checked to be one sweep's, each complete.
std::vector<SweepManifest> ReadManifests(const std::vector<fs::path>& dirs) {
  std::vector<SweepManifest> manifests;
  for (const fs::path& dir : dirs) {
    std::optional<SweepManifest> m = ReadManifest(dir);
    if (!m) throw config::InputError(dir.string() + " holds no sweep (no " + std::string(kManifestName) + ")");
    if (!m->SameSweep(manifests.empty() ? *m : manifests.front())) {
      throw config::InputError(dir.string() + " holds another sweep than " + dirs.front().string() + " ('" + m->name +
                               "', sweep hash " + m->sweep_hash + ", base scene hash " + m->base_hash + ")");
    }
    if (!m->complete) {
      throw config::InputError(dir.string() + " holds shard " + ShardName(m->shard) +
                               " unfinished: finish it with `testbed sweep run ... --shard " + ShardName(m->shard) +
                               " --resume`");
    }
    manifests.push_back(std::move(*m));
  }
  return manifests;
}

// The position in `dirs` of each shard index, every one of 0..N-1 given once.
std::vector<size_t> ShardOrder(const std::vector<fs::path>& dirs, const std::vector<SweepManifest>& manifests) {
  const std::int64_t n = manifests.front().shard.count;  // >= 1, every index below it (ReadManifest)
  if (n > static_cast<std::int64_t>(dirs.size())) {
    throw config::InputError("merge: " + dirs.front().string() + " is one of " + common::Counted(n, "shard") +
                             ", but " + std::to_string(dirs.size()) + " given");
  }
  std::vector<size_t> by_index(static_cast<size_t>(n), dirs.size());
  for (size_t k = 0; k < dirs.size(); ++k) {
    const Shard& s = manifests[k].shard;
    if (s.count != n) {
      throw config::InputError(dirs[k].string() + " is shard " + ShardName(s) + ", but " + dirs.front().string() +
                               " is one of " + std::to_string(n));
    }
    size_t& at = by_index[static_cast<size_t>(s.index)];
    if (at != dirs.size()) {
      throw config::InputError("shard " + ShardName(s) + " is given twice: " + dirs[at].string() + " and " +
                               dirs[k].string());
    }
    at = k;
  }
  return by_index;
}

// results.csv and timings.csv of the whole sweep from every shard's, checked before use.
struct MergedTables {
  std::string results;
  std::string timings = "index,wall_s\n";
};
MergedTables MergeTables(const std::vector<fs::path>& dirs, const std::vector<SweepManifest>& manifests,
                         const std::vector<size_t>& by_index) {
  std::vector<ResultsTable> tables;
  std::vector<std::vector<TimingRow>> timings;
  for (const size_t k : by_index) {
    tables.push_back(ReadCheckedResults(dirs[k], manifests[k]));
    timings.push_back(ReadCheckedTimings(dirs[k], manifests[k]));
    if (tables.back().header != tables.front().header) {  // the laws' columns can differ (a rebuilt plug-in)
      throw config::InputError((dirs[k] / kResultsName).string() + ": other columns than " +
                               (dirs[by_index.front()] / kResultsName).string() +
                               "'s: a method's law declares other run values (was a plug-in rebuilt?)");
    }
  }
  const SweepManifest& first = manifests.front();
  const std::int64_t n = first.shard.count;
  MergedTables merged;
  merged.results = CsvLine(tables.front().header);  // checked: every shard's is the first's
  for (std::int64_t i = 0; i < first.runs; ++i) {
    merged.results += CsvLine(tables[static_cast<size_t>(i % n)].rows[static_cast<size_t>(i / n)]);
  }
  // Timings by their index (a shard killed between a row and its timing lacks that one).
  std::vector<const std::string*> timing_of(static_cast<size_t>(first.runs), nullptr);
  for (const auto& rows : timings) {
    for (const TimingRow& row : rows) timing_of[static_cast<size_t>(row.index)] = &row.line;
  }
  for (const std::string* line : timing_of) {
    if (line) merged.timings += *line;
  }
  return merged;
}

}  // namespace

SweepManifest MergeShards(const std::vector<fs::path>& dirs, const fs::path& out, const MergeFinish& finish) {
  if (dirs.empty()) throw config::InputError("merge: name the shard directories");
  const std::vector<SweepManifest> manifests = ReadManifests(dirs);
  const std::vector<size_t> by_index = ShardOrder(dirs, manifests);
  const MergedTables tables = MergeTables(dirs, manifests, by_index);
  SweepManifest merged = manifests.front();
  merged.shard = {0, 1};
  merged.shard_runs = merged.runs;
  merged.complete = true;

  // Staged as a run's outputs: a merge killed half-way leaves at most its staging
  // directory, which the next claim clears; the merged directory appears whole or not at all.
  outputs::OutputDirectory dir = outputs::OutputDirectory::Claim(out, MergedNames());
  std::error_code ec;
  // Not over earlier results (a marked directory passes the claim); another merge into `out`
  // is kept out by the claim's lock, and Commit refuses if anything else fills it meanwhile.
  if (fs::exists(out, ec) && !fs::is_empty(out, ec)) {
    throw config::InputError(out.string() + " exists and is not an empty directory: merge writes into a new one");
  }
  const fs::path& staging = dir.staging();
  try {
    // The kept runs' directories, copied (each run is in exactly one shard).
    for (const size_t k : by_index) {
      if (fs::is_directory(dirs[k] / kRunsDirName)) {
        fs::copy(dirs[k] / kRunsDirName, staging / kRunsDirName, fs::copy_options::recursive);
      }
    }
    common::WriteFileAtomically(staging / kResultsName, tables.results);
    common::WriteFileAtomically(staging / kTimingsName, tables.timings);
    common::WriteFileAtomically(staging / kManifestName, merged.Json());
    if (finish) finish(merged, staging);
  } catch (const config::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // fs::filesystem_error too: name the merged directory
    throw std::runtime_error(dir.InFinalTerms(e.what()));
  }
  dir.Commit();  // `out` was new or empty: nothing of anyone else's to put back, no warning
  return merged;
}

}  // namespace testbed::sweep
