#include "sweep/sweep_runner.h"

#include <algorithm>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/atomic_file.h"
#include "common/directory_lock.h"
#include "common/file_text.h"
#include "config/config_issue.h"
#include "engine/simulation.h"
#include "outputs/output_directory.h"
#include "outputs/output_stage.h"
#include "sweep/results_check.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string SystemError(const fs::path& path, const std::string& what) {
  return "cannot " + what + " " + path.string() + ": " + std::strerror(errno);
}

// A file rows are appended to, each with one write(2).
class AppendFile {
 public:
  explicit AppendFile(const fs::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(SystemError(path, "open"));
  }
  ~AppendFile() { ::close(fd_); }
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void Write(std::string_view text) {
    while (!text.empty()) {
      const ssize_t n = ::write(fd_, text.data(), text.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error(SystemError(path_, "write"));
      text.remove_prefix(static_cast<size_t>(n));
    }
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

// How many rows of the shard results.csv already holds (checked as a summary checks them:
// the shard's first rows in order, every cell of its kind); the file is cut after them and
// timings.csv rewritten to match.
std::int64_t ResumePoint(const fs::path& dir, const std::string& header, const SweepManifest& manifest) {
  const Shard& shard = manifest.shard;
  const fs::path results = dir / kResultsName;
  const std::string text = common::ReadFileText(results).value_or("");
  if (text.empty()) {  // killed before its header was written, or removed: start over
    common::WriteFileAtomically(results, header);
    common::WriteFileAtomically(dir / kTimingsName, "index,wall_s\n");
    return 0;
  }
  SweepManifest unfinished = manifest;
  unfinished.complete = false;  // rows may be missing: they are what --resume runs
  const std::int64_t done = static_cast<std::int64_t>(
      CheckResults(ParseResults(text, results.string()), unfinished, results.string()).rows.size());
  // The methods' laws may declare other run values than when the rows were written (a
  // rebuilt plug-in): then the rows to come would not fit the header.
  if (text.substr(0, text.find('\n') + 1) != header) {
    throw config::InputError(results.string() + ": other columns than this sweep's now (" +
                             header.substr(0, std::min<size_t>(header.size(), 60)) +
                             "...): a method's law declares other run values (was a plug-in rebuilt?); "
                             "run the sweep into a new directory");
  }
  const size_t kept = text.rfind('\n') + 1;  // the complete lines (npos + 1 = 0: none)
  if (kept != text.size()) fs::resize_file(results, kept);  // a row cut off by a kill

  // The timings of done runs, checked as a merge checks them (a kill between a row and its
  // timing leaves one missing; a timing past the rows is of a run that is redone).
  std::string timing_text = "index,wall_s\n";
  const std::int64_t last_done = shard.index + (done - 1) * shard.count;
  std::error_code ec;
  if (fs::exists(dir / kTimingsName, ec)) {  // a kill right after results.csv's header leaves none
    for (const TimingRow& row : ReadCheckedTimings(dir, unfinished)) {
      if (row.index <= last_done) timing_text += row.line;
    }
  }
  common::WriteFileAtomically(dir / kTimingsName, timing_text);
  return done;
}

// A sweep killed while writing its first sweep.json (GNU parallel stopping the other shards
// when one fails does that) leaves only that file's partial copy: the directory is then
// as empty as before, and the copy, ours by its name, is removed. Anything else stays.
void RemoveKilledClaim(const fs::path& dir) {
  const fs::path partial = common::PartialPath(dir / kManifestName);
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec || it == fs::directory_iterator() || it->path() != partial) return;
  if (it->symlink_status(ec).type() != fs::file_type::regular) return;
  if (++it != fs::directory_iterator()) return;
  fs::remove(partial, ec);
}

// Claims the directory; returns the rows already done.
std::int64_t Claim(const SweepDefinition& sweep, const RunOptions& o, const SweepManifest& manifest,
                   const std::string& header, std::optional<common::DirectoryLock>* lock) {
  const fs::path& dir = o.out;
  outputs::CheckOutputPath(dir);  // as `run`'s --out: a link, a file, below a file, a name too long
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw config::InputError("cannot create the results directory '" + dir.string() + "' (" + ec.message() + ")");
  }
  lock->emplace(LockResultsDirectory(dir));  // first: what it holds is read under the lock
  const std::optional<SweepManifest> there = ReadManifest(dir);
  if (!there) {
    RemoveKilledClaim(dir);
    if (!fs::is_empty(dir, ec)) {
      throw config::InputError(dir.string() + " is not empty and holds no sweep (no " + kManifestName +
                               "): a sweep writes only into a new or empty directory");
    }
    common::WriteFileAtomically(dir / kManifestName, manifest.Json());
    common::WriteFileAtomically(dir / kResultsName, header);
    common::WriteFileAtomically(dir / kTimingsName, "index,wall_s\n");
    return 0;
  }
  if (!there->SameSweep(manifest)) {
    throw config::InputError(dir.string() + " holds results of another sweep ('" + there->name + "', sweep hash " +
                             there->sweep_hash + ", base scene hash " + there->base_hash + ", testbed " +
                             there->version + "; this is '" + sweep.name + "', " + manifest.sweep_hash + ", " +
                             manifest.base_hash + ", " + manifest.version + "): nothing was changed");
  }
  if (there->shard.index != o.shard.index || there->shard.count != o.shard.count) {
    throw config::InputError(dir.string() + " holds shard " + ShardName(there->shard) + " of this sweep, not " +
                             ShardName(o.shard));
  }
  if (!o.resume) {
    throw config::InputError(dir.string() + " already holds " + (there->complete ? "the results" : "a part") +
                             " of this sweep: --resume finishes it, or choose another --out");
  }
  return ResumePoint(dir, header, manifest);
}

bool Kept(Keep keep, Outcome outcome) {
  return keep == Keep::kAll || (keep == Keep::kFailures && outcome != Outcome::kSuccess);
}

std::string WallText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", s);
  return buf;
}

