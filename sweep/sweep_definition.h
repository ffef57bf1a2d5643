// A sweep (format: docs/sweep-format.md): a base scene and what varies over its runs —
// grids of values, random samples, categorical groups and named method bundles. The
// constant model of a study; run i's scene is a pure function of it and i (Materialize),
// whatever thread or shard runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "controllers/controller.h"
#include "config/key_path.h"
#include "config/node.h"
#include "scene/valid_scene.h"
#include "sweep/random_value.h"
#include "sweep/sweep_settings.h"

namespace testbed::sweep {

// One scene key the sweep sets: a fixed change, part of a method, a grid or group value.
struct Assignment {
  std::string key;          // "controller.apf.w"
  config::KeyPath path;     // the same, parsed
  config::Source place;     // where the sweep file names the key
  config::Node value;       // the value set (a scalar or a whole subtree)
};

// A grid key or a categorical group: a key and the values it takes, in order.
struct Axis {
  std::string key;
  config::KeyPath path;
  config::Source place;
  std::vector<config::Node> values;
  std::vector<std::string> texts;  // each value as its results cell writes it
};

struct Method {
  std::string name;
  config::Source place;
  std::vector<Assignment> sets;  // the subtrees it replaces, in the file's order
  // The nominal law of its runs, given by the caller (a Python method: sets is empty);
  // null: the law its scene names.
  std::shared_ptr<const controllers::Controller> law;
};

struct RandomKey {
  std::string key;
  config::KeyPath path;
  config::Source place;
  RandomValue value;
};

struct SweepDefinition {
  std::string name;
  std::string description;
  std::string file;          // the sweep file as given
  std::string base_scene;    // the base scene's path (relative ones resolved from the sweep file's folder)
  std::string sweep_hash;    // FNV-1a 64 of the sweep file's bytes (16 hex digits)
  std::string base_hash;     // FNV-1a 64 of the base scene's bytes
  std::uint64_t seed = 0;
  std::vector<Assignment> fixed;   // `set`, applied to the base scene first
  std::vector<Method> methods;     // at least one ("base" when the file names none)
  std::vector<Axis> groups;
  std::vector<Axis> grid;
  std::int64_t samples = 1;
  std::vector<RandomKey> random;
  std::optional<RejectRules> reject;  // none: every draw is kept
  config::Source reject_place;
  Keep keep = Keep::kFailures;
  config::Node base_document;      // the base scene's tree with `set` applied

  // The results columns that say what a run varied: method, each group key, each grid
  // key, sample (with `samples` or `random`), then every random column (ListColumns).
  std::vector<std::string> columns;
  std::unordered_map<std::string, size_t> column_index;
  // The run values of the laws of the runs loading checks (each method, group and grid
  // value, distribution end), their union in that order: results.csv's law columns.
  // Filled when the sweep is loaded with its laws (sweep_loader.h), as are the two below.
  std::vector<std::string> law_columns;
  // The laws built then, held so that a plug-in's library stays loaded for the sweep's
  // life (not opened and closed run by run, whatever the thread count), and each
  // plug-in library's SHA-256 then, by path: a run whose library has changed since fails.
  std::vector<std::shared_ptr<const controllers::Controller>> loaded_laws;
  std::map<std::string, std::string> library_sha256;

  std::int64_t RunCount() const;
  std::int64_t GridPoints() const;   // product of the grid's lengths (1 without a grid)
  std::int64_t GroupCombos() const;  // product of the groups' lengths
  bool sampled() const { return samples > 1 || !random.empty(); }
};

// Fills sweep->columns and column_index from its methods, groups, grid and random keys.
void ListColumns(SweepDefinition* sweep);

// Where run i sits: i = ((grid_point · samples + sample) · group_combos + group) · methods + method,
// the first grid key and the first group key outermost.
struct RunCoordinates {
  std::int64_t grid_point = 0;
  std::vector<size_t> grid_index;   // per grid axis
  std::int64_t sample = 0;
  std::int64_t group = 0;
  std::vector<size_t> group_index;  // per group axis
  size_t method = 0;
};
RunCoordinates CoordinatesOf(const SweepDefinition& sweep, std::int64_t run);

// The scene seed of every run of `sample` whose scene has a sensing block: a pure function
// of (sweep seed, sample), so the methods, groups and grid points of one sample see the
// same noise (common random numbers), and runs without sensing keep their scenes as they were.
long RunSeed(std::uint64_t sweep_seed, std::int64_t sample);

// Run i's scene and its cells of `columns`.
struct MaterializedRun {
  scene::ValidScene scene;
  std::vector<std::string> cells;
  int attempts = 1;  // draws made until the rejection rules passed
};

// Run i's cells of `columns` that need no draw (method, groups, grid, sample); the
// random columns are empty.
std::vector<std::string> FixedCells(const SweepDefinition& sweep, std::int64_t run);

// Applies, in this order, the method's subtrees, the group values, the grid values and
// the random draws of the run's sample (stream (seed, sample), redrawn on rejection) to
// the base scene, names it "<sweep name>-<i>" and validates it. Throws config::SceneError
// when the scene is invalid, placed at the sweep entry that varies the key at fault
// ("run 7 (method ppf, ...) is not a valid scene: ..."), and RejectedDraws when every
// attempt was rejected.
MaterializedRun Materialize(const SweepDefinition& sweep, std::int64_t run);

// Run 0's scene with distribution `pin` of random key `key` held at a point of its
// support (RandomValue::Pin) and the rejection rules left out: the loader's check that
// every value a distribution can give makes a valid scene. Throws config::SceneError
// placed at the distribution. Returns that run.
MaterializedRun CheckSupport(const SweepDefinition& sweep, size_t key, const RandomValue::Pin& pin);

// The canonical YAML of run i's scene, with a comment naming the sweep and the run.
std::string ExportRun(const SweepDefinition& sweep, std::int64_t run);

class RejectedDraws : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace testbed::sweep
