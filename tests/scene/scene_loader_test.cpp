// Tests of the YAML scene loader: a full scene lands field by field in the struct,
// omitted keys take the documented defaults, every bad input is reported at its exact
// line, column and key, and every scene file shipped under scenes/ loads.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include "tests/test_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "scene/canonical_scene.h"
#include "scene/scene_limits.h"

namespace testbed::scene {
namespace {

using controllers::Mohammadi2016Cost;

// The smallest valid scene; bad-input cases append to it, so their lines start at 4.
constexpr const char* kHead =
    "name: t\n"
    "start: {x: 0, y: 0}\n"
    "goal: {x: 1, y: 1}\n";

std::string H(const std::string& tail) { return std::string(kHead) + tail; }

constexpr const char* kFullScene = R"(name: full_scene-1.0
description: "every key set"
duration: 12.5
dt: 0.002
control_period: 0.02
stop_on_collision: true
plant: dynamic
robot:
  wheelbase: 0.6
  track: 0.45
  wheel_radius: 0.09
  wheel_width: 0.06
  mass: 25
  max_steer: 0.5
  max_speed: 2.5
  max_accel: 4
  max_steer_rate: 3
  saturate_inputs: true
  body: {length: 0.8, width: 0.5, height: 0.25, rear_overhang: 0.15}
start: {x: -3, y: 3, theta: 0.2, v: 0.1, phi: -0.4}
goal: {x: 3, y: 1, tolerance: 0.05}
obstacles:
  - name: still
    shape: {type: box, size: [0.4, 0.6, 0.8], yaw: 0.3}
    motion: {type: fixed, start: [4.5, 5]}
  - shape: {type: sphere, radius: 0.3}
    motion: {type: constant_velocity, start: [0, 2], velocity: [-0.2, -0.2]}
  - shape: {type: cylinder, radius: 0.2, height: 1.5}
    motion:
      type: constant_acceleration
      start: [-1, 1]
      velocity: [0.1, 0.1]
      acceleration: [0.3, -0.2]
  - name: spinner
    motion: {type: circular, start: [-3, 2], centre: [-3, 1], angular_rate: 2,
             angular_acceleration: 0.1}
  - name: patrol
    motion:
      type: waypoints
      start: [0, 0]
      waypoints: [[1, 0], [1, 1]]
      speed: 0.5
      loop: true
  - name: recorded
    mass: 0
    motion: {type: waypoints_timed, waypoints: [[0, 2, 2], [1.5, 2.5, 2], [4, 2.5, 3]]}
controller:
  type: sdre
  cost: rostami2018
  Q: [40, 41, 2, 3, 20]
  R: [10, 6]
  alpha: [0.2, 0.8, 0.4]
  epsilon: 0.002
  v_floor: 0.02
  apf: {m: 6, z: 3, offset: 0.2}
  riccati: {residual_tolerance: 1e-8, stability_margin: 1e-7, max_newton_iterations: 20,
            max_sign_iterations: 80}
output:
  trajectory: false
expect:
  collision: false
  reach_within: 6.0
  min_clearance_above: -0.05
  final_error_below: 0.2
  max_riccati_failures: 3
  admissible: true
)";

TEST(SceneLoader, FullSceneLandsInEveryField) {
  const Scene s = LoadSceneFromString(kFullScene, "full.yaml");
  EXPECT_EQ(s.name, "full_scene-1.0");
  EXPECT_EQ(s.description, "every key set");
  EXPECT_EQ(s.source_path, "full.yaml");
  EXPECT_DOUBLE_EQ(s.duration, 12.5);
  EXPECT_DOUBLE_EQ(s.dt, 0.002);
  EXPECT_DOUBLE_EQ(s.control_period, 0.02);
  EXPECT_TRUE(s.stop_on_collision);
  EXPECT_EQ(s.plant, PlantType::kDynamic);

  const RobotConfig& r = s.robot;
  EXPECT_DOUBLE_EQ(r.wheelbase, 0.6);
  EXPECT_DOUBLE_EQ(r.track, 0.45);
  EXPECT_DOUBLE_EQ(r.wheel_radius, 0.09);
  EXPECT_DOUBLE_EQ(r.wheel_width, 0.06);
  EXPECT_DOUBLE_EQ(r.mass, 25);
  EXPECT_DOUBLE_EQ(r.max_steer, 0.5);
  EXPECT_DOUBLE_EQ(r.max_speed, 2.5);
  EXPECT_DOUBLE_EQ(r.max_accel, 4);
  EXPECT_DOUBLE_EQ(r.max_steer_rate, 3);
  EXPECT_TRUE(r.saturate_inputs);
  EXPECT_DOUBLE_EQ(r.body.length, 0.8);
  EXPECT_DOUBLE_EQ(r.body.width, 0.5);
  EXPECT_DOUBLE_EQ(r.body.height, 0.25);
  EXPECT_DOUBLE_EQ(r.body.rear_overhang, 0.15);

  controllers::StateVector start;
  start << -3, 3, 0.2, 0.1, -0.4;
  EXPECT_EQ(s.start, start);
  EXPECT_EQ(s.goal.position, Eigen::Vector2d(3, 1));
  EXPECT_DOUBLE_EQ(s.goal.tolerance, 0.05);

  ASSERT_EQ(s.obstacles.size(), 6u);
  const ObstacleConfig& still = s.obstacles[0];
  EXPECT_EQ(still.name, "still");
  EXPECT_EQ(still.shape.type, ShapeType::kBox);
  EXPECT_EQ(still.shape.size, Eigen::Vector3d(0.4, 0.6, 0.8));
  EXPECT_DOUBLE_EQ(still.shape.yaw, 0.3);
  ASSERT_TRUE(std::holds_alternative<FixedMotion>(still.motion));
  EXPECT_EQ(std::get<FixedMotion>(still.motion).start, Eigen::Vector2d(4.5, 5));

  const ObstacleConfig& sphere = s.obstacles[1];
  EXPECT_EQ(sphere.name, "obstacle2");  // default names count from 1 by position
  EXPECT_EQ(sphere.shape.type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(sphere.shape.radius, 0.3);
  const auto& cv = std::get<ConstantVelocityMotion>(sphere.motion);
  EXPECT_EQ(cv.start, Eigen::Vector2d(0, 2));
  EXPECT_EQ(cv.velocity, Eigen::Vector2d(-0.2, -0.2));

  const ObstacleConfig& accel = s.obstacles[2];
  EXPECT_EQ(accel.name, "obstacle3");
  EXPECT_EQ(accel.shape.type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(accel.shape.radius, 0.2);
  EXPECT_DOUBLE_EQ(accel.shape.height, 1.5);
  const auto& ca = std::get<ConstantAccelerationMotion>(accel.motion);
  EXPECT_EQ(ca.start, Eigen::Vector2d(-1, 1));
  EXPECT_EQ(ca.velocity, Eigen::Vector2d(0.1, 0.1));
  EXPECT_EQ(ca.acceleration, Eigen::Vector2d(0.3, -0.2));

  const ObstacleConfig& spinner = s.obstacles[3];
  EXPECT_EQ(spinner.name, "spinner");
  const auto& circle = std::get<CircularMotion>(spinner.motion);
  EXPECT_EQ(circle.start, Eigen::Vector2d(-3, 2));
  EXPECT_EQ(circle.centre, Eigen::Vector2d(-3, 1));
  EXPECT_DOUBLE_EQ(circle.angular_rate, 2);
  EXPECT_DOUBLE_EQ(circle.angular_acceleration, 0.1);

  const auto& patrol = std::get<WaypointsMotion>(s.obstacles[4].motion);
  ASSERT_EQ(patrol.waypoints.size(), 2u);
  EXPECT_EQ(patrol.waypoints[0], Eigen::Vector2d(1, 0));
  EXPECT_EQ(patrol.waypoints[1], Eigen::Vector2d(1, 1));
  EXPECT_DOUBLE_EQ(patrol.speed, 0.5);
  EXPECT_TRUE(patrol.loop);

  const auto& recorded = std::get<TimedWaypointsMotion>(s.obstacles[5].motion);
  ASSERT_EQ(recorded.waypoints.size(), 3u);
  EXPECT_EQ(recorded.waypoints[1], Eigen::Vector3d(1.5, 2.5, 2));
  EXPECT_EQ(s.obstacles[5].mass, 0.0);

  const controllers::ControllerConfig& c = s.controller;
  EXPECT_EQ(WeightsOf(c.law)->q_base, (Eigen::Matrix<double, 5, 1>() << 40, 41, 2, 3, 20).finished());
  EXPECT_EQ(WeightsOf(c.law)->r_diag, Eigen::Vector2d(10, 6));
  const auto& sdre = std::get<controllers::SdreConfig>(c.law);
  EXPECT_EQ(sdre.alpha, Eigen::Vector3d(0.2, 0.8, 0.4));
  EXPECT_DOUBLE_EQ(sdre.v_floor, 0.02);
  EXPECT_DOUBLE_EQ(sdre.epsilon, 0.002);
  const auto& rostami = std::get<controllers::Rostami2018Cost>(sdre.cost);
  EXPECT_DOUBLE_EQ(rostami.m, 6);
  EXPECT_DOUBLE_EQ(rostami.z, 3);
  EXPECT_DOUBLE_EQ(rostami.offset, 0.2);
  EXPECT_DOUBLE_EQ(WeightsOf(c.law)->riccati.residual_tolerance, 1e-8);
  EXPECT_DOUBLE_EQ(WeightsOf(c.law)->riccati.stability_margin, 1e-7);
  EXPECT_EQ(WeightsOf(c.law)->riccati.max_newton_iterations, 20);
  EXPECT_EQ(WeightsOf(c.law)->riccati.max_sign_iterations, 80);

  EXPECT_FALSE(s.output.trajectory);
  EXPECT_EQ(s.expect.collision, false);
  EXPECT_EQ(s.expect.reach_within, 6.0);
  EXPECT_EQ(s.expect.min_clearance_above, -0.05);
  EXPECT_EQ(s.expect.final_error_below, 0.2);
  EXPECT_EQ(s.expect.max_riccati_failures, 3);
  EXPECT_EQ(s.expect.admissible, true);
}

TEST(SceneLoader, OmittedKeysTakeTheDefaults) {
  const Scene s = LoadSceneFromString(kHead, "min.yaml");
  const Scene d;
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.duration, d.duration);
  EXPECT_EQ(s.dt, d.dt);
  EXPECT_EQ(s.control_period, d.control_period);
  EXPECT_EQ(s.stop_on_collision, d.stop_on_collision);
  EXPECT_EQ(s.plant, PlantType::kKinematic);

  const RobotConfig r;
  EXPECT_EQ(s.robot.wheelbase, r.wheelbase);
  EXPECT_EQ(s.robot.track, r.track);
  EXPECT_EQ(s.robot.wheel_radius, r.wheel_radius);
  EXPECT_EQ(s.robot.wheel_width, r.wheel_width);
  EXPECT_EQ(s.robot.body.length, r.body.length);
  EXPECT_EQ(s.robot.body.width, r.body.width);
  EXPECT_EQ(s.robot.body.height, r.body.height);
  EXPECT_EQ(s.robot.body.rear_overhang, r.body.rear_overhang);
  EXPECT_EQ(s.robot.mass, r.mass);
  EXPECT_EQ(s.robot.max_steer, r.max_steer);
  EXPECT_EQ(s.robot.max_speed, r.max_speed);
  EXPECT_EQ(s.robot.max_accel, r.max_accel);
  EXPECT_EQ(s.robot.max_steer_rate, r.max_steer_rate);
  EXPECT_EQ(s.robot.saturate_inputs, r.saturate_inputs);

  EXPECT_EQ(s.start, controllers::StateVector::Zero());
  EXPECT_EQ(s.goal.position, Eigen::Vector2d(1, 1));
  EXPECT_EQ(s.goal.tolerance, 0.1);
  EXPECT_TRUE(s.obstacles.empty());

  const controllers::ControllerConfig c;
  const controllers::SdreConfig sdre;
  ASSERT_TRUE(std::holds_alternative<controllers::SdreConfig>(s.controller.law));
  const auto& law = std::get<controllers::SdreConfig>(s.controller.law);
  ASSERT_TRUE(std::holds_alternative<controllers::PpfCost>(law.cost));
  EXPECT_EQ(std::get<controllers::PpfCost>(law.cost).w, 1.0);
  EXPECT_EQ(WeightsOf(s.controller.law)->q_base, WeightsOf(c.law)->q_base);
  EXPECT_EQ(law.epsilon, sdre.epsilon);
  EXPECT_EQ(WeightsOf(s.controller.law)->r_diag, WeightsOf(c.law)->r_diag);
  EXPECT_EQ(law.alpha, sdre.alpha);
  EXPECT_EQ(law.v_floor, sdre.v_floor);
  EXPECT_EQ(WeightsOf(s.controller.law)->riccati.residual_tolerance, WeightsOf(c.law)->riccati.residual_tolerance);
  EXPECT_EQ(WeightsOf(s.controller.law)->riccati.max_sign_iterations, WeightsOf(c.law)->riccati.max_sign_iterations);

  EXPECT_TRUE(s.output.trajectory);
  EXPECT_TRUE(s.expect.empty());
}

TEST(SceneLoader, WheelMassRuleOnlyForTheDynamicPlant) {
  const Scene s = LoadSceneFromString(std::string(kHead) + "robot:\n  mass: 1.5\n", "light.yaml");
  EXPECT_DOUBLE_EQ(s.robot.mass, 1.5);  // 4 × 0.5 kg wheels do not matter to the kinematic plant
}

TEST(SceneLoader, DynamicsBlockLandsInEveryField) {
  const Scene s = LoadSceneFromString(std::string(kHead) +
                                          "dynamics:\n  gravity: 9.0\n  wheel_mass: 0.7\n"
                                          "  ground_friction: 0.8\n  wheel_friction: 0.9\n"
                                          "  drive: all\n  max_wheel_torque: 3.5\n"
                                          "  speed_gain: 4\n  steer_rate: 6\n"
                                          "  steer_torque: 15\n  solver_iterations: 20\n",
                                      "d.yaml");
  EXPECT_DOUBLE_EQ(s.dynamics.gravity, 9.0);
  EXPECT_DOUBLE_EQ(s.dynamics.wheel_mass, 0.7);
  EXPECT_DOUBLE_EQ(s.dynamics.ground_friction, 0.8);
  EXPECT_DOUBLE_EQ(s.dynamics.wheel_friction, 0.9);
  EXPECT_EQ(s.dynamics.drive, DriveType::kAll);
  EXPECT_DOUBLE_EQ(s.dynamics.max_wheel_torque, 3.5);
  EXPECT_DOUBLE_EQ(s.dynamics.speed_gain, 4);
  EXPECT_DOUBLE_EQ(s.dynamics.steer_rate, 6);
  EXPECT_DOUBLE_EQ(s.dynamics.steer_torque, 15);
  EXPECT_EQ(s.dynamics.solver_iterations, 20);
  const Scene d = LoadSceneFromString(kHead, "min.yaml");
  EXPECT_EQ(d.dynamics.drive, DriveType::kRear);
  EXPECT_DOUBLE_EQ(d.dynamics.wheel_mass, DynamicsConfig{}.wheel_mass);
}

TEST(SceneLoader, MeshPathsAreRelativeToTheSceneFile) {
  const std::string assets = std::string(TESTBED_SOURCE_DIR) + "/assets";
  const Scene s = LoadSceneFromString(std::string(kHead) +
                                          "robot:\n  wheel_mesh: wheel.obj\n"
                                          "obstacles:\n  - shape: {type: box, mesh: box.obj}\n"
                                          "    motion: {type: fixed, start: [1, 1]}\n",
                                      assets + "/scene.yaml");
  EXPECT_EQ(s.robot.wheel_mesh, assets + "/wheel.obj");
  EXPECT_EQ(s.obstacles[0].shape.mesh, assets + "/box.obj");
  EXPECT_TRUE(s.robot.chassis_mesh.empty());
}

TEST(SceneLoader, DefaultObstacleShapeIsTheSpecCylinder) {
  const Scene s = LoadSceneFromString(
      std::string(kHead) + "obstacles:\n  - motion: {type: fixed, start: [2, 0]}\n", "o.yaml");
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].name, "obstacle1");
  EXPECT_EQ(s.obstacles[0].shape.type, ShapeType::kCylinder);
  EXPECT_EQ(s.obstacles[0].shape.radius, 0.25);
  EXPECT_EQ(s.obstacles[0].shape.height, 1.0);
  EXPECT_TRUE(std::holds_alternative<FixedMotion>(s.obstacles[0].motion));
}

