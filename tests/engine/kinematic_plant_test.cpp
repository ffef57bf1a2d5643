// The kinematic plant against closed-form motions: constant acceleration on a line, a
// circle of radius L / tan φ, RK4's fourth-order accuracy, and the steering end stop.
#include "engine/kinematic_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/valid_scene.h"

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

StateVector Simulate(const KinematicPlantModel& m, StateVector s0, const InputVector& u, double T) {
  KinematicPlantState st;
  st.s = s0;
  const long n = std::lround(T / m.dt);
  for (long i = 0; i < n; ++i) StepKinematic(m, u, &st);
  return st.s;
}

TEST(KinematicPlant, ConstantAccelerationOnALine) {
  const KinematicPlantModel m;
  const StateVector s = Simulate(m, StateVector(1, 2, 0, 0, 0), InputVector(0.8, 0), 3.0);
  EXPECT_NEAR(s[0], 1 + 0.5 * 0.8 * 9.0, 1e-12);
  EXPECT_NEAR(s[1], 2, 1e-12);
  EXPECT_NEAR(s[3], 2.4, 1e-12);
}

// A disturbance adds to v̇ and θ̇: from rest with zero input, v = d_a·t and θ = d_ω·t.
TEST(KinematicPlant, DisturbanceAddsToTheSpeedAndYawRates) {
  KinematicPlant plant(KinematicPlantModel{}, StateVector::Zero());
  plant.SetDisturbance(Eigen::Vector2d(0.4, -0.2));
  for (int i = 0; i < 2000; ++i) plant.Step(InputVector::Zero());
  const StateVector s = plant.Measured();
  EXPECT_NEAR(s[3], 0.8, 1e-12);
  EXPECT_NEAR(s[2], -0.4, 1e-12);
  EXPECT_GT(s[0], 0.0);
  EXPECT_LT(s[1], 0.0);  // heading turned clockwise while it sped up
}

TEST(KinematicPlant, ConstantSteeringDrivesACircleOfRadiusLOverTanPhi) {
  KinematicPlantModel m;
  const double phi = 0.3, v = 1.0;
  const double radius = m.wheelbase / std::tan(phi);
  const double period = 2 * std::numbers::pi * radius / v;
  m.dt = period / 4 / 2500;  // a whole number of steps to the quarter turn
  const StateVector s = Simulate(m, StateVector(0, 0, 0, v, phi), InputVector::Zero(), period / 4);
  // A quarter turn to the left from the origin heading +x: (R, R), heading π/2.
  EXPECT_NEAR(s[0], radius, 1e-6);
  EXPECT_NEAR(s[1], radius, 1e-6);
  EXPECT_NEAR(s[2], std::numbers::pi / 2, 1e-6);
}

TEST(KinematicPlant, Rk4IsFourthOrder) {
  const StateVector s0(0, 0, 0.3, 1.2, 0.1);
  const InputVector u(0.5, 0.2);
  KinematicPlantModel fine;
  fine.dt = 1e-4;
  const StateVector ref = Simulate(fine, s0, u, 1.0);
  KinematicPlantModel a, b;
  a.dt = 0.04;
  b.dt = 0.02;
  const double err_a = (Simulate(a, s0, u, 1.0) - ref).norm();
  const double err_b = (Simulate(b, s0, u, 1.0) - ref).norm();
  EXPECT_GT(err_a / err_b, 12.0);  // 16 in the limit
}

TEST(KinematicPlant, SteeringStopsAtTheLimitAndCanLeaveIt) {
  const KinematicPlantModel m;
  KinematicPlantState st;
  for (int i = 0; i < 2000; ++i) StepKinematic(m, InputVector(0, 1.0), &st);
  EXPECT_EQ(st.s[4], m.max_steer);
  for (int i = 0; i < 100; ++i) StepKinematic(m, InputVector(0, -1.0), &st);
  EXPECT_NEAR(st.s[4], m.max_steer - 0.1, 1e-9);
}

// The scene's bounds of robot.wheelbase, robot.max_steer and dt, with their keys.
TEST(KinematicPlant, BadModelIsRejectedWithTheValue) {
  const auto rejected = [](const KinematicPlantModel& m) {
    try {
      KinematicPlant plant(m, StateVector::Zero());
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  KinematicPlantModel m;
  m.dt = -0.001;
  EXPECT_EQ(rejected(m), "KinematicPlant: dt: must be >= 1e-06 s, found -0.001 s (Bullet skips shorter steps)");
  m = {};
  m.max_steer = 1.6;
  EXPECT_EQ(rejected(m),
            "KinematicPlant: robot.max_steer: must be < pi/2 rad (tan phi is singular there), found 1.6 rad");
  m = {};
  m.wheelbase = 0;
  EXPECT_EQ(rejected(m), "KinematicPlant: robot.wheelbase: must be > 0 m, found 0 m");
}

// Validate once: given the proof that its scene was checked, the plant does not check its
// model again (here a model no scene could hold, to show that the check is skipped).
TEST(KinematicPlant, TheProofOfAValidSceneSkipsTheCheck) {
  scene::Scene s;
  s.goal.position = {1, 1};
  const scene::ValidScene valid(s);
  KinematicPlantModel m;
  m.wheelbase = 0;
  EXPECT_NO_THROW(KinematicPlant(m, StateVector::Zero(), valid.proof()));
  EXPECT_THROW(KinematicPlant(m, StateVector::Zero()), config::ConfigError);
}

TEST(KinematicPlant, StateCanBeCopiedAndReplayed) {
  const KinematicPlantModel m;
  KinematicPlantState a;
  a.s = StateVector(0, 0, 0.2, 1.0, 0.1);
  for (int i = 0; i < 100; ++i) StepKinematic(m, InputVector(0.3, 0.1), &a);
  KinematicPlantState b = a;
  for (int i = 0; i < 100; ++i) {
    StepKinematic(m, InputVector(0.3, -0.1), &a);
    StepKinematic(m, InputVector(0.3, -0.1), &b);
  }
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.step, 200);
}

}  // namespace
}  // namespace testbed::engine
