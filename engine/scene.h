// A scene: everything one run needs (timing, plant, robot, start, goal, obstacles and
// their motions, controller, outputs, expectations). Plain configuration with the
// spec's defaults; scene_loader.h fills it from YAML and validates it once.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/controller.h"

namespace testbed::engine {

enum class PlantType { kKinematic, kDynamic };
std::string_view ToString(PlantType type);

struct RobotConfig {
  double wheelbase = 0.5;        // L, rear to front axle (m)
  double track = 0.4;            // distance between left and right wheels (m)
  double wheel_radius = 0.08;    // (m)
  double wheel_width = 0.05;     // (m)
  double body_length = 0.7;      // body box along the heading (m)
  double body_width = 0.45;      // (m)
  double body_height = 0.2;      // (m)
  double body_rear_overhang = 0.1;  // rear face of the body behind the rear axle (m)
  double mass = 20.0;            // (kg)
  double max_steer = 0.6;        // φ_max, joint limit |φ| ≤ φ_max (rad)
  double max_speed = 3.0;        // |v| limit for `admissible` (m/s)
  double max_accel = 5.0;        // |a| limit for `admissible` and saturation (m/s²)
  double max_steer_rate = 5.0;   // |ω| limit for `admissible` and saturation (rad/s)
  bool saturate_inputs = false;  // clamp (a, ω) to the limits above before the plant
  // Meshes for rendering instead of the project's (in metres, origin at the body's centre,
  // x forward, z up; the wheel's axle along y); "" = the project's, scaled to the body.
  std::string chassis_mesh;
  std::string wheel_mesh;
};

// Which wheels the dynamic plant drives.
enum class DriveType { kRear, kFront, kAll };
std::string_view ToString(DriveType type);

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

struct GoalConfig {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // (x_d, y_d) (m)
  double tolerance = 0.1;                              // reach_tolerance (m)
};

enum class ShapeType { kCylinder, kBox, kSphere };

struct ShapeConfig {
  ShapeType type = ShapeType::kCylinder;
  double radius = 0.25;   // cylinder / sphere radius (m)
  double height = 1.0;    // cylinder height (m)
  Eigen::Vector3d size = {0.5, 0.5, 1.0};  // box full extents x, y, z (m)
  double yaw = 0.0;       // box orientation about z (rad)
  std::string mesh;       // rendering only: mesh file in metres about the centre ("" = the project's)
};

// Height of the obstacle's top above the ground (m): every shape stands on z = 0.
double TopHeight(const ShapeConfig& shape);

enum class MotionType { kFixed, kConstantVelocity, kConstantAcceleration, kCircular, kWaypoints };
std::string_view ToString(MotionType type);

struct MotionConfig {
  MotionType type = MotionType::kFixed;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();         // position at t = 0 (m)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      // initial velocity (m/s)
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // constant acceleration (m/s²)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();        // circular: centre (m)
  double angular_rate = 0.0;           // circular: ω0 at t = 0, counter-clockwise (rad/s)
  double angular_acceleration = 0.0;   // circular: dω/dt (rad/s²)
  std::vector<Eigen::Vector2d> waypoints;  // waypoints: path after `start` (m)
  double speed = 0.0;                  // waypoints: constant path speed (m/s)
  bool loop = false;                   // waypoints: return to start and repeat
};

struct ObstacleConfig {
  std::string name;     // unique within the scene
  ShapeConfig shape;
  MotionConfig motion;
  // 0: immovable, follows its motion on both plants. > 0 (kg): on the dynamic plant a free
  // rigid body (upright: it slides, never turns) that starts on its motion at t = 0, with
  // that motion's velocity, and is then moved only by contacts, friction and gravity; the
  // kinematic plant cannot push anything, so there it follows its motion as before.
  double mass = 0.0;
};

// Which rendered frames `run` keeps as PNG files.
enum class FrameOutput { kNone, kAll, kEvery, kLast };
std::string_view ToString(FrameOutput frames);

// Camera of the rendered frames.
enum class CameraMode { kTopDown, kChase, kPerspective };
std::string_view ToString(CameraMode camera);

// Rendering of a run (render/): frames at t = k / fps, k = 0 … ⌊simulated time · fps⌋.
struct RenderOutputConfig {
  bool enabled = false;  // render at all (`run --render` turns it on)
  int width = 1280;      // pixels
  int height = 720;      // pixels
  double fps = 30.0;     // frames per simulated second (1/s)
  FrameOutput frames = FrameOutput::kLast;  // PNG frames kept in frames/
  int every = 10;        // with frames: every, keep every n-th frame
  bool video = true;     // video.mp4 (H.264, yuv420p, fps) through ffmpeg
  CameraMode camera = CameraMode::kTopDown;
  bool overlay = true;   // time, v, a, ω printed in the top-left corner
  // kPerspective only: eye and target (m); unset = from the run's extent.
  std::optional<Eigen::Vector3d> eye, target;
};

struct OutputConfig {
  bool trajectory = true;  // write trajectory.csv
  bool plots = true;       // `run` / `compare` draw plots/ with gnuplot
  RenderOutputConfig render;
};

// Optional assertions checked by `check` (absent = not asserted).
struct ExpectConfig {
  std::optional<bool> collision;             // collision happened / did not
  std::optional<double> reach_within;        // reach_time ≤ this (s)
  std::optional<double> min_clearance_above; // min_clearance ≥ this (m)
  std::optional<double> final_error_below;   // final_error ≤ this (m)
  std::optional<long> max_riccati_failures;  // riccati_failures ≤ this
  std::optional<bool> admissible;            // admissible equals this
  bool empty() const {
    return !collision && !reach_within && !min_clearance_above && !final_error_below &&
           !max_riccati_failures && !admissible;
  }
};

struct Scene {
  std::string name = "unnamed";
  std::string description;
  std::string source_path;          // file the scene came from ("" if built in code)
  std::string source_hash;          // FNV-1a 64 of the file bytes, hex ("" if none)
  double duration = 10.0;           // simulated time (s)
  double dt = 0.001;                // physics step (s)
  double control_period = 0.01;     // controller period, a multiple of dt (s)
  bool stop_on_collision = false;   // end the run at the first contact
  PlantType plant = PlantType::kKinematic;
  RobotConfig robot;
  DynamicsConfig dynamics;          // used by plant: dynamic
  controllers::StateVector start = controllers::StateVector::Zero();  // s at t = 0
  GoalConfig goal;
  std::vector<ObstacleConfig> obstacles;
  controllers::ControllerConfig controller;
  OutputConfig output;
  ExpectConfig expect;
};

}  // namespace testbed::engine
