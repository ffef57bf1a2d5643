// The Bullet dynamic plant against physical properties (not golden numbers): speed under
// a constant acceleration command, the turning radius at constant steering, rest without
// creep, the measured start state, contacts, free obstacles that
// slide and are pushed, determinism, and the validation of impossible models.
#include "engine/dynamic_plant.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/obstacle_motion.h"

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

DynamicPlantModel DefaultModel() {
  DynamicPlantModel m;
  m.dt = 0.001;
  return m;
}

// Steps the plant n times under u with no obstacles.
void StepFor(DynamicPlant* plant, const InputVector& u, long n) {
  for (long i = 0; i < n; ++i) plant->Step(u);
}

TEST(DynamicPlant, MeasuresTheStartState) {
  StateVector s0;
  s0 << 1.0, -2.0, 0.7, 0.4, 0.25;
  const DynamicPlant plant(DefaultModel(), s0);
  const StateVector s = plant.Measured();
  EXPECT_NEAR(s[0], 1.0, 1e-6);
  EXPECT_NEAR(s[1], -2.0, 1e-6);
  EXPECT_NEAR(s[2], 0.7, 1e-6);
  EXPECT_NEAR(s[3], 0.4, 1e-6);
  EXPECT_NEAR(s[4], 0.25, 1e-6);
}

// Stated bound: over 10 s at rest the rear-axle point moves < 1 mm, the heading < 1 mrad,
// and |v| stays < 1 mm/s at every step.
TEST(DynamicPlant, RobotAtRestStaysAtRestForTenSeconds) {
  DynamicPlant plant(DefaultModel(), StateVector::Zero());
  StepFor(&plant, InputVector::Zero(), 100);  // let the contacts settle
  const StateVector s0 = plant.Measured();
  double max_speed = 0;
  for (int i = 0; i < 10000; ++i) {
    plant.Step(InputVector::Zero());
    max_speed = std::max(max_speed, std::abs(plant.Measured()[3]));
  }
  const StateVector s = plant.Measured();
  EXPECT_LT((s.head<2>() - s0.head<2>()).norm(), 1e-3);
  EXPECT_LT(std::abs(s[2] - s0[2]), 1e-3);
  EXPECT_LT(max_speed, 1e-3);
  EXPECT_LT(std::abs(s[4]), 1e-3);
}

// Below the torque limit the speed follows a·t: within 0.03 m/s + 3% over 3 s.
TEST(DynamicPlant, SpeedFollowsConstantAccelerationCommand) {
  for (double a : {0.5, 2.0}) {
    DynamicPlant plant(DefaultModel(), StateVector::Zero());
    for (int i = 1; i <= 3000; ++i) {
      plant.Step(InputVector(a, 0));
      if (i % 250 == 0) {
        const double t = i * 1e-3, v = plant.Measured()[3];
        EXPECT_NEAR(v, a * t, 0.03 + 0.03 * a * t) << "a=" << a << " t=" << t;
      }
    }
    for (int w = 2; w < 4; ++w) EXPECT_LT(std::abs(plant.wheel_torque(w)), 5.0) << a;
    const StateVector s = plant.Measured();
    EXPECT_NEAR(s[1], 0.0, 0.01);  // straight
    EXPECT_NEAR(s[2], 0.0, 0.01);
  }
}

// Beyond the torque limit the drive saturates: the torque sits at the limit and the
// speed stays below a·t (and below what the limit allows without losses).
// The disturbance pushes the chassis: with zero input the robot is driven forward (against
// the speed loop, which holds it near d_a / k_v) and turned the disturbance's way.
TEST(DynamicPlant, DisturbanceForceAndTorqueMoveTheRobot) {
  DynamicPlant plant(DefaultModel(), StateVector::Zero());
  StepFor(&plant, InputVector::Zero(), 100);
  plant.SetDisturbance(Eigen::Vector2d(1.0, 0.0));
  StepFor(&plant, InputVector::Zero(), 2000);
  EXPECT_GT(plant.Measured()[3], 0.05);
  EXPECT_GT(plant.Measured()[0], 0.05);
  EXPECT_NEAR(plant.Measured()[2], 0.0, 1e-3);
  const double heading = plant.Measured()[2];
  plant.SetDisturbance(Eigen::Vector2d(0.0, 0.1));
  StepFor(&plant, InputVector::Zero(), 2000);
  EXPECT_GT(plant.Measured()[2] - heading, 0.02);  // counter-clockwise (0.08 rad at rest)
}

