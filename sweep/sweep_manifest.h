// DIR/sweep.json: which sweep a results directory holds (the sweep file's and base
// scene's hashes, the testbed version), which shard of it, how many runs, its columns and
// whether it is complete. `--resume` and `merge` refuse directories whose manifest does
// not match; it is also what marks a directory as a sweep's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_definition.h"

namespace testbed::sweep {

inline constexpr const char* kManifestName = "sweep.json";

// Which runs a process takes: those with index mod count = index.
struct Shard {
  std::int64_t index = 0;
  std::int64_t count = 1;
};

// "K/N" with 0 ≤ K < N; throws config::InputError otherwise.
Shard ParseShard(const std::string& text);
// "K/N", as ParseShard reads it.
std::string ShardName(const Shard& shard);

struct SweepManifest {
  std::string name;
  std::string sweep_file;
  std::string sweep_hash;
  std::string base_scene;
  std::string base_hash;
  std::string version;          // the testbed's
  std::int64_t runs = 0;        // of the whole sweep
  Shard shard;
  std::int64_t shard_runs = 0;  // of this shard
  std::vector<std::string> columns;   // the varied columns
  std::vector<std::string> methods;
  std::vector<std::string> groups;    // group keys
  std::vector<std::string> grid;      // grid keys
  bool complete = false;

  std::string Json() const;
  // The fields that say which sweep it is (everything but the shard and completeness).
  bool SameSweep(const SweepManifest& other) const;
};

std::string TestbedVersion();

SweepManifest ManifestOf(const SweepDefinition& sweep, const Shard& shard);

// The runs of `shard` in a sweep of `runs`.
std::int64_t ShardRuns(std::int64_t runs, const Shard& shard);

// Reads DIR/sweep.json; nothing when absent; throws config::InputError naming the file and
// the field when it is not JSON, lacks a field or has another, or a field is not of its
// type and bounds (0 <= shard.index < shard.count, shard_runs the shard's, ...).
std::optional<SweepManifest> ReadManifest(const std::filesystem::path& dir);

}  // namespace testbed::sweep