TEST(SceneLoader, LqrTakesItsWorkingPoint) {
  const Scene s = LoadSceneFromString(
      H("controller:\n  type: lqr\n  working_point: {theta: 0.6, v: 1.2, phi: 0.3}\n"), "l.yaml");
  const auto& lqr = std::get<controllers::LqrConfig>(s.controller.law);
  EXPECT_DOUBLE_EQ(lqr.working_point.theta, 0.6);
  EXPECT_DOUBLE_EQ(lqr.working_point.v, 1.2);
  EXPECT_DOUBLE_EQ(lqr.working_point.phi, 0.3);
  EXPECT_EQ(LawName(s.controller.law), "lqr");
}

Mohammadi2016Cost MohammadiOf(const Scene& s) {
  return std::get<Mohammadi2016Cost>(std::get<controllers::SdreConfig>(s.controller.law).cost);
}

TEST(SceneLoader, CostDefaultsApplyBeforeOverrides) {
  const Scene quoted = LoadSceneFromString(H("controller: {cost: mohammadi2016}\n"), "m.yaml");
  EXPECT_EQ(MohammadiOf(quoted).w, 1000.0);  // the paper's quoted w
  // Key order in the file does not matter: apf before cost still overrides.
  const Scene overridden =
      LoadSceneFromString(H("controller: {apf: {w: 7}, cost: mohammadi2016}\n"), "m.yaml");
  EXPECT_EQ(MohammadiOf(overridden).w, 7.0);
  EXPECT_EQ(MohammadiOf(overridden).r_ob, 0.5);
}

