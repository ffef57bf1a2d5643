// Runs a sweep's runs (or one shard's: index mod N = K) on a pool of threads into a
// results directory: results.csv rows in run-index order whatever the scheduling, each
// written whole by one write(2) as soon as the rows before it are (a killed sweep leaves
// only complete rows, which --resume keeps), wall times in timings.csv, and per-run
// outputs for the runs `keep` selects. A run that throws is a row with outcome `error`
// and its reason; it never ends the sweep.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "common/directory_lock.h"
#include "sweep/results_table.h"
#include "sweep/sweep_definition.h"
#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

inline constexpr const char* kResultsName = "results.csv";
inline constexpr const char* kTimingsName = "timings.csv";
inline constexpr const char* kRunsDirName = "runs";

struct RunReport;

struct RunOptions {
  std::filesystem::path out;
  int threads = 1;
  Shard shard;
  bool resume = false;
  // After each row written: rows of the shard done (resumed ones included), and its total.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  // Called once every row is written and the manifest is complete, with the directory
  // still locked (the summary and its figures are written there).
  std::function<void(const RunReport&)> finish;
};

struct RunReport {
  std::int64_t shard_runs = 0;
  std::int64_t resumed = 0;  // rows found complete in results.csv
  std::int64_t ran = 0;      // rows run now
  std::array<std::int64_t, kOutcomeCount> outcomes{};  // of the rows run now, by Outcome
  double wall_s = 0.0;
};

// Claims `options.out` (new, empty, or with --resume a directory of the same sweep and
// shard: else config::InputError, nothing written) and locks it, writes sweep.json, runs
// what is left, marks the manifest complete and calls `finish`; the lock is released last. Throws std::runtime_error when a file cannot be written.
RunReport RunSweep(const SweepDefinition& sweep, const RunOptions& options);

// An exclusive lock on a results directory (a sweep's, a merge's, a summary's); throws
// config::InputError when another testbed process holds it.
common::DirectoryLock LockResultsDirectory(const std::filesystem::path& dir);

// One run: its results row (a CSV line) and outcome, its wall time (s), and with
// `keep_dir` its outputs there when `keep` selects it. Never throws for a failing run;
// throws std::runtime_error when its kept outputs cannot be written, and passes on
// controllers::LawInterrupted (RunSweep then stops and rethrows it).
struct RunRow {
  std::string line;
  Outcome outcome = Outcome::kError;
  double wall_s = 0.0;
};
RunRow RunOne(const SweepDefinition& sweep, std::int64_t run, const std::filesystem::path* keep_dir);

}  // namespace testbed::sweep
