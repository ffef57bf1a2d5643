#include "sweep/sweep_settings.h"

#include "config/schema.h"

namespace testbed::sweep {

using config::MapSchema;
using config::Tag;

const MapSchema<SweepSettings>& SchemaOf(Tag<SweepSettings>) {
  using S = SweepSettings;
  static const MapSchema<S> schema =
      MapSchema<S>()
          .Field("name", &S::name,
                 {.doc = "1–64 letters, digits, `_`, `-`, `.`; run i's scene is named `<name>-<i>`", .required = true})
          .Field("description", &S::description, {.doc = "free text"})
          .Field("scene", &S::scene, {.doc = "the base scene file, relative to the sweep file's folder", .required = true})
          .Field("seed", &S::seed, {.range = {0}, .doc = "the key of every random draw"})
          .Field("samples", &S::samples,
                 {.range = {1, false, 2147483648.0, false, "2^31"}, .doc = "random scenarios per grid point"})
          .Field("keep", &S::keep,
                 {.doc = "which runs keep `runs/<index>/` (scene.yaml, metrics.json, trajectory.csv): every "
                         "outcome but success, all, or none"});
  return schema;
}

const MapSchema<RejectRules>& SchemaOf(Tag<RejectRules>) {
  using R = RejectRules;
  static const MapSchema<R> schema =
      MapSchema<R>()
          .Field("min_start_goal_distance", &R::min_start_goal_distance,
                 {.unit = "m", .range = {0, false, 1e5, false}, .doc = "between the start and goal positions",
                  .default_doc = "none"})
          .Field("obstacle_start_clearance", &R::obstacle_start_clearance,
                 {.unit = "m", .range = {-1e5, false, 1e5, false},
                  .doc = "planar clearance of the robot at its start to every obstacle at t = 0", .default_doc = "none"})
          .Field("obstacle_goal_clearance", &R::obstacle_goal_clearance,
                 {.unit = "m", .range = {-1e5, false, 1e5, false},
                  .doc = "the same with the robot at the goal, start heading", .default_doc = "none"});
  return schema;
}

const std::vector<std::string>& SweepSectionKeys() {
  static const std::vector<std::string> keys = {"set", "methods", "groups", "grid", "random", "reject"};
  return keys;
}

config::DocTables SweepDocTables() {
  config::DocTables tables;
  SchemaOf(Tag<SweepSettings>{}).Document("sweep", "", &tables);
  SchemaOf(Tag<RejectRules>{}).Document("sweep.reject", "", &tables);
  return tables;
}

}  // namespace testbed::sweep
