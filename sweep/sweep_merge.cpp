#include "sweep/sweep_merge.h"

#include <optional>
#include <string>

#include "common/atomic_file.h"
#include "common/directory_lock.h"
#include "common/plural.h"
#include "config/config_issue.h"
#include "outputs/output_directory.h"
#include "sweep/results_check.h"
#include "sweep/sweep_runner.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;

}  // namespace

SweepManifest MergeShards(const std::vector<fs::path>& dirs, const fs::path& out,
                          const std::function<void(const SweepManifest&)>& finish) {
  if (dirs.empty()) throw config::InputError("merge: name the shard directories");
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
  const std::int64_t n = manifests.front().shard.count;  // >= 1, every index below it (ReadManifest)
  if (n > static_cast<std::int64_t>(dirs.size())) {
    throw config::InputError("merge: " + dirs.front().string() + " is one of " + common::Counted(n, "shard") +
                             ", but " + std::to_string(dirs.size()) + " given");
  }
  std::vector<size_t> by_index(static_cast<size_t>(n), dirs.size());  // shard index -> position in `dirs`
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
  // Every shard's tables, checked against its manifest before anything is written.
  std::vector<ResultsTable> tables;
  std::vector<std::vector<TimingRow>> timings;
  for (const size_t k : by_index) {
    tables.push_back(ReadCheckedResults(dirs[k], manifests[k]));
    timings.push_back(ReadCheckedTimings(dirs[k], manifests[k]));
  }

  outputs::CheckOutputPath(out);  // not a file, a link, below a file
  const SweepManifest& first = manifests.front();
  std::string results = CsvLine(HeaderColumns(first.columns)), timing_text = "index,wall_s\n";
  for (std::int64_t i = 0; i < first.runs; ++i) {
    results += CsvLine(tables[static_cast<size_t>(i % n)].rows[static_cast<size_t>(i / n)]);
  }
  // Timings by their index (a shard killed between a row and its timing lacks that one).
  std::vector<const std::string*> timing_of(static_cast<size_t>(first.runs), nullptr);
  for (const auto& rows : timings) {
    for (const TimingRow& row : rows) timing_of[static_cast<size_t>(row.index)] = &row.line;
  }
  for (const std::string* line : timing_of) {
    if (line) timing_text += *line;
  }
  SweepManifest merged = first;
  merged.shard = {0, 1};
  merged.shard_runs = merged.runs;
  merged.complete = true;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw config::InputError("cannot create the results directory '" + out.string() + "' (" + ec.message() + ")");
  const common::DirectoryLock lock = LockResultsDirectory(out);
  if (!fs::is_empty(out, ec)) {  // checked under the lock: no other merge can fill it meanwhile
    throw config::InputError(out.string() + " exists and is not an empty directory: merge writes into a new one");
  }
  // The kept runs' directories, copied (each run is in exactly one shard).
  for (const size_t k : by_index) {
    if (fs::is_directory(dirs[k] / kRunsDirName)) {
      fs::copy(dirs[k] / kRunsDirName, out / kRunsDirName, fs::copy_options::recursive);
    }
  }
  common::WriteFileAtomically(out / kResultsName, results);
  common::WriteFileAtomically(out / kTimingsName, timing_text);
  common::WriteFileAtomically(out / kManifestName, merged.Json());
  if (finish) finish(merged);
  return merged;
}

}  // namespace testbed::sweep