// Rows in shard order, whichever thread finishes first.
class OrderedRows {
 public:
  OrderedRows(const fs::path& dir, std::int64_t next, std::int64_t total,
              const std::function<void(std::int64_t, std::int64_t)>& progress)
      : results_(dir / kResultsName), timings_(dir / kTimingsName), next_(next), total_(total), progress_(progress) {}

  // Throws std::runtime_error when a file cannot be written; every later call then
  // writes nothing (a row half written must stay the last bytes of the file).
  void Put(std::int64_t position, std::int64_t run, RunRow row) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (broken_) return;
    pending_.emplace(position, Pending{run, std::move(row)});
    while (!pending_.empty() && pending_.begin()->first == next_) {
      const Pending& p = pending_.begin()->second;
      try {
        results_.Write(p.row.line);
        timings_.Write(std::to_string(p.run) + "," + WallText(p.row.wall_s) + "\n");
      } catch (...) {
        broken_ = true;
        throw;
      }
      ++outcomes_[static_cast<size_t>(p.row.outcome)];
      pending_.erase(pending_.begin());
      ++next_;
      if (progress_) progress_(next_, total_);
    }
  }
  std::array<std::int64_t, kOutcomeCount> outcomes() const { return outcomes_; }

 private:
  struct Pending {
    std::int64_t run;
    RunRow row;
  };
  std::mutex mutex_;
  bool broken_ = false;
  AppendFile results_;
  AppendFile timings_;
  std::map<std::int64_t, Pending> pending_;
  std::int64_t next_;
  std::int64_t total_;
  std::array<std::int64_t, kOutcomeCount> outcomes_{};
  const std::function<void(std::int64_t, std::int64_t)>& progress_;
};

// A run's plug-in library is the one the sweep loaded: a library rebuilt since fails the
// run (its rows would mix two laws under one method's name).
void CheckLibrary(const SweepDefinition& sweep, const scene::Scene& scene) {
  const auto* plugin = std::get_if<controllers::PluginConfig>(&scene.controller.law);
  if (!plugin) return;
  const auto loaded = sweep.library_sha256.find(plugin->library);
  if (loaded == sweep.library_sha256.end() || loaded->second == plugin->library_sha256) return;
  throw controllers::LawError("'" + plugin->library + "' has changed since the sweep was loaded: its SHA-256 is " +
                              plugin->library_sha256 + ", then " + loaded->second);
}

}  // namespace

