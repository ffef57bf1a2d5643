#include "sweep/sweep_definition.h"

#include <cmath>

#include "common/plural.h"
#include "config/key_path.h"
#include "config/overrides.h"
#include "config/scene_error.h"
#include "engine/collision_world.h"
#include "engine/obstacle_motion.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"

namespace testbed::sweep {
namespace {

std::int64_t Product(const std::vector<Axis>& axes) {
  std::int64_t n = 1;
  for (const Axis& a : axes) n *= static_cast<std::int64_t>(a.values.size());
  return n;
}

// Mixed-radix digits of `value`, the first axis outermost.
std::vector<size_t> Digits(const std::vector<Axis>& axes, std::int64_t value) {
  std::vector<size_t> digits(axes.size());
  for (size_t k = axes.size(); k-- > 0;) {
    const auto n = static_cast<std::int64_t>(axes[k].values.size());
    digits[k] = static_cast<size_t>(value % n);
    value /= n;
  }
  return digits;
}

void Set(const Assignment& a, config::Node* root) {
  config::SetNode(a.path, a.value, a.place, root, scene::SceneOverrideSchema());
}

void SetAxis(const Axis& axis, size_t index, config::Node* root) {
  config::SetNode(axis.path, axis.values[index], axis.place, root, scene::SceneOverrideSchema());
}

// The least planar clearance between the robot at `pose` and the obstacles at t = 0.
double ClearanceAt(const scene::Scene& scene, const Eigen::Vector3d& pose) {
  if (scene.obstacles.empty()) return INFINITY;
  engine::CollisionWorld world(scene.robot, scene.obstacles);
  std::vector<Eigen::Vector2d> xy;
  for (const scene::ObstacleConfig& o : scene.obstacles) xy.push_back(engine::ObstaclePosition(o.motion, 0.0));
  world.SetPoses(pose, xy);
  double least = INFINITY;
  for (int i = 0; i < world.obstacle_count(); ++i) least = std::min(least, world.Clearance(i));
  return least;
}

// Why the rules reject the scene, or "" when it passes.
std::string Rejection(const std::optional<RejectRules>& rules, const scene::Scene& scene) {
  if (!rules) return "";
  const Eigen::Vector2d start = scene.start.head<2>(), goal = scene.goal.position;
  const double theta = scene.start[2];
  if (rules->min_start_goal_distance && (goal - start).norm() < *rules->min_start_goal_distance) {
    return "start and goal closer than min_start_goal_distance";
  }
  if (rules->obstacle_start_clearance &&
      ClearanceAt(scene, {start.x(), start.y(), theta}) < *rules->obstacle_start_clearance) {
    return "an obstacle within obstacle_start_clearance of the start";
  }
  if (rules->obstacle_goal_clearance &&
      ClearanceAt(scene, {goal.x(), goal.y(), theta}) < *rules->obstacle_goal_clearance) {
    return "an obstacle within obstacle_goal_clearance of the goal";
  }
  return "";
}

}  // namespace

std::int64_t SweepDefinition::GridPoints() const { return Product(grid); }
std::int64_t SweepDefinition::GroupCombos() const { return Product(groups); }
std::int64_t SweepDefinition::RunCount() const {
  return GridPoints() * samples * GroupCombos() * static_cast<std::int64_t>(methods.size());
}

void ListColumns(SweepDefinition* sweep) {
  std::vector<std::string>& c = sweep->columns;
  c = {"method"};
  for (const Axis& g : sweep->groups) c.push_back(g.key);
  for (const Axis& g : sweep->grid) c.push_back(g.key);
  if (sweep->sampled()) c.push_back("sample");
  for (const RandomKey& r : sweep->random) {
    for (std::string& column : r.value.Columns(r.key)) c.push_back(std::move(column));
  }
  sweep->column_index.clear();
  for (size_t k = 0; k < c.size(); ++k) sweep->column_index.emplace(c[k], k);
}

RunCoordinates CoordinatesOf(const SweepDefinition& sweep, std::int64_t run) {
  RunCoordinates at;
  const auto methods = static_cast<std::int64_t>(sweep.methods.size());
  at.method = static_cast<size_t>(run % methods);
  run /= methods;
  at.group = run % sweep.GroupCombos();
  run /= sweep.GroupCombos();
  at.sample = run % sweep.samples;
  at.grid_point = run / sweep.samples;
  at.group_index = Digits(sweep.groups, at.group);
  at.grid_index = Digits(sweep.grid, at.grid_point);
  return at;
}

std::vector<std::string> FixedCells(const SweepDefinition& sweep, std::int64_t run) {
  const RunCoordinates at = CoordinatesOf(sweep, run);
  std::vector<std::string> cells(sweep.columns.size());
  size_t c = 0;
  cells[c++] = sweep.methods[at.method].name;
  for (size_t k = 0; k < sweep.groups.size(); ++k) cells[c++] = sweep.groups[k].texts[at.group_index[k]];
  for (size_t k = 0; k < sweep.grid.size(); ++k) cells[c++] = sweep.grid[k].texts[at.grid_index[k]];
  if (sweep.sampled()) cells[c++] = std::to_string(at.sample);
  return cells;
}

long RunSeed(std::uint64_t sweep_seed, std::int64_t sample) {
  // A stream of its own: the random keys' streams are (attempt << 32 | sample), attempt small.
  constexpr std::uint64_t kSeedStream = std::uint64_t{0xFFFFFFFF} << 32;
  math::CounterRng rng(sweep_seed, kSeedStream | static_cast<std::uint32_t>(sample));
  return static_cast<long>(rng.Next() >> 1);  // 63 bits: a non-negative scene seed
}

namespace {

// "run 7 (method ppf, grid point 3: controller.alpha=[0.5, 0.5, 0.5], sample 1)"
std::string Describe(const SweepDefinition& s, std::int64_t run) {
  const RunCoordinates at = CoordinatesOf(s, run);
  std::string text = "run " + std::to_string(run) + " (method " + s.methods[at.method].name;
  for (size_t k = 0; k < s.groups.size(); ++k) text += ", " + s.groups[k].key + "=" + s.groups[k].texts[at.group_index[k]];
  if (!s.grid.empty()) {
    text += ", grid point " + std::to_string(at.grid_point) + ":";
    for (size_t k = 0; k < s.grid.size(); ++k) text += " " + s.grid[k].key + "=" + s.grid[k].texts[at.grid_index[k]];
  }
  if (s.sampled()) text += ", sample " + std::to_string(at.sample);
  return text + ")";
}

// The sweep entry to blame for an invalid run: the one varying the key the scene error
// names (compared as parsed paths), else the base scene entry.
std::pair<config::Source, std::string> Culprit(const SweepDefinition& s, std::int64_t run, const std::string& key) {
  std::string error;
  const config::KeyPath path = config::ParseKeyPath(key, 1, &error);
  const RunCoordinates at = CoordinatesOf(s, run);
  const auto overlaps = [&path](const config::KeyPath& other) { return !path.empty() && config::PathsOverlap(path, other); };
  for (size_t k = 0; k < s.grid.size(); ++k) {
    if (overlaps(s.grid[k].path)) return {s.grid[k].values[at.grid_index[k]].source, "grid." + s.grid[k].key};
  }
  for (size_t k = 0; k < s.groups.size(); ++k) {
    if (overlaps(s.groups[k].path)) return {s.groups[k].values[at.group_index[k]].source, "groups." + s.groups[k].key};
  }
  for (const RandomKey& r : s.random) {
    if (overlaps(r.path)) return {r.place, "random." + r.key};
  }
  const Method& m = s.methods[at.method];
  for (const Assignment& a : m.sets) {
    if (overlaps(a.path)) return {a.place, "methods." + m.name + "." + a.key};
  }
  for (const Assignment& a : s.fixed) {
    if (overlaps(a.path)) return {a.place, "set." + a.key};
  }
  return {s.base_document.source, "scene"};
}

// Run i's scene; with `pin`, random key `pin_key`'s distribution held at a point of its
// support and no rejection rules (a check of the support, not a draw).
MaterializedRun Build(const SweepDefinition& sweep, std::int64_t run, size_t pin_key, const RandomValue::Pin* pin) {
  const RunCoordinates at = CoordinatesOf(sweep, run);
  config::Node fixed = sweep.base_document;
  for (const Assignment& a : sweep.methods[at.method].sets) Set(a, &fixed);
  for (size_t k = 0; k < sweep.groups.size(); ++k) SetAxis(sweep.groups[k], at.group_index[k], &fixed);
  for (size_t k = 0; k < sweep.grid.size(); ++k) SetAxis(sweep.grid[k], at.grid_index[k], &fixed);
  const std::string name = sweep.name + "-" + std::to_string(run);
  config::SetNode({config::KeySegment{"name"}}, config::Node::Scalar(name, true, {}), {}, &fixed,
                  scene::SceneOverrideSchema());

  const std::vector<std::string> base_cells = FixedCells(sweep, run);

  std::string last_reason;
  int attempts = 0;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    config::Node root = sweep.random.empty() ? std::move(fixed) : fixed;
    std::vector<std::string> cells = base_cells;
    math::CounterRng rng(sweep.seed, (static_cast<std::uint64_t>(attempt) << 32) | static_cast<std::uint64_t>(at.sample));
    const CellSink sink = [&sweep, &cells](const std::string& column, std::string text) {
      cells[sweep.column_index.at(column)] = std::move(text);
    };
    for (size_t k = 0; k < sweep.random.size(); ++k) {
      const RandomKey& r = sweep.random[k];
      const RandomValue::Pin* held = k == pin_key ? pin : nullptr;
      config::SetNode(r.path, r.value.Draw(&rng, r.key, sink, held), r.place, &root, scene::SceneOverrideSchema());
    }
    scene::ValidScene scene = scene::SceneFromDocument(root, sweep.base_scene);
    if (scene::HasSensing(scene->sensing)) scene.SetSeed(RunSeed(sweep.seed, at.sample));
    attempts = attempt + 1;
    last_reason = pin ? "" : Rejection(sweep.reject, scene);
    if (last_reason.empty()) return {std::move(scene), std::move(cells), attempts};
    if (sweep.random.empty()) break;  // nothing to redraw
  }
  throw RejectedDraws("the rejection rules refused " + common::Counted(attempts, "draw") + " of run " +
                      std::to_string(run) + " (the last: " + last_reason + ")");
}

// Build, with an invalid scene blamed on the sweep entry that made it (the held
// distribution, when one is held).
MaterializedRun Placed(const SweepDefinition& sweep, std::int64_t run, size_t pin_key, const RandomValue::Pin* pin,
                       const std::string& what) {
  // Described only on failure: every run of a sweep comes through here.
  const auto described = [&](const char* why) { return Describe(sweep, run) + what + " is not a valid scene: " + why; };
  try {
    return Build(sweep, run, pin_key, pin);
  } catch (const config::SceneError& e) {
    const auto [place, key] = pin ? sweep.random[pin_key].value.PinPlace(pin->distribution) : Culprit(sweep, run, e.key());
    throw config::SceneError(place, key, described(e.what()));
  } catch (const std::invalid_argument& e) {
    throw config::SceneError(sweep.base_document.source, "scene", described(e.what()));
  }
}

}  // namespace

MaterializedRun Materialize(const SweepDefinition& sweep, std::int64_t run) { return Placed(sweep, run, 0, nullptr, ""); }

MaterializedRun CheckSupport(const SweepDefinition& sweep, size_t key, const RandomValue::Pin& pin) {
  return Placed(sweep, 0, key, &pin, " with this distribution at " + sweep.random[key].value.PinText(pin));
}

std::string ExportRun(const SweepDefinition& sweep, std::int64_t run) {
  const MaterializedRun r = Materialize(sweep, run);
  return "# Run " + std::to_string(run) + " of sweep " + sweep.file + " (testbed sweep export); scene_hash " +
         scene::SceneHash(r.scene) + "\n" + scene::CanonicalSceneYaml(r.scene);
}

}  // namespace testbed::sweep
