#include "outputs/run_directory_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/file_text.h"
#include "config/config_issue.h"
#include "outputs/output_stage.h"
#include "outputs/trajectory_csv.h"
#include "scene/scene_loader.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;
using config::InputError;

std::string ReadAll(const fs::path& path) {
  std::optional<std::string> text = common::ReadFileText(path);
  if (!text) throw InputError(path.string() + ": cannot read it (is this a run's output directory?)");
  return std::move(*text);
}

std::vector<std::string_view> Cells(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

double Number(std::string_view cell, std::string_view column, const fs::path& file, size_t row) {
  double v = 0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size()) {
    throw InputError(file.string() + ": row " + std::to_string(row) + ", column " + std::string(column) + ": '" +
                     std::string(cell) + "' is not a number");
  }
  return v;
}

// The series of trajectory.csv, its columns found by name, into run->trajectory; a last
// row whose input cells are empty is the run's end (RunResult::end).
void ReadTrajectory(const fs::path& file, const scene::Scene& scene, engine::RunResult* run) {
  std::istringstream in(ReadAll(file));
  std::string line;
  std::getline(in, line);
  std::unordered_map<std::string, size_t> column;
  // Copies: `line` is reused for the rows, and the header names their cells in errors.
  std::vector<std::string> header;
  for (const std::string_view name : Cells(line)) header.emplace_back(name);
  for (size_t i = 0; i < header.size(); ++i) column.emplace(header[i], i);
  const auto at = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) throw InputError(file.string() + ": no column '" + name + "' (not this scene's trajectory)");
    return it->second;
  };
  const size_t t = at("t");
  const std::vector<size_t> state = {at("x"), at("y"), at("theta"), at("v"), at("phi")};
  const size_t a_cmd = at("a_cmd"), w_cmd = at("omega_cmd"), a = at("a"), w = at("omega");
  std::vector<std::array<size_t, 3>> obstacles;
  for (const scene::ObstacleConfig& o : scene.obstacles) {
    obstacles.push_back({at(ObstacleColumn(o.name, "x")), at(ObstacleColumn(o.name, "y")),
                         at(ObstacleColumn(o.name, "clearance"))});
  }
  std::vector<engine::ControlSample>& samples = run->trajectory;
  size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string_view> cells = Cells(line);
    if (cells.size() != header.size()) {
      throw InputError(file.string() + ": row " + std::to_string(row) + " has " + std::to_string(cells.size()) +
                       " cells, the header " + std::to_string(header.size()));
    }
    if (run->end) {
      throw InputError(file.string() + ": row " + std::to_string(row - 1) +
                       ": empty input cells, which only the last row (the run's end) may have");
    }
    const auto number = [&](size_t i) { return Number(cells[i], header[i], file, row); };
    engine::ControlSample s;
    s.time = number(t);
    for (int i = 0; i < 5; ++i) s.state[i] = number(state[static_cast<size_t>(i)]);
    for (const auto& [x, y, c] : obstacles) {
      s.obstacles.emplace_back(number(x), number(y));
      s.clearances.push_back(number(c));
    }
    if (!samples.empty() && !(s.time > samples.back().time)) {
      throw InputError(file.string() + ": row " + std::to_string(row) + ": t = " + std::string(cells[t]) +
                       " s does not follow the row before");
    }
    if (cells[a_cmd].empty() && cells[w_cmd].empty() && cells[a].empty() && cells[w].empty()) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      s.commanded = s.applied = s.nominal = {nan, nan};
      run->end = std::move(s);
      continue;
    }
    s.commanded = {number(a_cmd), number(w_cmd)};
    s.applied = {number(a), number(w)};
    samples.push_back(std::move(s));
  }
  if (samples.empty()) throw InputError(file.string() + ": no control step's row");
}

// What the figures need of metrics.json: the first contacts and the reach time.
void ReadMetrics(const fs::path& file, const scene::Scene& scene, engine::RunMetrics* m) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadAll(file));
    const nlohmann::json& reach = j.at("reach_time");
    if (!reach.is_null()) {
      const double t = reach.get<double>();
      if (!std::isfinite(t) || t < 0) throw InputError(file.string() + ": reach_time must be a time ≥ 0 s or null");
      m->reach_time = t;
    }
    for (const auto& c : j.at("collisions")) {
      engine::CollisionEvent e;
      e.time = c.at("time").get<double>();
      e.name = c.at("obstacle").get<std::string>();
      const auto found = std::find_if(scene.obstacles.begin(), scene.obstacles.end(),
                                      [&e](const scene::ObstacleConfig& o) { return o.name == e.name; });
      if (found == scene.obstacles.end()) throw InputError(file.string() + ": no obstacle '" + e.name + "' in scene.yaml");
      e.contact.obstacle = static_cast<int>(found - scene.obstacles.begin());
      const auto& p = c.at("point");
      e.contact.point = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
      m->collisions.push_back(e);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a testbed metrics.json (" + e.what() + ")");
  }
  m->collision = !m->collisions.empty();
}

}  // namespace

RunOnDisk ReadRunDirectory(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory (expected a run's output directory)");
  RunOnDisk run;
  run.scene = scene::LoadScene((dir / kSceneFile).string());
  if (!fs::exists(dir / kTrajectoryFile)) {
    throw InputError((dir / kTrajectoryFile).string() + ": missing (the run was made with output.trajectory: false)");
  }
  ReadTrajectory(dir / kTrajectoryFile, run.scene, &run.result);
  ReadMetrics(dir / kMetricsFile, run.scene, &run.result.metrics);
  return run;
}

}  // namespace testbed::outputs