common::DirectoryLock LockResultsDirectory(const fs::path& dir) {
  std::optional<common::DirectoryLock> lock = common::DirectoryLock::TryLock(dir);
  if (!lock) throw config::InputError(dir.string() + " is in use by another testbed process running a sweep into it");
  return std::move(*lock);
}

RunRow RunOne(const SweepDefinition& sweep, std::int64_t run, const fs::path* keep_dir) {
  const Clock::time_point t0 = Clock::now();
  RunRow row;
  std::vector<std::string> cells = {std::to_string(run)};
  struct KeptRun {
    scene::Scene scene;
    engine::RunResult result;
  };
  std::optional<KeptRun> keep;
  try {
    const MaterializedRun m = Materialize(sweep, run);
    CheckLibrary(sweep, m.scene);
    engine::RunResult result = engine::RunScene(m.scene, nullptr, sweep.methods[CoordinatesOf(sweep, run).method].law);
    row.outcome = OutcomeOf(result.metrics);
    cells.insert(cells.end(), m.cells.begin(), m.cells.end());
    const std::vector<std::string> metrics = MetricCells(result.metrics, sweep.law_columns);
    cells.insert(cells.end(), metrics.begin(), metrics.end());
    cells.push_back(OutcomeName(row.outcome));
    cells.push_back(result.metrics.numerical_failure.value_or(""));
    if (keep_dir && Kept(sweep.keep, row.outcome)) keep = KeptRun{m.scene, std::move(result)};
  } catch (const controllers::LawInterrupted&) {
    throw;  // not this run's outcome: the sweep stops
  } catch (const std::exception& e) {
    row.outcome = Outcome::kError;
    cells = {std::to_string(run)};
    const std::vector<std::string> fixed = FixedCells(sweep, run);
    cells.insert(cells.end(), fixed.begin(), fixed.end());
    cells.resize(cells.size() + MetricColumns(sweep.law_columns).size());
    cells.push_back(OutcomeName(Outcome::kError));
    cells.push_back(e.what());
  }
  row.line = CsvLine(cells);
  // Outside the run's try: an output that cannot be written stops the sweep (the run
  // itself ran; calling it an error would hide a full disk).
  if (keep) {
    outputs::OutputRequest request;
    request.runs.push_back({*keep_dir / std::to_string(run), &keep->scene, &keep->result, ""});
    outputs::WriteOutputs(request);
  }
  row.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return row;
}

RunReport RunSweep(const SweepDefinition& sweep, const RunOptions& o) {
  const Clock::time_point t0 = Clock::now();
  SweepManifest manifest = ManifestOf(sweep, o.shard);
  const std::string header = CsvLine(HeaderColumns(sweep.columns, sweep.law_columns));
  RunReport report;
  report.shard_runs = manifest.shard_runs;
  std::optional<common::DirectoryLock> dir_lock;
  report.resumed = Claim(sweep, o, manifest, header, &dir_lock);
  const fs::path keep_dir = o.out / kRunsDirName;

  OrderedRows rows(o.out, report.resumed, report.shard_runs, o.progress);
  std::atomic<std::int64_t> next{report.resumed};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::int64_t p; !failed && (p = next.fetch_add(1)) < report.shard_runs;) {
      const std::int64_t run = o.shard.index + p * o.shard.count;
      try {
        rows.Put(p, run, RunOne(sweep, run, sweep.keep == Keep::kNone ? nullptr : &keep_dir));
      } catch (const std::exception&) {  // a row could not be written, or an interrupt: stop
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failed.exchange(true)) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, o.threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failed) std::rethrow_exception(failure);

  report.outcomes = rows.outcomes();
  report.ran = report.shard_runs - report.resumed;
  manifest.complete = true;
  common::WriteFileAtomically(o.out / kManifestName, manifest.Json());
  report.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (o.finish) o.finish(report);  // still locked: the summary and figures are the sweep's too
  return report;
}

}  // namespace testbed::sweep
