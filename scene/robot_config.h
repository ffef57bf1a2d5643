// The robot of a scene as plain configuration: the bicycle's geometry and limits, the body
// box that collides, the rendering meshes, and the physics of the dynamic plant. Defaults
// are the spec's; the rules are ValidateRobot and ValidateDynamics (scene_validation.h).
// Units, bounds and meanings of the fields: the schema (scene/scene_schema.cpp), printed by
// `testbed schema` and in docs/scene-format.md.
#pragma once

#include <string>
#include <string_view>

#include "config/enum_names.h"
#include "controllers/input_limits.h"
#include "controllers/robot_geometry.h"

namespace testbed::scene {

// The body box used for collisions and clearance, placed on the rear axle.
struct BodyConfig {
  double length = 0.7;
  double width = 0.45;
  double height = 0.2;
  double rear_overhang = 0.1;
};

struct RobotConfig {
  double wheelbase = 0.5;
  double track = 0.4;
  double wheel_radius = 0.08;
  double wheel_width = 0.05;
  double mass = 20.0;
  double max_steer = 0.6;
  double max_speed = 3.0;
  double max_accel = 5.0;
  double max_steer_rate = 5.0;
  bool saturate_inputs = false;
  BodyConfig body;
  std::string chassis_mesh;
  std::string wheel_mesh;
};

// The robot's geometry as the plants, the collision world, the renderer and the
// controllers' observation use it.
controllers::RobotGeometry GeometryOf(const RobotConfig& robot);
// The robot's limits as a safety filter enforces them.
controllers::InputLimits InputLimitsOf(const RobotConfig& robot);

// Which wheels the dynamic plant drives.
enum class DriveType { kRear, kFront, kAll };
inline constexpr config::EnumNames<DriveType, 3> kDriveTypeNames{
    "drive", {{{DriveType::kRear, "rear"}, {DriveType::kFront, "front"}, {DriveType::kAll, "all"}}}};
constexpr const auto& NamesOf(config::Tag<DriveType>) { return kDriveTypeNames; }
inline std::string_view ToString(DriveType d) { return kDriveTypeNames.Name(d); }

// Physics of the dynamic plant (plant: dynamic; ignored by the kinematic plant). The robot
// is RobotConfig's chassis box plus four wheel bodies; see engine/dynamic_plant.h.
struct DynamicsConfig {
  double gravity = 9.81;
  double wheel_mass = 0.5;
  double ground_friction = 1.0;
  double wheel_friction = 1.0;
  DriveType drive = DriveType::kRear;
  double max_wheel_torque = 5.0;
  double speed_gain = 10.0;
  double steer_rate = 10.0;
  double steer_torque = 20.0;
  int solver_iterations = 10;
};

}  // namespace testbed::scene
