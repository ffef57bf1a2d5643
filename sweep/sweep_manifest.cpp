#include "sweep/sweep_manifest.h"

#include <nlohmann/json.hpp>

#include "common/file_text.h"
#include "config/config_issue.h"

namespace testbed::sweep {

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto bad = [&text](const std::string& why) {
    return config::InputError("--shard " + text + ": " + why + " (expected K/N with 0 <= K < N, e.g. 0/4)");
  };
  if (slash == std::string::npos) throw bad("no '/'");
  const auto number = [&](const std::string& s) -> std::int64_t {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
      throw bad("'" + s + "' is not a whole number");
    }
    return std::stoll(s);
  };
  Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.count < 1) throw bad("N must be at least 1");
  if (shard.index >= shard.count) throw bad("K must be below N (shards count from 0)");
  return shard;
}

std::string TestbedVersion() { return TESTBED_VERSION; }

std::int64_t ShardRuns(std::int64_t runs, const Shard& shard) {
  return runs > shard.index ? (runs - shard.index + shard.count - 1) / shard.count : 0;
}

SweepManifest ManifestOf(const SweepDefinition& s, const Shard& shard) {
  SweepManifest m;
  m.name = s.name;
  m.sweep_file = s.file;
  m.sweep_hash = s.sweep_hash;
  m.base_scene = s.base_scene;
  m.base_hash = s.base_hash;
  m.version = TestbedVersion();
  m.runs = s.RunCount();
  m.shard = shard;
  m.shard_runs = ShardRuns(m.runs, shard);
  m.columns = s.columns;
  for (const Method& method : s.methods) m.methods.push_back(method.name);
  for (const Axis& a : s.groups) m.groups.push_back(a.key);
  for (const Axis& a : s.grid) m.grid.push_back(a.key);
  return m;
}

std::string SweepManifest::Json() const {
  nlohmann::ordered_json j;
  j["sweep"] = name;
  j["sweep_file"] = sweep_file;
  j["sweep_hash"] = sweep_hash;
  j["base_scene"] = base_scene;
  j["base_scene_hash"] = base_hash;
  j["testbed_version"] = version;
  j["runs"] = runs;
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  j["shard_runs"] = shard_runs;
  j["columns"] = columns;
  j["methods"] = methods;
  j["groups"] = groups;
  j["grid"] = grid;
  j["complete"] = complete;
  return j.dump(2) + "\n";
}

bool SweepManifest::SameSweep(const SweepManifest& o) const {
  return name == o.name && sweep_hash == o.sweep_hash && base_hash == o.base_hash && version == o.version &&
         runs == o.runs && columns == o.columns && methods == o.methods && groups == o.groups && grid == o.grid;
}

std::optional<SweepManifest> ReadManifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kManifestName;
  const std::optional<std::string> text = common::ReadFileText(file);
  if (!text) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(*text);
    SweepManifest m;
    m.name = j.at("sweep").get<std::string>();
    m.sweep_file = j.at("sweep_file").get<std::string>();
    m.sweep_hash = j.at("sweep_hash").get<std::string>();
    m.base_scene = j.at("base_scene").get<std::string>();
    m.base_hash = j.at("base_scene_hash").get<std::string>();
    m.version = j.at("testbed_version").get<std::string>();
    m.runs = j.at("runs").get<std::int64_t>();
    m.shard = {j.at("shard").at("index").get<std::int64_t>(), j.at("shard").at("count").get<std::int64_t>()};
    m.shard_runs = j.at("shard_runs").get<std::int64_t>();
    m.columns = j.at("columns").get<std::vector<std::string>>();
    m.methods = j.at("methods").get<std::vector<std::string>>();
    m.groups = j.at("groups").get<std::vector<std::string>>();
    m.grid = j.at("grid").get<std::vector<std::string>>();
    m.complete = j.at("complete").get<bool>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw config::InputError(file.string() + ": not a sweep manifest: " + e.what());
  }
}

}  // namespace testbed::sweep