TEST(SceneLoader, EmptyOptionalSectionsAreEmpty) {
  const Scene s = LoadSceneFromString(std::string(kHead) + "obstacles:\nexpect:\nrobot:\n", "e");
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_TRUE(s.expect.empty());
  EXPECT_EQ(s.robot.wheelbase, RobotConfig().wheelbase);
}

TEST(SceneLoader, Fnv1a64MatchesAReferenceImplementation) {
  // FNV-1a 64 of kHead, computed independently (Python reference implementation).
  EXPECT_EQ(Fnv1a64Hex(kHead), "5270315552f6984d");
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");
}

TEST(SceneLoader, SceneHashIsOfTheEffectiveSceneNotOfTheBytes) {
  const Scene s = LoadSceneFromString(kHead, "h.yaml");
  EXPECT_EQ(SceneHash(s), Fnv1a64Hex(ExperimentYaml(s)));
  // Comments, key order, spelled-out defaults and the file's name change no hash.
  const Scene same = LoadSceneFromString(
      "# the same scene\ngoal: {y: 1, x: 1}\nstart: {x: 0, y: 0, theta: 0}\nname: t\nduration: 10\n",
      "other.yaml");
  EXPECT_EQ(SceneHash(same), SceneHash(s));
  const Scene other = LoadSceneFromString(H("duration: 11\n"), "h.yaml");
  EXPECT_NE(SceneHash(other), SceneHash(s));
  EXPECT_EQ(SceneHash(LoadSceneFromString(kHead, "h.yaml", {config::Set("duration=11")})), SceneHash(other));
}

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("scene_loader_test_" + std::to_string(::testing::UnitTest::GetInstance()
                                                         ->random_seed()) +
               "_" + name)) {
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(SceneLoader, LoadsFromFileWithPathAndHash) {
  const TempFile file("ok.yaml", kHead);
  const Scene s = LoadScene(file.path());
  EXPECT_EQ(s.source_path, file.path());
  EXPECT_EQ(SceneHash(s), SceneHash(LoadSceneFromString(kHead, "x")));
}

TEST(SceneLoader, ErrorsCarryFileLineColumnAndKeyInWhat) {
  const TempFile file("bad.yaml", std::string(kHead) + "duraton: 5\n");
  try {
    LoadScene(file.path());
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), file.path());
    EXPECT_EQ(std::string(e.what()),
              file.path() + ":4:1: duraton: unknown key 'duraton' (did you mean 'duration'?)");
  }
}

