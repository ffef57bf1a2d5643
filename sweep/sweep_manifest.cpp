#include "sweep/sweep_manifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "common/file_text.h"
#include "config/config_issue.h"
#include "sweep/results_table.h"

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

std::string ShardName(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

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

namespace {

// A manifest's fields read strictly: each of its type and bounds, no other field; a
// problem is config::InputError naming the file and the field.
class ManifestReader {
 public:
  ManifestReader(const nlohmann::json& j, std::string file) : j_(j), file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw config::InputError(file_ + ": " + field + ": " + message + " (not a manifest the testbed wrote)");
  }
  const nlohmann::json& At(const nlohmann::json& parent, const std::string& key, const std::string& field) const {
    if (!parent.contains(key)) Fail(field, "missing");
    return parent.at(key);
  }
  std::string String(const std::string& key) const {
    const nlohmann::json& v = At(j_, key, key);
    if (!v.is_string()) Fail(key, "expected a string");
    return v.get<std::string>();
  }
  std::string Hash(const std::string& key) const {
    const std::string h = String(key);
    if (h.size() != 16 || h.find_first_not_of("0123456789abcdef") != std::string::npos) {
      Fail(key, "expected 16 hexadecimal digits");
    }
    return h;
  }
  std::int64_t Integer(const nlohmann::json& parent, const std::string& key, const std::string& field,
                       std::int64_t low, std::int64_t high) const {
    const nlohmann::json& v = At(parent, key, field);
    if (!v.is_number_integer()) Fail(field, "expected a whole number");
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(high) : v.get<std::int64_t>() > high) {
      Fail(field, "above " + std::to_string(high));
    }
    const std::int64_t n = v.get<std::int64_t>();
    if (n < low) Fail(field, std::to_string(n) + " is below " + std::to_string(low));
    return n;
  }
  std::vector<std::string> Strings(const std::string& key) const {
    const nlohmann::json& v = At(j_, key, key);
    if (!v.is_array()) Fail(key, "expected a list of strings");
    std::vector<std::string> out;
    for (const nlohmann::json& item : v) {
      if (!item.is_string()) Fail(key, "expected a list of strings");
      out.push_back(item.get<std::string>());
    }
    return out;
  }
  bool Bool(const std::string& key) const {
    const nlohmann::json& v = At(j_, key, key);
    if (!v.is_boolean()) Fail(key, "expected true or false");
    return v.get<bool>();
  }

 private:
  const nlohmann::json& j_;
  std::string file_;
};

constexpr std::int64_t kMaxManifestRuns = std::int64_t{1} << 31;  // the sweep loader's limit

SweepManifest ManifestFrom(const nlohmann::json& j, const std::string& file) {
  const ManifestReader r(j, file);
  if (!j.is_object()) r.Fail("<root>", "expected an object");
  static const std::vector<std::string> kFields = {
      "sweep", "sweep_file", "sweep_hash", "base_scene", "base_scene_hash", "testbed_version", "runs", "shard",
      "shard_runs", "columns", "methods", "groups", "grid", "complete"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(kFields.begin(), kFields.end(), key) == kFields.end()) r.Fail(key, "unknown field");
  }
  SweepManifest m;
  m.name = r.String("sweep");
  m.sweep_file = r.String("sweep_file");
  m.sweep_hash = r.Hash("sweep_hash");
  m.base_scene = r.String("base_scene");
  m.base_hash = r.Hash("base_scene_hash");
  m.version = r.String("testbed_version");
  m.runs = r.Integer(j, "runs", "runs", 1, kMaxManifestRuns);
  const nlohmann::json& shard = r.At(j, "shard", "shard");
  if (!shard.is_object() || shard.size() != 2) r.Fail("shard", "expected {index, count}");
  m.shard.count = r.Integer(shard, "count", "shard.count", 1, kMaxManifestRuns);
  m.shard.index = r.Integer(shard, "index", "shard.index", 0, kMaxManifestRuns);
  if (m.shard.index >= m.shard.count) {
    r.Fail("shard.index", std::to_string(m.shard.index) + " is not below shard.count " + std::to_string(m.shard.count));
  }
  m.shard_runs = r.Integer(j, "shard_runs", "shard_runs", 0, m.runs);
  if (m.shard_runs != ShardRuns(m.runs, m.shard)) {
    r.Fail("shard_runs", std::to_string(m.shard_runs) + " is not the " + std::to_string(ShardRuns(m.runs, m.shard)) +
                             " runs of shard " + std::to_string(m.shard.index) + "/" + std::to_string(m.shard.count) +
                             " of " + std::to_string(m.runs));
  }
  m.columns = r.Strings("columns");
  m.methods = r.Strings("methods");
  m.groups = r.Strings("groups");
  m.grid = r.Strings("grid");
  if (m.methods.empty()) r.Fail("methods", "a sweep has at least one method");
  if (m.columns.empty() || m.columns.front() != "method") r.Fail("columns", "the first column is 'method'");
  std::vector<std::string> taken = {"index", "outcome", "reason"};  // results.csv's other columns
  const std::vector<std::string> metrics = MetricColumns({});
  taken.insert(taken.end(), metrics.begin(), metrics.end());
  for (const std::string& c : m.columns) {
    if (std::find(taken.begin(), taken.end(), c) != taken.end()) r.Fail("columns", "'" + c + "' is there twice, or a fixed column's name");
    taken.push_back(c);
  }
  for (const auto* keys : {&m.groups, &m.grid}) {
    for (const std::string& key : *keys) {
      if (std::find(m.columns.begin(), m.columns.end(), key) == m.columns.end()) {
        r.Fail(keys == &m.groups ? "groups" : "grid", "'" + key + "' is not one of the columns");
      }
    }
  }
  m.complete = r.Bool("complete");
  return m;
}

}  // namespace

std::optional<SweepManifest> ReadManifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kManifestName;
  const std::optional<std::string> text = common::ReadFileText(file);
  if (!text) return std::nullopt;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    throw config::InputError(file.string() + ": not a sweep manifest: " + e.what());
  }
  return ManifestFrom(j, file.string());
}

}  // namespace testbed::sweep