TEST(DynamicPlant, TorqueLimitCapsTheAcceleration) {
  const DynamicPlantModel model = DefaultModel();
  DynamicPlant plant(model, StateVector::Zero());
  const double a = 20.0;
  StepFor(&plant, InputVector(a, 0), 500);
  const double v = plant.Measured()[3];
  EXPECT_DOUBLE_EQ(plant.wheel_torque(2), model.dynamics.max_wheel_torque);
  EXPECT_DOUBLE_EQ(plant.wheel_torque(3), model.dynamics.max_wheel_torque);
  EXPECT_DOUBLE_EQ(plant.wheel_torque(0), 0.0);  // rear drive by default
  const double limit_accel =
      2 * model.dynamics.max_wheel_torque / model.robot.wheel_radius / model.robot.mass;
  EXPECT_LT(v, limit_accel * 0.5 * 1.01);
  EXPECT_GT(v, 0.5);
  // The reference is held at the speed (anti-windup), not at a·t = 10 m/s, and never
  // behind it: easing off must not make the robot brake.
  EXPECT_LT(plant.drive().speed_ref, v + 2.0);
  EXPECT_GE(plant.drive().speed_ref, v - 0.01);  // v at the step's start; one step adds ~6 mm/s
  StepFor(&plant, InputVector(0, 0), 200);
  EXPECT_GE(plant.Measured()[3], v - 0.1) << "braked after the saturation ended";
}

TEST(DynamicPlant, NonFiniteInputNeverReachesBullet) {
  DynamicPlant plant(DefaultModel(), StateVector::Zero());
  plant.Step(InputVector(std::nan(""), 0));
  EXPECT_FALSE(plant.Measured().allFinite());  // the runner reports a numerical failure
  EXPECT_TRUE(plant.chassis_pose().position.allFinite());
}

// A steered, moving start is a rigid turn already: no tyre slip, so the heading changes at
// once at v·tan φ / L.
TEST(DynamicPlant, SteeredStartTurnsAtTheBicycleYawRate) {
  StateVector s0 = StateVector::Zero();
  s0[3] = 1.0;
  s0[4] = 0.3;
  DynamicPlant plant(DefaultModel(), s0);
  StepFor(&plant, InputVector::Zero(), 50);
  const double rate = plant.Measured()[2] / 0.05;
  EXPECT_NEAR(rate, 1.0 * std::tan(0.3) / 0.5, 0.05);
}