TEST(SceneLoader, MissingFileIsASceneError) {
  try {
    LoadScene("/nonexistent/dir/scene.yaml");
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_EQ(e.key(), "<file>");
    EXPECT_NE(e.message().find("no such file"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, DirectoryIsASceneError) {
  try {
    LoadScene(std::filesystem::temp_directory_path().string());
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "<file>");
    EXPECT_NE(e.message().find("directory"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// Bad inputs: each must fail at an exact place with a recognisable message.

struct BadCase {
  const char* id;
  std::string yaml;
  int line;
  int column;
  const char* key;
  const char* message;  // substring of SceneError::message()
};

// Names the case in failure output instead of dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.id; }

std::vector<BadCase> BadCases() {
  return {
      {"SyntaxError", H("controller: {R: [1, 2}\n"), 4, 22, "<yaml>",
       "YAML syntax error: illegal flow end"},
      {"TopLevelSequence", "- a\n- b\n", 1, 1, "<root>", "must be a map of keys"},
      {"EmptyFile", "", 1, 1, "<root>", "the scene is empty"},
      {"TwoDocuments", H("---\nname: u\n"), 4, 1, "<root>", "found a second YAML document"},
      // yaml-cpp's LoadAll would loop forever on this one (see ScanDocuments).
      {"StrayTopLevelComma", "# scene\n  ,name: t\n", 2, 3, "<yaml>",
       "YAML syntax error: unexpected ','"},
      {"UnknownKeyWithSuggestion", H("duraton: 5\n"), 4, 1, "duraton",
       "unknown key 'duraton' (did you mean 'duration'?)"},
      {"UnknownNestedKey", H("robot:\n  wheelbse: 0.4\n"), 5, 3, "robot.wheelbse",
       "unknown key 'wheelbse' (did you mean 'wheelbase'?)"},
      {"UnknownKeyListsAllowed", H("colour: red\n"), 4, 1, "colour",
       "unknown key 'colour'; allowed here: name, description, duration"},
      {"DuplicateKey", H("dt: 0.001\ndt: 0.002\n"), 5, 1, "dt",
       "duplicate key 'dt' (first given at line 4)"},
      {"WordForNumber", H("duration: abc\n"), 4, 11, "duration",
       "expected a number (s), found 'abc'"},
      {"QuotedNumber", H("dt: \"0.001\"\n"), 4, 5, "dt",
       "found the quoted string \"0.001\"; remove the quotes"},
      {"SequenceForNumber", H("duration: [1, 2]\n"), 4, 11, "duration",
       "expected a number (s), found a sequence of 2 elements"},
      {"EmptyValueForNumber", H("duration:\n"), 4, 1, "duration",
       "expected a number (s), found an empty value"},
      {"NaN", H("duration: .nan\n"), 4, 11, "duration",
       "expected a finite number (s), found '.nan'"},
      {"InfInVector", H("controller:\n  Q: [1, 1, .inf, 1, 1]\n"), 5, 13, "controller.Q[2]",
       "expected a finite number (1/rad²), found '.inf'"},
      {"NegativeDt", H("dt: -0.001\n"), 4, 5, "dt", "must be >= 1e-06 s, found -0.001 s"},
      {"ZeroDuration", H("duration: 0\n"), 4, 11, "duration", "must be > 0 s, found 0 s"},
      {"ControlPeriodNotMultiple", H("dt: 0.001\ncontrol_period: 0.0105\n"), 5, 17,
       "control_period", "is not a whole multiple of dt = 0.001 s"},
      {"ControlPeriodBelowDt", H("dt: 0.01\ncontrol_period: 0.005\n"), 5, 17,
       "control_period", "is shorter than dt = 0.01 s"},
      {"DefaultControlPeriodVsDt", H("dt: 0.003\n"), 4, 5, "dt",
       "control_period = 0.01 s is not a whole multiple of dt = 0.003 s"},
      {"YesIsNotABool", H("stop_on_collision: yes\n"), 4, 20, "stop_on_collision",
       "expected a boolean (true or false), found 'yes'"},
      {"UnknownPlant", H("plant: dynamc\n"), 4, 8, "plant",
       "unknown plant 'dynamc'; expected one of: kinematic, dynamic (did you mean 'dynamic'?)"},
      {"OddVideoWidth", H("output:\n  render: {width: 641}\n"), 5, 19, "output.render.width",
       "must be even (H.264 with yuv420p), found 641"},
      {"UnknownFramesChoice", H("output:\n  render: {frames: some}\n"), 5, 20,
       "output.render.frames", "unknown frames choice 'some'; expected one of: none, all, every, last"},
      {"TooFastFps", H("output:\n  render: {fps: 1000}\n"), 5, 17, "output.render.fps",
       "must be <= 240 1/s, found 1000 1/s"},
      {"UnknownCamera", H("output:\n  render: {camera: drone}\n"), 5, 20, "output.render.camera",
       "unknown camera 'drone'; expected one of: top_down, chase, perspective"},
      {"EyeWithoutPerspective", H("output:\n  render: {eye: [0, 0, 5], target: [1, 1, 0]}\n"), 5, 12,
       "output.render.eye", "'eye' is not used by camera 'top_down'"},
      {"EyeWithoutTarget", H("output:\n  render: {camera: perspective, eye: [0, 0, 5]}\n"), 5, 38,
       "output.render.eye", "eye and target go together"},
      {"EmptyPlotRegion", H("output:\n  plots: {region: [2, 1, 0, 1]}\n"), 5, 19, "output.plots.region",
       "must be [x_min, x_max, y_min, y_max] with x_min < x_max and y_min < y_max, found [2, 1, 0, 1] m"},
      {"FlatRenderRegion", H("output:\n  render: {region: [0, 1, 3, 3]}\n"), 5, 20, "output.render.region",
       "with x_min < x_max and y_min < y_max, found [0, 1, 3, 3] m"},
      {"RegionWithTheChaseCamera", H("output:\n  render: {camera: chase, region: [0, 1, 0, 1]}\n"), 5, 27,
       "output.render.region", "'region' is not used by camera 'chase'"},
      {"HugeRenderRegion", H("output:\n  render: {region: [-1e6, 1e6, 0, 1]}\n"), 5, 20, "output.render.region",
       "each side must be between 0.001 and 100000 m, found [-1e+06, 1e+06, 0, 1] m"},
      {"RegionOfThreeNumbers", H("output:\n  plots: {region: [0, 1, 0]}\n"), 5, 19, "output.plots.region",
       "4"},
      {"MissingChassisMesh", H("robot:\n  chassis_mesh: nope.obj\n"), 5, 17, "robot.chassis_mesh",
       "nope.obj' does not exist"},
      {"MissingObstacleMesh",
       H("obstacles:\n  - shape: {type: box, mesh: /nonexistent/crate.glb}\n"), 5, 30,
       "obstacles[0].shape.mesh", "file '/nonexistent/crate.glb' does not exist"},
      {"ZeroWheelMass", H("dynamics:\n  wheel_mass: 0\n"), 5, 15, "dynamics.wheel_mass",
       "must be > 0 kg, found 0 kg"},
      {"InnerWheelPast90Degrees", H("robot:\n  track: 1.2\n  max_steer: 1.2\n"), 6, 14,
       "robot.max_steer", "turns the inner front wheel past 90 degrees"},
      {"WheelsHeavierThanRobot", H("plant: dynamic\ndynamics:\n  wheel_mass: 5\n"), 6, 15, "dynamics.wheel_mass",
       "four wheels of 5 kg weigh 20 kg, not less than robot.mass 20 kg"},
      {"NegativeFriction", H("dynamics:\n  ground_friction: -0.2\n"), 5, 20,
       "dynamics.ground_friction", "must be >= 0, found -0.2"},
      {"UnknownDrive", H("dynamics:\n  drive: rear-wheel\n"), 5, 10, "dynamics.drive",
       "unknown drive 'rear-wheel'; expected one of: rear, front, all"},
      {"UnknownDynamicsKey", H("dynamics:\n  max_torque: 3\n"), 5, 3, "dynamics.max_torque",
       "unknown key"},
      {"ZeroSolverIterations", H("dynamics:\n  solver_iterations: 0\n"), 5, 22,
       "dynamics.solver_iterations", "must be a positive integer, found 0"},
      {"WheelRadiusLargerThanBody",
       H("robot:\n  wheelbase: 2\n  wheel_radius: 0.4\n"), 6, 17, "robot.wheel_radius",
       "is larger than the body: the diameter must be shorter than body.length 0.7 m"},
      {"WheelsOverlapAlongTheBody", H("robot:\n  wheel_radius: 0.3\n"), 5, 17,
       "robot.wheel_radius", "wheel diameter 0.6 m must be shorter than the wheelbase 0.5 m"},
      {"WheelWiderThanTrack", H("robot:\n  wheel_width: 0.5\n"), 5, 16, "robot.wheel_width",
       "must be narrower than the track 0.4 m"},
      {"MissingStart", "name: t\ngoal: {x: 1, y: 1}\n", 1, 1, "start",
       "missing required key 'start' in the scene"},
      {"MissingStartY", "name: t\nstart: {x: 0}\ngoal: {x: 1, y: 1}\n", 2, 8, "start.y",
       "missing required key 'y' in 'start'"},
      {"MissingName", "start: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 1, 1, "name",
       "missing required key 'name'"},
      {"NameWithSpace", "name: my scene\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 1, 7,
       "name", "use only letters, digits"},
      {"StartPhiBeyondSteerLimit",
       "name: t\nstart: {x: 0, y: 0, phi: 0.7}\ngoal: {x: 1, y: 1}\n", 2, 26, "start.phi",
       "|phi| = 0.7 rad exceeds the steering limit robot.max_steer = 0.6 rad"},
      {"MaxSteerAtRightAngle", H("robot: {max_steer: 1.6}\n"), 4, 20, "robot.max_steer",
       "must be < pi/2 rad"},
      {"RearOverhangTooLong", H("robot:\n  body: {length: 0.5, rear_overhang: 0.5}\n"), 5, 38,
       "robot.body.rear_overhang", "must be shorter than the body length 0.5 m"},
      {"NegativeGoalTolerance",
       "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1, tolerance: -0.1}\n", 3, 31,
       "goal.tolerance", "must be > 0 m, found -0.1 m"},
      {"RNotPositiveDefinite", H("controller:\n  R: [5, 0]\n"), 5, 10, "controller.R[1]",
       "R must be positive definite"},
      {"RWrongLength", H("controller:\n  R: [5]\n"), 5, 6, "controller.R",
       "expected a sequence of 2 numbers [Ra, Romega] (s⁴/m², s²/rad²), found a sequence of 1 element"},
      {"QNegative", H("controller:\n  Q: [1, 1, 1, -1, 1]\n"), 5, 16, "controller.Q[3]",
       "must be >= 0 s²/m², found -1 s²/m²"},
      {"AlphaEqual", H("controller:\n  alpha: [0.5, 0.5, 0.5]\n"), 5, 10, "controller.alpha",
       "uncontrollable; choose alpha1 != alpha2"},
      {"AlphaThreeZero", H("controller:\n  alpha: [0.3, 0.7, 0]\n"), 5, 21,
       "controller.alpha[2]", "alpha3 = 0 makes the SDC pair (A, B) uncontrollable"},
      {"UnknownCost", H("controller:\n  cost: ppff\n"), 5, 9, "controller.cost",
       "unknown cost 'ppff'; expected one of: ppf, mohammadi2016, rostami2018, none "
       "(did you mean 'ppf'?)"},
      {"ZeroRobForMohammadi", H("controller: {cost: mohammadi2016, apf: {r_ob: 0}}\n"), 4, 47,
       "controller.apf.r_ob", "must be > 0 m, found 0 m (it divides by r_ob + d"},
      {"WorkingPointPhi", H("controller:\n  type: lqr\n  working_point: {phi: 1.6}\n"), 6, 24,
       "controller.working_point.phi", "must be < pi/2 rad (tan phi is singular there), found 1.6 rad"},
      // The safety filter's parameters and the scenes it supports.
      {"FilterNegativeGain", H("controller:\n  safety_filter: {type: cbf, gains: [-1, 2]}\n"), 5, 38,
       "controller.safety_filter.gains[0]", "must be > 0"},
      {"FilterZeroRange", H("controller:\n  safety_filter: {type: cbf, range: 0}\n"), 5, 37,
       "controller.safety_filter.range", "must be > 0"},
      {"FilterNegativeAccelBound", H("controller:\n  safety_filter: {type: cbf, obstacle_accel_bound: -1}\n"), 5,
       52, "controller.safety_filter.obstacle_accel_bound", "must be >= 0"},
      {"FilterUnknownType", H("controller:\n  safety_filter: {type: qp}\n"), 5, 25, "controller.safety_filter.type",
       "unknown safety filter 'qp'"},
      {"FilterKeyOfCbfWithNone", H("controller:\n  safety_filter: {range: 2}\n"), 5, 19,
       "controller.safety_filter.range", "'range' is not used by safety filter 'none'"},
      {"FilterLimitGainPastThePeriod", H("controller:\n  safety_filter: {type: cbf, limit_gain: 200}\n"), 5, 42,
       "controller.safety_filter.limit_gain", "limit_gain · control_period = 2 exceeds 1"},
      {"FilterLongBox",
       H("obstacles:\n  - shape: {type: box, size: [5, 0.5, 1]}\n    motion: {type: fixed, start: [3, 3]}\n"
         "controller:\n  safety_filter: {type: cbf}\n"),
       5, 30, "obstacles[0].shape.size", "this box is 10 times longer than wide (at most 4 is supported"},
      {"FilterBarrierPointOnTheAxle",
       H("robot: {body: {rear_overhang: 0.35}}\ncontroller:\n  safety_filter: {type: cbf}\n"), 4, 31,
       "robot.body.rear_overhang", "(body.length / 2 - rear_overhang = 0 m here): on the axle steering"},
      {"FilterSlackWithoutFilter", H("expect: {filter_slack: true}\n"), 4, 24, "expect.filter_slack",
       "expect.filter_slack needs a safety filter"},
      // The sensing block's bounds, and its times on the control period's grid.
      {"SensingNegativeStd", H("sensing:\n  obstacles: {position_std: -0.1}\n"), 5, 29,
       "sensing.obstacles.position_std", "must be >= 0 m, found -0.1 m"},
      {"SensingNegativeStateStd", H("sensing:\n  state: {noise_std: [0, 0, -1, 0, 0]}\n"), 5, 29,
       "sensing.state.noise_std[2]", "must be >= 0 rad, found -1 rad"},
      {"SensingLatencyOffTheGrid", H("sensing:\n  obstacles: {latency: 0.015}\n"), 5, 24,
       "sensing.obstacles.latency", "0.015 s is not a whole multiple of control_period = 0.01 s (ratio 1.5)"},
      {"SensingLatencyFarBelowOnePeriod", H("sensing:\n  obstacles: {latency: 1e-12}\n"), 5, 24,
       "sensing.obstacles.latency", "latency = 1e-12 s is not a whole multiple of control_period"},
      {"SensingPeriodOffTheGrid", H("sensing:\n  obstacles: {period: 0.025}\n"), 5, 23,
       "sensing.obstacles.period", "is not a whole multiple of control_period"},
      {"SensingInputDelayOffTheSetGrid", H("control_period: 0.02\nsensing:\n  actuation: {input_delay: 0.01}\n"),
       6, 28, "sensing.actuation.input_delay", "input_delay = 0.01 s is not a whole multiple of control_period = 0.02 s"},
      {"SensingStateLatencyOffTheGrid",
       H("control_period: 0.02\nsensing:\n  state: {latency: 0.03}\n"), 6, 20, "sensing.state.latency",
       "is not a whole multiple of control_period = 0.02 s"},
      {"SensingZeroFieldOfView", H("sensing:\n  obstacles: {field_of_view: 0}\n"), 5, 30,
       "sensing.obstacles.field_of_view", "must be > 0 rad, found 0 rad"},
      {"SensingFieldOfViewPastAFullTurn", H("sensing:\n  obstacles: {field_of_view: 7}\n"), 5, 30,
       "sensing.obstacles.field_of_view", "must be <= 2*pi rad, found 7 rad"},
      {"SensingDropoutAboveOne", H("sensing:\n  obstacles: {dropout: 1.5}\n"), 5, 24, "sensing.obstacles.dropout",
       "must be <= 1, found 1.5"},
      {"SensingNegativeDropout", H("sensing:\n  obstacles: {dropout: -0.1}\n"), 5, 24, "sensing.obstacles.dropout",
       "must be >= 0, found -0.1"},
      {"SensingUnknownDropoutPolicy", H("sensing:\n  obstacles: {on_dropout: guess}\n"), 5, 27,
       "sensing.obstacles.on_dropout", "unknown dropout policy 'guess'"},
      {"SensingUnknownKey", H("sensing:\n  obstacles: {noise: 1}\n"), 5, 15, "sensing.obstacles.noise",
       "unknown key 'noise'"},
      {"NegativeSeed", H("seed: -1\n"), 4, 7, "seed", "must be an integer >= 0, found -1"},
      // Keys the chosen controller type or cost does not use are errors (no paper scene sets one).
      {"LqrWithCost", H("controller: {type: lqr, cost: ppf}\n"), 4, 25, "controller.cost",
       "'cost' is not used by controller type 'lqr' (it uses: working_point, Q, R, riccati, safety_filter)"},
      {"LqrWithApf", H("controller: {type: lqr, apf: {w: 3}}\n"), 4, 25, "controller.apf",
       "'apf' is not used by controller type 'lqr'"},
      {"LqrWithAlpha", H("controller: {type: lqr, alpha: [0.3, 0.7, 0.5]}\n"), 4, 25,
       "controller.alpha", "'alpha' is not used by controller type 'lqr'"},
      {"SdreWithWorkingPoint", H("controller: {type: sdre, working_point: {v: 1}}\n"), 4, 26,
       "controller.working_point", "'working_point' is not used by controller type 'sdre'"},
      {"MohammadiWithRostamiGain", H("controller: {cost: mohammadi2016, apf: {m: 3}}\n"), 4, 41,
       "controller.apf.m", "'m' is not used by cost 'mohammadi2016' (it uses: w, r_ob)"},
      {"NoneWithApfKey", H("controller: {cost: none, apf: {w: 3}}\n"), 4, 32, "controller.apf.w",
       "'w' is not used by cost 'none' (it uses: nothing)"},
      {"ApfNotAMap", H("controller: {apf: 3}\n"), 4, 19, "controller.apf",
       "expected a map of keys (w, s, r_ob), found '3'"},
      {"LqrWithoutStabilisingSolution",
       H("controller: {type: lqr, working_point: {theta: 0.7, v: 0, phi: 0}}\n"), 4, 40,
       "controller.working_point", "no stabilising Riccati solution at the working point"},
      {"ZeroNewtonIterations", H("controller:\n  riccati: {max_newton_iterations: 0}\n"), 5,
       36, "controller.riccati.max_newton_iterations", "must be a positive integer, found 0"},
      {"ObstaclesNotASequence", H("obstacles: {a: 1}\n"), 4, 12, "obstacles",
       "expected a sequence of obstacles, found a map"},
      {"MotionKeyForOtherType",
       H("obstacles:\n  - motion: {type: fixed, start: [0, 0], acceleration: [1, 0]}\n"), 5, 42,
       "obstacles[0].motion.acceleration",
       "'acceleration' is not used by motion type 'fixed' (it uses: start)"},
      {"MissingMotion", H("obstacles:\n  - name: a\n"), 5, 5, "obstacles[0].motion",
       "missing required key 'motion' in 'obstacles[0]'"},
      {"MissingMotionType", H("obstacles:\n  - motion: {start: [0, 0]}\n"), 5, 13,
       "obstacles[0].motion.type", "missing required key 'type'"},
      {"UnknownMotionType", H("obstacles:\n  - motion: {type: orbit, start: [0, 0]}\n"), 5, 20,
       "obstacles[0].motion.type",
       "unknown motion type 'orbit'; expected one of: fixed, constant_velocity"},
      {"VelocityWrongLength",
       H("obstacles:\n  - motion: {type: constant_velocity, start: [0, 0], velocity: [1]}\n"), 5,
       64, "obstacles[0].motion.velocity",
       "expected a sequence of 2 numbers [vx, vy] (m/s), found a sequence of 1 element"},
      {"MissingVelocity", H("obstacles:\n  - motion: {type: constant_velocity, start: [0, 0]}\n"),
       5, 13, "obstacles[0].motion.velocity", "missing required key 'velocity'"},
      {"CircleOfRadiusZero",
       H("obstacles:\n  - motion: {type: circular, start: [1, 1], centre: [1, 1], "
         "angular_rate: 2}\n"),
       5, 53, "obstacles[0].motion.centre", "radius 0"},
      {"WaypointsSpeedZero",
       H("obstacles:\n  - motion: {type: waypoints, start: [0, 0], waypoints: [[1, 0]], "
         "speed: 0}\n"),
       5, 74, "obstacles[0].motion.speed", "must be > 0 m/s, found 0 m/s"},
      {"WaypointsEmpty",
       H("obstacles:\n  - motion: {type: waypoints, start: [0, 0], waypoints: [], speed: 1}\n"),
       5, 57, "obstacles[0].motion.waypoints", "at least one [x, y] point"},
      {"WaypointBadPoint",
       H("obstacles:\n  - motion: {type: waypoints, start: [0, 0], waypoints: [[1, 0], [2]], "
         "speed: 1}\n"),
       5, 66, "obstacles[0].motion.waypoints[1]", "expected a sequence of 2 numbers [x, y]"},
      {"UnknownShapeType",
       H("obstacles:\n  - shape: {type: cone}\n    motion: {type: fixed, start: [0, 0]}\n"), 5,
       19, "obstacles[0].shape.type",
       "unknown shape type 'cone'; expected one of: cylinder, box, sphere"},
      {"ShapeKeyForOtherType",
       H("obstacles:\n  - shape: {type: sphere, size: [1, 1, 1]}\n"
         "    motion: {type: fixed, start: [0, 0]}\n"),
       5, 27, "obstacles[0].shape.size", "'size' is not used by shape type 'sphere'"},
      {"DuplicateObstacleNames",
       H("obstacles:\n  - {name: a, motion: {type: fixed, start: [0, 0]}}\n"
         "  - {name: a, motion: {type: fixed, start: [1, 1]}}\n"),
       6, 12, "obstacles[1].name", "obstacle name 'a' is already used by obstacles[0]; names must be unique"},
      {"EmptyObstacleName", H("obstacles:\n  - {name: '', motion: {type: fixed, start: [0, 0]}}\n"),
       5, 12, "obstacles[0].name", "name '' must be non-empty"},
      {"ObstacleNameWithComma",
       H("obstacles:\n  - {name: 'a,b', motion: {type: fixed, start: [0, 0]}}\n"),
       5, 12, "obstacles[0].name", "name 'a,b' must be non-empty and use only letters"},
      {"DefaultNameCollides",
       H("obstacles:\n  - {name: obstacle2, motion: {type: fixed, start: [0, 0]}}\n"
         "  - {motion: {type: fixed, start: [1, 1]}}\n"),
       6, 5, "obstacles[1]",
       "obstacle name 'obstacle2' is already used by obstacles[0]; names must be unique (an "
       "obstacle without a name is named obstacle<N>"},
      {"ObstacleNotAMap", H("obstacles: [3]\n"), 4, 13, "obstacles[0]",
       "expected a map of keys (name, shape, motion, mass), found '3'"},
      {"ObstacleMassNegative", H("obstacles:\n  - motion: {type: fixed, start: [1, 1]}\n    mass: -1\n"),
       6, 11, "obstacles[0].mass", "must be >= 0 kg, found -1 kg"},
      {"TimedWaypointsNotIncreasing",
       H("obstacles:\n  - motion: {type: waypoints_timed, waypoints: [[0, 0, 0], [1, 1, 0], [1, 2, 0]]}\n"),
       5, 72, "obstacles[0].motion.waypoints[2][0]",
       "time 1 s is not after the previous point's 1 s; times must increase strictly"},
      {"TimedWaypointsBeforeTimeZero",
       H("obstacles:\n  - motion: {type: waypoints_timed, waypoints: [[-1, 0, 0]]}\n"), 5, 50,
       "obstacles[0].motion.waypoints[0][0]", "the first time must be >= 0 s, found -1 s"},
      {"TimedWaypointsEmpty", H("obstacles:\n  - motion: {type: waypoints_timed, waypoints: []}\n"),
       5, 48, "obstacles[0].motion.waypoints", "expected at least one [t, x, y] point"},
      {"TimedWaypointsWithoutTime",
       H("obstacles:\n  - motion: {type: waypoints_timed, waypoints: [[0, 1]]}\n"), 5, 49,
       "obstacles[0].motion.waypoints[0]", "expected a sequence of 3 numbers [t, x, y] (s, m, m)"},
      {"TimedWaypointsTakeNoStart",
       H("obstacles:\n  - motion: {type: waypoints_timed, start: [0, 0], waypoints: [[0, 0, 0]]}\n"),
       5, 37, "obstacles[0].motion.start", "'start' is not used by motion type 'waypoints_timed'"},
      {"TinyBodyOnTheDynamicPlant", H("plant: dynamic\nrobot:\n  body: {height: 0.005}\n"), 6, 18,
       "robot.body.height", "the dynamic plant's chassis needs a body larger than 0.008 m"},
      {"ObstacleMassWithCircularMotion",
       H("obstacles:\n  - motion: {type: circular, start: [1, 0], centre: [0, 0], angular_rate: 1}\n"
         "    mass: 3\n"),
       6, 11, "obstacles[0].mass", "motion must be fixed or constant_velocity, found circular"},
      {"FractionalRiccatiFailures", H("expect:\n  max_riccati_failures: 1.5\n"), 5, 25,
       "expect.max_riccati_failures", "expected an integer, found '1.5'"},
      {"NegativeReachWithin", H("expect: {reach_within: -1}\n"), 4, 24, "expect.reach_within",
       "must be > 0 s, found -1 s"},
      {"UnknownExpectKey", H("expect: {colision: false}\n"), 4, 10, "expect.colision",
       "did you mean 'collision'?"},
      {"RobotNotAMap", H("robot: 0.5\n"), 4, 8, "robot", "expected a map of keys"},
      {"HugeNumber", H("duration: 1e999\n"), 4, 11, "duration", "outside the range"},
      // The limits that keep a run finite (scene/scene_limits.h).
      {"DurationTooLong", H("duration: 1e20\n"), 4, 11, "duration", "must be <= 1e+07 s, found 1e+20 s"},
      {"TooManySteps", H("duration: 1e6\ndt: 0.001\n"), 4, 11, "duration",
       "duration / dt = 1000000000 physics steps; at most 100000000"},
      {"DurationNotMultipleOfDt", H("duration: 0.0105\ndt: 0.001\ncontrol_period: 0.001\n"), 4, 11,
       "duration", "duration = 0.0105 s is not a whole multiple of dt = 0.001 s"},
      {"TinyDt", H("dt: 1e-300\n"), 4, 5, "dt", "must be >= 1e-06 s, found 1e-300 s"},
      {"HugeDt", H("dt: 0.5\ncontrol_period: 0.5\n"), 4, 5, "dt", "must be <= 0.1 s"},
      {"FarStart", "name: t\nstart: {x: 1e308, y: 0}\ngoal: {x: 1, y: 1}\n", 2, 12, "start.x",
       "must be <= 1e+05 m (positions are limited to |x|, |y| <= 1e5 m), found 1e+308 m"},
      {"FarGoal", "name: t\nstart: {x: 0, y: 0}\ngoal: {x: -1e308, y: 1}\n", 3, 11, "goal.x",
       "must be >= -1e+05 m, found -1e+308 m"},
      {"FastStart", "name: t\nstart: {x: 0, y: 0, v: 1e300}\ngoal: {x: 1, y: 1}\n", 2, 24, "start.v", "speeds are limited to 1e3 m/s"},
      {"FastObstacle",
       H("obstacles:\n  - motion: {type: constant_velocity, start: [0, 2], velocity: [1e308, 0]}\n"), 5, 65,
       "obstacles[0].motion.velocity[0]", "speeds are limited to 1e3 m/s"},
      {"FarWaypoint",
       H("obstacles:\n  - motion: {type: waypoints, start: [0, 2], waypoints: [[1, 2], [3e5, 0]], speed: 1}\n"),
       5, 67, "obstacles[0].motion.waypoints[1][0]", "positions are limited"},
      {"FarTimedWaypoint",
       H("obstacles:\n  - motion: {type: waypoints_timed, waypoints: [[0, 1, 2], [1, 2e5, 0]]}\n"), 5, 64,
       "obstacles[0].motion.waypoints[1][1]", "positions are limited"},
      {"StringTaggedNumber", H("duration: !!str 2\n"), 4, 11, "duration", "found the quoted string \"2\""},
      {"DotName", "name: ..\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 1, 7, "name",
       "name '..' is not a name"},
      {"SingleDotName", "name: .\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 1, 7, "name",
       "name '.' is not a name"},
      {"LongName", "name: " + std::string(101, 'n') + "\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 1, 7,
       "name", "name is 101 bytes long; at most 100"},
      {"DeepFlowNesting", H("description: " + std::string(100, '[') + "\n"), 4, 77, "<yaml>",
       "nested more than 64 levels deep"},
      {"DeepBlockNesting", [] {
         std::string text = kHead;
         for (int i = 0; i < 70; ++i) text += std::string(static_cast<size_t>(i), ' ') + "k" + std::to_string(i) + ":\n";
         return text;
       }(), 68, 65, "<yaml>", "nested more than 64 levels deep"},
      {"UnclosedDoubleQuote", "name: t\ndescription: \"abc\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", 2, 14,
       "<yaml>", "the quoted value that starts here is never closed"},
      {"UnclosedSingleQuote", H("description: 'it''s\n"), 4, 14, "<yaml>", "never closed"},
      {"MeshIsADirectory", H("robot: {chassis_mesh: /tmp}\n"), 4, 23, "robot.chassis_mesh",
       "'/tmp' is a directory, expected a file"},
      {"MeshIsADevice", H("robot: {wheel_mesh: /dev/null}\n"), 4, 21, "robot.wheel_mesh",
       "'/dev/null' is not a regular file"},
      {"HugeBadValueIsCut", H("plant: " + std::string(5000, 'x') + "\n"), 4, 8, "plant",
       "unknown plant 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...' (5000 characters)"},
  };
}

class BadSceneTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSceneTest, ReportsPlaceKeyAndMessage) {
  const BadCase& c = GetParam();
  try {
    LoadSceneFromString(c.yaml, "bad.yaml");
    FAIL() << "expected a SceneError for:\n" << c.yaml;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos)
        << "message: " << e.message() << "\nwanted:  " << c.message;
  }
}

INSTANTIATE_TEST_SUITE_P(SceneLoader, BadSceneTest, ::testing::ValuesIn(BadCases()),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.id);
                         });

// ---------------------------------------------------------------------------------------
// Overrides (--set, --unset): applied to the document, validated exactly like the file,
// errors naming the option.

Scene WithOverrides(const std::string& yaml, std::vector<config::Override> overrides) {
  return LoadSceneFromString(yaml, "o.yaml", overrides);
}

const std::string kWithObstacle =
    H("obstacles:\n  - motion: {type: constant_velocity, start: [0, 2], velocity: [-0.2, -0.2]}\n"
      "controller: {cost: mohammadi2016, apf: {w: 500}}\n");

TEST(SceneOverrides, SetChangesOneValueAndCreatesMissingMaps) {
  const Scene s = WithOverrides(kHead, {config::Set("duration=5"), config::Set("robot.body.length=0.8"),
                                        config::Set("goal.tolerance=0.05")});
  EXPECT_EQ(s.duration, 5.0);
  EXPECT_EQ(s.robot.body.length, 0.8);
  EXPECT_EQ(s.robot.body.width, BodyConfig{}.width);
  EXPECT_EQ(s.goal.tolerance, 0.05);
  EXPECT_EQ(s.goal.position, Eigen::Vector2d(1, 1));  // the rest of goal stays
}

TEST(SceneOverrides, SetReplacesAWholeSubtree) {
  const Scene lqr = WithOverrides(kWithObstacle, {config::Set("controller={type: lqr}")});
  ASSERT_TRUE(std::holds_alternative<controllers::LqrConfig>(lqr.controller.law));
  EXPECT_EQ(WeightsOf(lqr.controller.law)->r_diag, controllers::RiccatiWeights{}.r_diag);  // defaults, not the file's
  const Scene fixed =
      WithOverrides(kWithObstacle, {config::Set("obstacles[0].motion={type: fixed, start: [1, 2]}")});
  ASSERT_TRUE(std::holds_alternative<FixedMotion>(fixed.obstacles[0].motion));
  EXPECT_EQ(std::get<FixedMotion>(fixed.obstacles[0].motion).start, Eigen::Vector2d(1, 2));
  // An element of a vector the file leaves at its default: the rest keeps the default.
  const Scene element = WithOverrides(kWithObstacle, {config::Set("controller.Q[2]=7")});
  EXPECT_EQ(WeightsOf(element.controller.law)->q_base, (Eigen::Matrix<double, 5, 1>() << 50, 50, 7, 1, 30).finished());
  const Scene waypoint = WithOverrides(
      H("obstacles:\n  - motion: {type: waypoints, start: [0, 0], waypoints: [[1, 0], [1, 1]], speed: 1}\n"),
      {config::Set("obstacles[0].motion.waypoints[1][1]=3")});
  EXPECT_EQ(std::get<WaypointsMotion>(waypoint.obstacles[0].motion).waypoints[1], Eigen::Vector2d(1, 3));
}

TEST(SceneOverrides, IndexOneBeyondTheEndAppends) {
  const Scene s = WithOverrides(kWithObstacle, {config::Set("obstacles[1]={motion: {type: fixed, start: [4, 4]}}")});
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].name, "obstacle2");
  const Scene first = WithOverrides(kHead, {config::Set("obstacles[0].motion={type: fixed, start: [4, 4]}")});
  ASSERT_EQ(first.obstacles.size(), 1u);
}

