// Ideal kinematic plant (spec "Plant"): the bicycle model integrated with classic RK4
// at dt, with the steering angle a physical joint limited to |φ| ≤ φ_max.
#pragma once

#include <optional>

#include "config/config_issue.h"
#include "config/validation_proof.h"
#include "controllers/bicycle_model.h"
#include "engine/plant.h"

namespace testbed::engine {

struct KinematicPlantModel {
  double wheelbase = 0.5;  // L (m)
  double max_steer = 0.6;  // φ_max (rad)
  double dt = 0.001;       // physics step (s)
};

struct KinematicPlantState {
  long step = 0;                                               // physics steps taken
  controllers::StateVector s = controllers::StateVector::Zero();  // (x, y, θ, v, φ)
};

// The robot's and the scene's rules for these fields (keys robot.wheelbase,
// robot.max_steer, dt); the constructor throws config::ConfigError on one.
config::MaybeIssue ValidateKinematicModel(const KinematicPlantModel& model);

// One RK4 step of dt. ω is not integrated past the steering limit (φ' = 0 there) and φ
// is clamped to [−φ_max, φ_max] afterwards. The disturbance (m/s², rad/s) is added to v̇
// and θ̇.
void StepKinematic(const KinematicPlantModel& model, const controllers::InputVector& u,
                   KinematicPlantState* state,
                   const Eigen::Vector2d& disturbance = Eigen::Vector2d::Zero());

class KinematicPlant final : public Plant {
 public:
  // Throws config::ConfigError for an invalid model, unless given the proof that it was
  // checked as part of its scene.
  KinematicPlant(const KinematicPlantModel& model, const controllers::StateVector& s0,
                 std::optional<config::ValidationProof> proof = std::nullopt);
  void SetDisturbance(const Eigen::Vector2d& disturbance) override { disturbance_ = disturbance; }
  void Step(const controllers::InputVector& u) override { StepKinematic(model_, u, &state_, disturbance_); }
  controllers::StateVector Measured() const override { return state_.s; }
  double time() const override { return static_cast<double>(state_.step) * model_.dt; }
  const KinematicPlantState& state() const { return state_; }

 private:
  KinematicPlantModel model_;
  KinematicPlantState state_;
  Eigen::Vector2d disturbance_ = Eigen::Vector2d::Zero();  // (m/s², rad/s)
};

}  // namespace testbed::engine
