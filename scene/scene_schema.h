// The YAML form of a scene, declared once per struct (config/schema.h): keys, members,
// units, bounds, which variant uses which key, and a line of documentation each. The
// loader, the canonical scene (scene_hash), `--set`/`--unset`, the bound checks of the
// validation functions and the docs check all read these declarations.
#pragma once

#include "config/schema.h"
#include "scene/scene.h"

namespace testbed::scene {

// The key of the scene's output block: what a run writes (files, plots, rendering), not
// what it simulates; scene_hash leaves it out.
inline constexpr std::string_view kOutputKey = "output";

const config::MapSchema<Scene>& SchemaOf(config::Tag<Scene>);
const config::MapSchema<RobotConfig>& SchemaOf(config::Tag<RobotConfig>);
const config::MapSchema<BodyConfig>& SchemaOf(config::Tag<BodyConfig>);
const config::MapSchema<DynamicsConfig>& SchemaOf(config::Tag<DynamicsConfig>);
const config::MapSchema<GoalConfig>& SchemaOf(config::Tag<GoalConfig>);
const config::MapSchema<ShapeConfig>& SchemaOf(config::Tag<ShapeConfig>);
const config::MapSchema<ObstacleConfig>& SchemaOf(config::Tag<ObstacleConfig>);
const config::MapSchema<MotionConfig>& SchemaOf(config::Tag<MotionConfig>);
const config::MapSchema<FixedMotion>& SchemaOf(config::Tag<FixedMotion>);
const config::MapSchema<ConstantVelocityMotion>& SchemaOf(config::Tag<ConstantVelocityMotion>);
const config::MapSchema<ConstantAccelerationMotion>& SchemaOf(config::Tag<ConstantAccelerationMotion>);
const config::MapSchema<CircularMotion>& SchemaOf(config::Tag<CircularMotion>);
const config::MapSchema<WaypointsMotion>& SchemaOf(config::Tag<WaypointsMotion>);
const config::MapSchema<TimedWaypointsMotion>& SchemaOf(config::Tag<TimedWaypointsMotion>);
const config::MapSchema<OutputConfig>& SchemaOf(config::Tag<OutputConfig>);
const config::MapSchema<ExpectConfig>& SchemaOf(config::Tag<ExpectConfig>);

// The scene's start state as the map {x, y, theta, v, phi}.
const config::MapSchema<controllers::StateVector>& StartSchema();

}  // namespace testbed::scene