TEST(SceneOverrides, UnsetRemovesAKeySoItsDefaultApplies) {
  const Scene s = WithOverrides(kWithObstacle, {config::Unset("controller.apf")});
  EXPECT_EQ(MohammadiOf(s).w, 1000.0);  // the cost's own default again
  const Scene none = WithOverrides(kWithObstacle, {config::Unset("obstacles[0]")});
  EXPECT_TRUE(none.obstacles.empty());
  // A declared key the scene does not set is no error; overrides apply in order.
  EXPECT_EQ(WithOverrides(kHead, {config::Unset("robot.body.length")}).robot.body.length, 0.7);
  EXPECT_EQ(WithOverrides(kHead, {config::Set("duration=5"), config::Unset("duration")}).duration, 10.0);
  EXPECT_EQ(WithOverrides(kHead, {config::Unset("duration"), config::Set("duration=5")}).duration, 5.0);
}

struct OptionCase {
  const char* id;
  std::string yaml;
  config::Override override_;
  int column;
  const char* key;
  const char* message;  // substring of SceneError::message()
};

void PrintTo(const OptionCase& c, std::ostream* os) { *os << c.id; }

std::vector<OptionCase> OptionCases() {
  using config::Set;
  using config::Unset;
  return {
      {"BadValue", kHead, Set("controller.R=[5, 0]"), 24, "controller.R[1]", "must be > 0 s²/rad², found 0"},
      {"UnknownKey", kHead, Set("controller.coss=ppf"), 18, "controller.coss",
       "unknown key 'coss' (did you mean 'cost'?)"},
      {"IndexPastAVectorsEnd", kHead, Set("controller.Q[5]=1"), 19, "controller.Q",
       "expected a sequence of 5 numbers"},
      {"UnknownTopLevelKey", kHead, Set("duraton=5"), 7, "duraton",
       "the scene format has no key 'duraton' (did you mean 'duration'?)"},
      {"KeyOfAnotherType", kHead, Set("controller.working_point={v: 1}"), 18, "controller.working_point",
       "'working_point' is not used by controller type 'sdre'"},
      {"CrossBlockRule", H("plant: dynamic\n"), Set("dynamics.wheel_mass=5"), 27, "dynamics.wheel_mass",
       "four wheels of 5 kg weigh 20 kg"},
      {"NoEquals", kHead, Set("duration"), 7, "<option>", "expected KEY=VALUE"},
      {"BadKeySyntax", kHead, Set("robot..mass=3"), 13, "<option>", "bad key 'robot..mass'"},  // at the fault
      {"IndexTooLarge", kHead, Set("obstacles[99999999999999999999].shape.radius=0.9"), 17, "<option>",
       "index 99999999999999999999 is too large"},
      {"YamlSyntax", kHead, Set("controller.R=[5,"), 20, "controller.R", "YAML syntax error in the value"},
      {"EmptyValue", kHead, Set("description="), 7, "description", "expected a string, found an empty value"},
      {"IntoAScalar", H("duration: 10\n"), Set("duration.x=1"), 16, "duration.x",
       "cannot set a key in 'duration': it is '10', not a map"},
      {"IndexOutOfRange", kHead, Set("obstacles[3]={motion: {type: fixed, start: [0, 0]}}"), 16, "obstacles[3]",
       "index 3 is out of range: 'obstacles' has 0 entries (obstacles[0] appends one)"},
      {"UnsetUnknownKey", kHead, Unset("controler"), 9, "controler",
       "the scene format has no key 'controler' (did you mean 'controller'?)"},
      {"UnsetUnknownNestedKey", kHead, Unset("controller.aph"), 20, "controller.aph",
       "the scene format has no key 'controller.aph'"},
      {"PlantOption", kHead, Set("plant=quantum", "--plant quantum"), 9, "plant", "unknown plant 'quantum'"},
  };
}

