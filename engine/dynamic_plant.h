// Dynamic plant: a Bullet rigid-body world with a ground plane, a four-wheeled robot and
// kinematic obstacle bodies. The robot is a chassis box and four round-profile wheel
// bodies: the front pair on btHinge2Constraints (spin free, suspension travel locked,
// steered by servo motors to Ackermann angles), the rear pair on btHingeConstraints;
// driven by torques on the driven wheels. Nothing of the kinematic model is integrated here: the
// state is Bullet's, and Measured() reads it back from the bodies and joints.
//
// Why btHinge2Constraint (maximal coordinates) rather than btMultiBody: it is Bullet's own
// joint for steered, spinning wheels (limits and a rate- and torque-limited servo on the
// steering axis, in one constraint), the wheels stay ordinary btRigidBody objects whose
// contacts with ground and obstacles go through the same manifolds as the chassis, and at
// a 1 ms step its joint drift is far below the millimetres that matter here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "config/config_issue.h"
#include "config/validation_proof.h"
#include "controllers/bicycle_model.h"
#include "engine/plant.h"
#include "scene/scene.h"

namespace testbed::engine {

// Everything constant about one dynamic run.
struct DynamicPlantModel {
  scene::RobotConfig robot;
  scene::DynamicsConfig dynamics;
  std::vector<scene::ObstacleConfig> obstacles;
  double dt = 0.001;  // physics step (s)
  double yaw_disturbance_time = 0.01;  // the yaw torque is I_z · yaw rate / this (s): the control period
};

// The scene's rules for what the model holds (scene_validation.h: the physics step, the
// robot, the dynamics, the obstacles); the constructor throws config::ConfigError on one.
config::MaybeIssue ValidateDynamicModel(const DynamicPlantModel& model);

// What the drive electronics integrate from the controller's (a, ω) (see Step).
struct DriveState {
  double speed_ref = 0.0;  // integrated a (m/s)
  double steer_ref = 0.0;  // integrated ω, clamped to ±φ_max (rad)
};

using controllers::kWheelCount;  // wheel order: front left, front right, rear left, rear right

class DynamicPlant final : public Plant {
 public:
  // The robot starts with its rear-axle midpoint at (x, y), heading θ, all bodies moving
  // at v along the heading (wheels rolling), front wheels at the Ackermann angles of φ,
  // wheels touching the ground. Obstacles start at their motions' start positions.
  // Throws config::ConfigError for an invalid model or a start beyond the steering limit,
  // unless given the proof that they were checked as part of their scene.
  DynamicPlant(const DynamicPlantModel& model, const controllers::StateVector& s0,
               std::optional<config::ValidationProof> proof = std::nullopt);
  ~DynamicPlant() override;
  DynamicPlant(const DynamicPlant&) = delete;
  DynamicPlant& operator=(const DynamicPlant&) = delete;

  void SetObstacles(const std::vector<Eigen::Vector2d>& centres,
                    const std::vector<Eigen::Vector2d>& velocities) override;
  // One physics step of dt. Drive mapping, at the physics rate:
  //   steer_ref ← clamp(steer_ref + ω·dt, ±φ_max); the front servos' targets are its
  //   Ackermann angles;
  //   speed_ref ← speed_ref + a·dt; total wheel force F = m_eff·(a + k_v·(speed_ref − v)),
  //   m_eff = total mass + Σ wheel inertia / r²; each of the n driven wheels gets torque
  //   F·r/n, clamped to ±max_wheel_torque, with the reaction on the chassis.
  // The disturbance acts on the chassis during each step: a force of robot.mass · its
  // acceleration along the chassis' heading, and a yaw torque I_z · its yaw rate /
  // model.yaw_disturbance_time (I_z the chassis' yaw inertia; docs/sensing.md says why).
  void SetDisturbance(const Eigen::Vector2d& disturbance) override;
  void Step(const controllers::InputVector& u) override;
  controllers::StateVector Measured() const override;
  double time() const override;
  double tilt() const override;
  bool DetectsContacts() const override { return true; }
  const std::vector<PlantContact>& StepContacts() const override;
  std::optional<controllers::RobotBodyPoses> BodyPoses() const override;
  void FreeObstacleCentres(std::vector<Eigen::Vector2d>* centres) const override;
  void FreeObstacleVelocities(std::vector<Eigen::Vector2d>* velocities) const override;

  const DriveState& drive() const;
  // Drive torque applied to wheel i during the last step (N·m, + drives forward).
  double wheel_torque(int wheel) const;
  controllers::BodyPose chassis_pose() const;
  controllers::BodyPose wheel_pose(int wheel) const;  // std::out_of_range for a bad index
  // Current steering joint angles of the front wheels (left, right) (rad).
  Eigen::Vector2d steering_angles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::engine
