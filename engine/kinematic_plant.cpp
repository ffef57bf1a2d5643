#include "engine/kinematic_plant.h"

#include <algorithm>
#include <cmath>

#include "scene/scene_schema.h"
#include "scene/scene_validation.h"

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

// Bicycle dynamics with the steering joint's end stop: ω pushing past ±φ_max is void.
StateVector LimitedDynamics(const KinematicPlantModel& m, const StateVector& s,
                            const InputVector& u, const Eigen::Vector2d& disturbance) {
  InputVector u_eff = u;
  const double phi = s[controllers::kPhi];
  const double omega = u[controllers::kSteerRate];
  if ((phi >= m.max_steer && omega > 0) || (phi <= -m.max_steer && omega < 0)) {
    u_eff[controllers::kSteerRate] = 0.0;
  }
  StateVector ds = controllers::BicycleDynamics(s, u_eff, m.wheelbase);
  if (disturbance.x() != 0.0 || disturbance.y() != 0.0) {  // skipped at zero: bit for bit as without
    ds[controllers::kV] += disturbance.x();
    ds[controllers::kTheta] += disturbance.y();
  }
  return ds;
}


}  // namespace

config::MaybeIssue ValidateKinematicModel(const KinematicPlantModel& m) {
  // The robot's declared bounds of these two fields, and the scene's of dt.
  scene::RobotConfig robot;
  robot.wheelbase = m.wheelbase;
  robot.max_steer = m.max_steer;
  for (const char* key : {"wheelbase", "max_steer"}) {
    const config::MaybeIssue issue = SchemaOf(config::Tag<scene::RobotConfig>{}).CheckKey(key, robot);
    if (issue) return config::Prefixed("robot", issue);
  }
  return scene::ValidatePhysicsStep(m.dt);
}

void StepKinematic(const KinematicPlantModel& m, const InputVector& u,
                   KinematicPlantState* state, const Eigen::Vector2d& d) {
  const StateVector& s = state->s;
  const double h = m.dt;
  const StateVector k1 = LimitedDynamics(m, s, u, d);
  const StateVector k2 = LimitedDynamics(m, s + 0.5 * h * k1, u, d);
  const StateVector k3 = LimitedDynamics(m, s + 0.5 * h * k2, u, d);
  const StateVector k4 = LimitedDynamics(m, s + h * k3, u, d);
  state->s = s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  state->s[controllers::kPhi] = std::clamp(state->s[controllers::kPhi], -m.max_steer, m.max_steer);
  ++state->step;
}

KinematicPlant::KinematicPlant(const KinematicPlantModel& model, const StateVector& s0,
                               std::optional<config::ValidationProof> proof)
    : model_(model) {
  if (!proof) config::ThrowIfIssue("KinematicPlant", ValidateKinematicModel(model_));
  state_.s = s0;
}

}  // namespace testbed::engine