class OptionErrorTest : public ::testing::TestWithParam<OptionCase> {};

TEST_P(OptionErrorTest, NamesTheOptionItsColumnAndTheKey) {
  const OptionCase& c = GetParam();
  try {
    WithOverrides(c.yaml, {c.override_});
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    const std::string label = !c.override_.label.empty() ? c.override_.label
                              : c.override_.kind == config::Override::Kind::kSet ? "--set " + c.override_.text
                                                                                 : "--unset " + c.override_.text;
    EXPECT_TRUE(e.from_option()) << e.what();
    EXPECT_EQ(e.file(), label) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos)
        << "message: " << e.message() << "\nwanted:  " << c.message;
  }
}

INSTANTIATE_TEST_SUITE_P(SceneOverrides, OptionErrorTest, ::testing::ValuesIn(OptionCases()),
                         [](const ::testing::TestParamInfo<OptionCase>& param_info) {
                           return std::string(param_info.param.id);
                         });

TEST(SceneOverrides, WhatNamesTheOptionAndColumn) {
  try {
    WithOverrides(kHead, {config::Set("controller.R=[5, 0]")});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "--set controller.R=[5, 0] (column 24): controller.R[1]: must be > 0 s²/rad², found 0 "
                 "s²/rad² (R must be positive definite)");
  }
}

