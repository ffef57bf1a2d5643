// The robot of a scene as plain configuration: the bicycle's geometry and limits, the body
// box that collides, the rendering meshes, and the physics of the dynamic plant. Defaults
// are the spec's; the rules are ValidateRobot and ValidateDynamics (scene_validation.h).
#pragma once

#include <string>
#include <string_view>

#include "config/enum_names.h"
#include "controllers/input_limits.h"
#include "controllers/robot_geometry.h"

namespace testbed::scene {

// The body box used for collisions and clearance, placed on the rear axle.
struct BodyConfig {
  double length = 0.7;         // along the heading (m)
  double width = 0.45;         // m
  double height = 0.2;         // m
  double rear_overhang = 0.1;  // rear face behind the rear axle (m)
};

struct RobotConfig {
  double wheelbase = 0.5;        // L, rear to front axle (m)
  double track = 0.4;            // distance between left and right wheels (m)
  double wheel_radius = 0.08;    // (m)
  double wheel_width = 0.05;     // (m)
  double mass = 20.0;            // (kg)
  double max_steer = 0.6;        // φ_max, joint limit |φ| ≤ φ_max (rad)
  double max_speed = 3.0;        // |v| limit for `admissible` (m/s)
  double max_accel = 5.0;        // |a| limit for `admissible` and saturation (m/s²)
  double max_steer_rate = 5.0;   // |ω| limit for `admissible` and saturation (rad/s)
  bool saturate_inputs = false;  // clamp (a, ω) to the limits above before the plant
  BodyConfig body;
  // Meshes for rendering instead of the project's (in metres, origin at the body's centre,
  // x forward, z up; the wheel's axle along y); "" = the project's, scaled to the body.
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
  double gravity = 9.81;           // downward acceleration (m/s²)
  double wheel_mass = 0.5;         // each wheel (kg); the chassis gets mass − 4·wheel_mass
  double ground_friction = 1.0;    // Coulomb coefficient of the ground (dimensionless)
  double wheel_friction = 1.0;     // of the tyres; a contact uses the product of the two
  DriveType drive = DriveType::kRear;
  double max_wheel_torque = 5.0;   // drive torque limit per driven wheel (N·m)
  double speed_gain = 10.0;        // k_v: wheel force per speed error, per unit mass (1/s)
  double steer_rate = 10.0;        // steering servo speed limit (rad/s)
  double steer_torque = 20.0;      // steering servo torque limit (N·m)
  int solver_iterations = 10;      // Bullet's constraint solver iterations per step
};

}  // namespace testbed::scene
