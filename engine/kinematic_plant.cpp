#include "engine/kinematic_plant.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

// Bicycle dynamics with the steering joint's end stop: ω pushing past ±φ_max is void.
StateVector LimitedDynamics(const KinematicPlantModel& m, const StateVector& s,
                            const InputVector& u) {
  InputVector u_eff = u;
  const double phi = s[controllers::kPhi];
  const double omega = u[controllers::kSteerRate];
  if ((phi >= m.max_steer && omega > 0) || (phi <= -m.max_steer && omega < 0)) {
    u_eff[controllers::kSteerRate] = 0.0;
  }
  return controllers::BicycleDynamics(s, u_eff, m.wheelbase);
}

void Require(bool ok, const char* what, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "KinematicPlant: " << what << " (got " << value << ")";
  throw std::invalid_argument(msg.str());
}

}  // namespace

void ValidateKinematicModel(const KinematicPlantModel& m) {
  Require(std::isfinite(m.wheelbase) && m.wheelbase > 0, "wheelbase must be > 0", m.wheelbase);
  Require(m.max_steer > 0 && m.max_steer < std::numbers::pi / 2,
          "max_steer must be in (0, pi/2)", m.max_steer);
  Require(std::isfinite(m.dt) && m.dt > 0, "dt must be > 0", m.dt);
}

void StepKinematic(const KinematicPlantModel& m, const InputVector& u,
                   KinematicPlantState* state) {
  const StateVector& s = state->s;
  const double h = m.dt;
  const StateVector k1 = LimitedDynamics(m, s, u);
  const StateVector k2 = LimitedDynamics(m, s + 0.5 * h * k1, u);
  const StateVector k3 = LimitedDynamics(m, s + 0.5 * h * k2, u);
  const StateVector k4 = LimitedDynamics(m, s + h * k3, u);
  state->s = s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  state->s[controllers::kPhi] = std::clamp(state->s[controllers::kPhi], -m.max_steer, m.max_steer);
  ++state->step;
}

KinematicPlant::KinematicPlant(const KinematicPlantModel& model, const StateVector& s0)
    : model_(model) {
  ValidateKinematicModel(model_);
  state_.s = s0;
}

}  // namespace testbed::engine