// Every spelling the name tables hold loads and prints back as itself.
TEST(SceneLoader, EnumSpellingsComeFromTheirNameTables) {
  for (const std::string& name : kPlantTypeNames.Names()) {
    EXPECT_EQ(ToString(LoadSceneFromString(H("plant: " + name + "\n"), "e.yaml")->plant), name);
  }
  for (const std::string& name : kDriveTypeNames.Names()) {
    EXPECT_EQ(ToString(LoadSceneFromString(H("dynamics: {drive: " + name + "}\n"), "e.yaml")->dynamics.drive), name);
  }
  for (const std::string& name : kShapeTypeNames.Names()) {
    const Scene s = LoadSceneFromString(
        H("obstacles:\n  - {shape: {type: " + name + "}, motion: {type: fixed, start: [3, 3]}}\n"), "e.yaml");
    EXPECT_EQ(ToString(s.obstacles[0].shape.type), name);
  }
  for (const std::string& name : config::kCameraModeNames.Names()) {
    EXPECT_EQ(ToString(LoadSceneFromString(H("output: {render: {camera: " + name + "}}\n"), "e.yaml")->output.render.camera),
              name);
  }
  for (const std::string& name : config::kFrameOutputNames.Names()) {
    EXPECT_EQ(ToString(LoadSceneFromString(H("output: {render: {frames: " + name + "}}\n"), "e.yaml")->output.render.frames),
              name);
  }
  EXPECT_EQ(kPlantTypeNames.Find("dynamic"), PlantType::kDynamic);
  EXPECT_FALSE(kPlantTypeNames.Find("Dynamic").has_value());
}

// ---------------------------------------------------------------------------------------
// The scene files in the repository.

TEST(SceneLoader, EveryRepositorySceneLoads) {
  const std::vector<std::filesystem::path> files = testing_files::RepositoryYaml(TESTBED_SOURCE_DIR, false);
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    try {
      const Scene s = LoadScene(file.string());
      EXPECT_EQ(SceneHash(s).size(), 16u) << file;
    } catch (const SceneError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

}  // namespace
}  // namespace testbed::scene

namespace testbed::scene {
namespace {

TEST(SceneLimits, AtMostTenThousandObstacles) {
  std::string text = "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\nobstacles:\n";
  for (size_t i = 0; i <= kMaxObstacles; ++i) {
    text += "  - motion: {type: fixed, start: [" + std::to_string(i % 100) + ", " + std::to_string(10 + i / 100) + "]}\n";
  }
  try {
    LoadSceneFromString(text, "many.yaml");
    FAIL() << "loaded " << kMaxObstacles + 1 << " obstacles";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_EQ(e.key(), "obstacles") << e.what();
    EXPECT_NE(e.message().find("at most 10000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::scene
