// The fixed keys of a sweep file (its name, base scene, seed, samples, what to keep) and
// its rejection rules, each declared once (key, unit, default, bound) in a MapSchema: the
// loader reads them through config::ReadMap and MapSchema::Check, and the tables of
// docs/sweep-format.md are generated from them (`testbed sweep schema`). The sections of
// scene keys (set, methods, groups, grid, random) are read by sweep_loader.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/doc_table.h"
#include "config/enum_names.h"
#include "config/schema_fwd.h"

namespace testbed::sweep {

// Which runs keep their own metrics.json, trajectory.csv and scene.yaml.
enum class Keep { kFailures, kAll, kNone };
inline constexpr config::EnumNames<Keep, 3> kKeepNames{
    "keep", {{{Keep::kFailures, "failures"}, {Keep::kAll, "all"}, {Keep::kNone, "none"}}}};
constexpr const auto& NamesOf(config::Tag<Keep>) { return kKeepNames; }

struct SweepSettings {
  std::string name;          // names its runs <name>-<i>
  std::string description;
  std::string scene;         // the base scene file, as written (relative: to the sweep file's folder)
  long seed = 0;             // the key of every random draw
  long samples = 1;          // random scenarios per grid point
  Keep keep = Keep::kFailures;
};

// Rules a random draw must pass, else it is redrawn (at most kMaxAttempts times).
struct RejectRules {
  std::optional<double> min_start_goal_distance;   // m, between the start and goal positions
  std::optional<double> obstacle_start_clearance;  // m, robot at the start to each obstacle at t = 0
  std::optional<double> obstacle_goal_clearance;   // m, robot at the goal (start heading) to each obstacle at t = 0
};
inline constexpr int kMaxAttempts = 1000;

const config::MapSchema<SweepSettings>& SchemaOf(config::Tag<SweepSettings>);
const config::MapSchema<RejectRules>& SchemaOf(config::Tag<RejectRules>);

// The keys of the sections the loader reads by hand, in the docs' order.
const std::vector<std::string>& SweepSectionKeys();

// The tables of docs/sweep-format.md: the top level's fixed keys and `reject`.
config::DocTables SweepDocTables();

}  // namespace testbed::sweep