// Algebraic (Kåsa) circle fit: radius of the least-squares circle through the points.
double FitRadius(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(pts.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = pts[i].x();
    A(r, 1) = pts[i].y();
    A(r, 2) = 1.0;
    b(r) = pts[i].squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return std::sqrt(c(2) + 0.25 * (c(0) * c(0) + c(1) * c(1)));
}

// At 0.3 m/s and φ = 0.3 rad the rear-axle point drives a circle of radius L / tan φ
// (1.62 m) within 5%, counter-clockwise.
TEST(DynamicPlant, ConstantSteeringAtLowSpeedTurnsWithRadiusLOverTanPhi) {
  const DynamicPlantModel model = DefaultModel();
  const double phi = 0.3, v = 0.3;
  StateVector s0 = StateVector::Zero();
  s0[3] = v;
  s0[4] = phi;
  DynamicPlant plant(model, s0);
  StepFor(&plant, InputVector::Zero(), 2000);  // settle
  std::vector<Eigen::Vector2d> pts;
  const double radius = model.robot.wheelbase / std::tan(phi);
  const long lap = std::lround(2 * std::numbers::pi * radius / v / model.dt);
  double heading_change = 0;
  double last_heading = plant.Measured()[2];
  for (long i = 0; i < lap; ++i) {
    plant.Step(InputVector::Zero());
    const StateVector s = plant.Measured();
    if (i % 50 == 0) pts.emplace_back(s[0], s[1]);
    heading_change += controllers::WrapAngle(s[2] - last_heading);
    last_heading = s[2];
  }
  EXPECT_NEAR(FitRadius(pts), radius, 0.05 * radius);
  EXPECT_GT(heading_change, 0.0);  // left turn
  EXPECT_NEAR(plant.Measured()[4], phi, 0.01);
  EXPECT_NEAR(plant.Measured()[3], v, 0.02);
}

// Static stability: at full lock and 4 m/s the demanded lateral acceleration v²·tan φ / L
// is 22 m/s². The robot tips over once friction can supply more than g·(track/2)/h_cg ≈
// 9.81·0.2/0.18 ≈ 11 m/s²; with less it slides flat. At 1 m/s (2.7 m/s²) it stays flat.
double MaxTilt(double v, double friction) {
  DynamicPlantModel model = DefaultModel();
  model.dynamics.wheel_friction = friction;  // contact friction = ground (1) × tyre
  StateVector s0 = StateVector::Zero();
  s0[3] = v;
  s0[4] = model.robot.max_steer;
  DynamicPlant plant(model, s0);
  double max_tilt = 0;
  for (int i = 0; i < 2000; ++i) {
    plant.Step(InputVector::Zero());
    max_tilt = std::max(max_tilt, plant.tilt());
  }
  return max_tilt;
}

TEST(DynamicPlant, RollsOverOnlyWhenFrictionExceedsTheTippingLimit) {
  EXPECT_LT(MaxTilt(1.0, 1.0), 0.02);
  EXPECT_LT(MaxTilt(4.0, 0.8), 0.05);                  // 7.8 m/s² of grip: slides
  EXPECT_GT(MaxTilt(4.0, 2.0), std::numbers::pi / 2);  // 19.6 m/s² of grip: rolls over
}

TEST(DynamicPlant, SteeringFollowsIntegratedOmegaUpToTheJointLimit) {
  const DynamicPlantModel model = DefaultModel();
  DynamicPlant plant(model, StateVector::Zero());
  StepFor(&plant, InputVector(0, 1.0), 300);  // steer_ref 0.3 rad
  EXPECT_NEAR(plant.drive().steer_ref, 0.3, 1e-9);
  StepFor(&plant, InputVector(0, 0), 300);
  EXPECT_NEAR(plant.Measured()[4], 0.3, 0.01);
  StepFor(&plant, InputVector(0, 5.0), 1000);  // far past the limit
  EXPECT_DOUBLE_EQ(plant.drive().steer_ref, model.robot.max_steer);
  EXPECT_LE(plant.Measured()[4], model.robot.max_steer + 0.01);
  EXPECT_GT(plant.Measured()[4], model.robot.max_steer - 0.01);
}

DynamicPlantModel WithObstacleAt(const Eigen::Vector2d& centre) {
  DynamicPlantModel m = DefaultModel();
  scene::ObstacleConfig o;
  o.name = "post";
  o.motion = scene::FixedMotion{centre};
  m.obstacles.push_back(o);
  return m;
}

// Drives straight along +x at ~1 m/s for 3 s; returns the contacts seen and, when asked,
// where the plant has the (parked) obstacle at the end.
std::vector<PlantContact> DriveInto(const DynamicPlantModel& model,
                                    Eigen::Vector2d* final_centre = nullptr) {
  StateVector s0 = StateVector::Zero();
  s0[3] = 1.0;
  DynamicPlant plant(model, s0);
  std::vector<PlantContact> seen;
  std::vector<Eigen::Vector2d> centres = {MotionStart(model.obstacles[0].motion)};
  const std::vector<Eigen::Vector2d> velocities = {Eigen::Vector2d::Zero()};
  for (int i = 0; i < 3000; ++i) {
    plant.SetObstacles(centres, velocities);
    plant.Step(InputVector::Zero());
    for (const PlantContact& c : plant.StepContacts()) seen.push_back(c);
  }
  plant.FreeObstacleCentres(&centres);
  if (final_centre) *final_centre = centres[0];
  return seen;
}

TEST(DynamicPlant, ObstacleOnThePathIsHitByTheChassisWithAnImpulse) {
  const std::vector<PlantContact> seen = DriveInto(WithObstacleAt({2.0, 0.0}));
  ASSERT_FALSE(seen.empty());
  const PlantContact& first = seen.front();
  EXPECT_EQ(first.obstacle, 0);
  EXPECT_EQ(first.robot_part, -1);  // the body's front face
  EXPECT_GT(first.impulse, 0.0);
  // On the cylinder's surface, facing the robot.
  EXPECT_NEAR(std::hypot(first.point.x() - 2.0, first.point.y()), 0.25, 0.01);
  EXPECT_LT(first.point.x(), 2.0);
}

TEST(DynamicPlant, ObstacleOneMetreOffThePathIsNotHit) {
  EXPECT_TRUE(DriveInto(WithObstacleAt({2.0, 1.0})).empty());
}

TEST(DynamicPlant, SameInputsGiveIdenticalStates) {
  StateVector s0;
  s0 << 0, 0, 0.3, 0.5, 0.1;
  DynamicPlant a(DefaultModel(), s0), b(DefaultModel(), s0);
  for (int i = 0; i < 2000; ++i) {
    const InputVector u(std::sin(i * 1e-2), std::cos(i * 3e-3));
    a.Step(u);
    b.Step(u);
  }
  const StateVector sa = a.Measured(), sb = b.Measured();
  for (int k = 0; k < 5; ++k) EXPECT_EQ(sa[k], sb[k]) << k;
}

// ---- free (massive) obstacles ----------------------------------------------------

// A free 2 kg box, 0.4 m cube, starting at `start` with velocity v0.
DynamicPlantModel WithFreeBoxAt(const Eigen::Vector2d& start, const Eigen::Vector2d& v0) {
  DynamicPlantModel m = DefaultModel();
  scene::ObstacleConfig o;
  o.name = "crate";
  o.shape.type = scene::ShapeType::kBox;
  o.shape.size = Eigen::Vector3d(0.4, 0.4, 0.4);
  if (v0.isZero()) {
    o.motion = scene::FixedMotion{start};
  } else {
    o.motion = scene::ConstantVelocityMotion{start, v0};
  }
  o.mass = 2.0;
  m.obstacles.push_back(o);
  return m;
}

// Where the plant has its free obstacle after n steps with the robot held still; the
// prescribed positions handed to SetObstacles (the motion's) are ignored for it.
Eigen::Vector2d FreeCentreAfter(DynamicPlant* plant, const DynamicPlantModel& m, long n) {
  std::vector<Eigen::Vector2d> centres = {MotionStart(m.obstacles[0].motion)};
  const std::vector<Eigen::Vector2d> velocities = {ObstacleVelocity(m.obstacles[0].motion, 0.0)};
  for (long i = 0; i < n; ++i) {
    plant->SetObstacles(centres, velocities);
    plant->Step(InputVector::Zero());
  }
  plant->FreeObstacleCentres(&centres);
  return centres[0];
}

TEST(DynamicPlant, FreeObstacleSlidesToRestAfterVSquaredOverTwoMuG) {
  const DynamicPlantModel m = WithFreeBoxAt({3.0, 0.0}, {1.0, 0.0});
  DynamicPlant plant(m, StateVector::Zero());
  const Eigen::Vector2d after1 = FreeCentreAfter(&plant, m, 1000);
  const Eigen::Vector2d after2 = FreeCentreAfter(&plant, m, 500);
  // Box–ground friction: Bullet multiplies the two coefficients (0.5 × ground 1.0).
  const double mu = 0.5 * m.dynamics.ground_friction;
  const double expected = 1.0 / (2.0 * mu * m.dynamics.gravity);  // 0.102 m
  EXPECT_NEAR(after1.x() - 3.0, expected, 0.05 * expected);
  EXPECT_NEAR(after1.y(), 0.0, 1e-4);
  EXPECT_LT((after2 - after1).norm(), 1e-4);  // and then at rest
}

TEST(DynamicPlant, FreeObstacleAtRestStaysAtRestForTenSeconds) {
  const DynamicPlantModel m = WithFreeBoxAt({3.0, 1.0}, Eigen::Vector2d::Zero());
  DynamicPlant plant(m, StateVector::Zero());
  EXPECT_LT((FreeCentreAfter(&plant, m, 10000) - Eigen::Vector2d(3.0, 1.0)).norm(), 1e-3);
}

// A crate sliding at 2 m/s would go 0.41 m; a post 0.05 m ahead of it stops it.
TEST(DynamicPlant, FreeObstacleIsStoppedByAKinematicOne) {
  DynamicPlantModel m = WithFreeBoxAt({3.0, 1.0}, {2.0, 0.0});
  scene::ObstacleConfig post;
  post.name = "post";
  const Eigen::Vector2d post_at(3.5, 1.0);  // cylinder r = 0.25: surface at x = 3.25
  post.motion = scene::FixedMotion{post_at};
  m.obstacles.push_back(post);
  DynamicPlant plant(m, StateVector::Zero());
  std::vector<Eigen::Vector2d> centres = {MotionStart(m.obstacles[0].motion), post_at};
  const std::vector<Eigen::Vector2d> velocities(2, Eigen::Vector2d::Zero());
  for (int i = 0; i < 1500; ++i) {
    plant.SetObstacles(centres, velocities);
    plant.Step(InputVector::Zero());
  }
  plant.FreeObstacleCentres(&centres);
  EXPECT_LT(centres[0].x(), 3.25 - 0.2 + 0.01);  // the crate's front face at the post
  EXPECT_GT(centres[0].x(), 3.0);
  EXPECT_EQ(centres[1], post_at);  // the post never moves
}

TEST(DynamicPlant, RobotPushesAFreeObstacleButNotAKinematicOne) {
  const auto pushed = [](bool free) {
    DynamicPlantModel m = WithFreeBoxAt({2.0, 0.0}, Eigen::Vector2d::Zero());
    if (!free) m.obstacles[0].mass = 0.0;
    Eigen::Vector2d centre;
    EXPECT_FALSE(DriveInto(m, &centre).empty()) << (free ? "free" : "kinematic");
    return centre.x() - 2.0;
  };
  EXPECT_GT(pushed(true), 0.3);  // a 2 kg crate in front of a 20 kg robot at ~1 m/s
  EXPECT_EQ(pushed(false), 0.0);
}

void ExpectRejected(DynamicPlantModel m, const std::string& fragment) {
  try {
    DynamicPlant plant(m, StateVector::Zero());
    ADD_FAILURE() << "accepted a model that should fail with: " << fragment;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// The scene's own rules (scene_validation.h), with the keys of the scene file.
TEST(DynamicPlant, RejectsImpossibleModelsNamingTheField) {
  DynamicPlantModel m = DefaultModel();
  m.dynamics.wheel_mass = 6.0;  // 4 × 6 kg > 20 kg
  ExpectRejected(m, "DynamicPlant: dynamics.wheel_mass: four wheels of 6 kg weigh 24 kg, not less "
                    "than robot.mass 20 kg");
  m = DefaultModel();
  m.robot.wheel_radius = 0.3;  // 0.6 m > wheelbase 0.5 m
  ExpectRejected(m, "robot.wheel_radius: wheel diameter 0.6 m must be shorter than the wheelbase");
  m = DefaultModel();
  m.dynamics.ground_friction = -0.1;
  ExpectRejected(m, "dynamics.ground_friction: must be >= 0, found -0.1");
  m = DefaultModel();
  m.robot.mass = 0.0;
  ExpectRejected(m, "robot.mass: must be > 0 kg, found 0 kg");
  m = DefaultModel();
  m.robot.track = 1.2;
  m.robot.max_steer = 1.2;
  ExpectRejected(m, "turns the inner front wheel past 90 degrees");
  m = DefaultModel();
  m.robot.body.rear_overhang = std::nan("");
  ExpectRejected(m, "robot.body.rear_overhang: must be a finite number, found nan");
  m = DefaultModel();
  scene::ObstacleConfig flat;
  flat.name = "flat";
  flat.shape.radius = 0.0;
  m.obstacles.push_back(flat);
  ExpectRejected(m, "obstacles[0].shape.radius: must be > 0 m, found 0 m");
  m = DefaultModel();
  m.dynamics.max_wheel_torque = 0.0;
  ExpectRejected(m, "dynamics.max_wheel_torque: must be > 0 N*m");
  m = DefaultModel();
  m.robot.body.height = 0.005;
  ExpectRejected(m, "robot.body.height: the dynamic plant's chassis needs a body larger than 0.008 m");
  m = DefaultModel();
  m.dt = 1e-7;
  ExpectRejected(m, "dt: must be >= 1e-06 s, found 1e-07 s (Bullet skips shorter steps)");
  m = WithFreeBoxAt({2, 0}, Eigen::Vector2d::Zero());
  m.obstacles[0].mass = -1.0;
  ExpectRejected(m, "obstacles[0].mass: must be >= 0 kg, found -1 kg");
  m = WithFreeBoxAt({2, 0}, Eigen::Vector2d::Zero());
  m.obstacles[0].motion = scene::CircularMotion{{2, 0}, {2, 1}, 1.0, 0.0};
  ExpectRejected(m, "obstacles[0].mass: a free body (mass > 0) takes only its start and initial velocity");
}

TEST(DynamicPlant, SetObstaclesRejectsAWrongCount) {
  DynamicPlant plant(WithObstacleAt({2, 0}), StateVector::Zero());
  EXPECT_THROW(plant.SetObstacles({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::engine
