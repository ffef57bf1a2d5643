#include "sweep/sweep_merge.h"

#include <optional>
#include <string>
#include <string_view>

#include "common/atomic_file.h"
#include "common/file_text.h"
#include "config/config_issue.h"
#include "sweep/results_table.h"
#include "sweep/sweep_runner.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;

// The complete lines of a file after its header, each with its newline.
std::vector<std::string> BodyLines(const fs::path& path, std::string* header) {
  const std::optional<std::string> text = common::ReadFileText(path);
  if (!text) throw config::InputError("cannot read " + path.string());
  std::vector<std::string> lines;
  for (const std::string_view line : CompleteLines(*text)) lines.push_back(std::string(line) + "\n");
  if (!lines.empty()) {
    *header = lines.front();
    lines.erase(lines.begin());
  }
  return lines;
}

std::string ShardName(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace

SweepManifest MergeShards(const std::vector<fs::path>& dirs, const fs::path& out) {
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
  const std::int64_t n = manifests.front().shard.count;
  std::vector<const fs::path*> by_index(static_cast<size_t>(n), nullptr);
  for (size_t k = 0; k < dirs.size(); ++k) {
    const Shard& s = manifests[k].shard;
    if (s.count != n) {
      throw config::InputError(dirs[k].string() + " is shard " + ShardName(s) + ", but " + dirs.front().string() +
                               " is one of " + std::to_string(n));
    }
    if (by_index[static_cast<size_t>(s.index)]) {
      throw config::InputError("shard " + ShardName(s) + " is given twice: " +
                               by_index[static_cast<size_t>(s.index)]->string() + " and " + dirs[k].string());
    }
    by_index[static_cast<size_t>(s.index)] = &dirs[k];
  }
  std::string missing;
  for (std::int64_t k = 0; k < n; ++k) {
    if (!by_index[static_cast<size_t>(k)]) missing += (missing.empty() ? "" : ", ") + ShardName({k, n});
  }
  if (!missing.empty()) throw config::InputError("merge: missing shard(s) " + missing);

  std::error_code ec;
  if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec))) {
    throw config::InputError(out.string() + " exists and is not an empty directory: merge writes into a new one");
  }
  std::vector<std::vector<std::string>> rows(static_cast<size_t>(n)), timings(static_cast<size_t>(n));
  std::string header, timing_header;
  for (std::int64_t k = 0; k < n; ++k) {
    const fs::path& dir = *by_index[static_cast<size_t>(k)];
    std::string h;
    rows[static_cast<size_t>(k)] = BodyLines(dir / kResultsName, &h);
    if (k == 0) header = h;
    if (h != header) throw config::InputError((dir / kResultsName).string() + ": another header than shard 0's");
    timings[static_cast<size_t>(k)] = BodyLines(dir / kTimingsName, &timing_header);
    if (static_cast<std::int64_t>(rows[static_cast<size_t>(k)].size()) != ShardRuns(manifests.front().runs, {k, n})) {
      throw config::InputError((dir / kResultsName).string() + " holds " + std::to_string(rows[static_cast<size_t>(k)].size()) +
                               " rows, not the shard's " + std::to_string(ShardRuns(manifests.front().runs, {k, n})));
    }
  }
  std::string results = header, timing_text = "index,wall_s\n";
  for (std::int64_t i = 0; i < manifests.front().runs; ++i) {
    const auto shard = static_cast<size_t>(i % n), position = static_cast<size_t>(i / n);
    const std::string& row = rows[shard][position];
    if (RowIndex(row) != i) {
      throw config::InputError(by_index[shard]->string() + ": row " + std::to_string(position + 1) +
                               " is not run " + std::to_string(i));
    }
    results += row;
  }
  // Timings by their index (a shard killed between a row and its timing lacks that one).
  std::vector<const std::string*> timing_of(static_cast<size_t>(manifests.front().runs), nullptr);
  for (const auto& lines : timings) {
    for (const std::string& line : lines) {
      const std::optional<std::int64_t> i = RowIndex(line);
      if (i && *i < manifests.front().runs) timing_of[static_cast<size_t>(*i)] = &line;
    }
  }
  for (const std::string* line : timing_of) {
    if (line) timing_text += *line;
  }
  SweepManifest merged = manifests.front();
  merged.shard = {0, 1};
  merged.shard_runs = merged.runs;
  merged.complete = true;
  fs::create_directories(out);
  // The kept runs' directories, copied (each run is in exactly one shard).
  for (const fs::path* dir : by_index) {
    if (fs::is_directory(*dir / kRunsDirName)) {
      fs::copy(*dir / kRunsDirName, out / kRunsDirName, fs::copy_options::recursive);
    }
  }
  common::WriteFileAtomically(out / kResultsName, results);
  common::WriteFileAtomically(out / kTimingsName, timing_text);
  common::WriteFileAtomically(out / kManifestName, merged.Json());
  return merged;
}

}  // namespace testbed::sweep
