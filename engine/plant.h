// The plant interface: what turns the controller's (a, ω) into motion, one physics step
// at a time, and what the controller measures back. The kinematic plant implements it
// now; the Bullet dynamic plant slots in behind the same interface.
#pragma once

#include "controllers/bicycle_model.h"

namespace testbed::engine {

class Plant {
 public:
  virtual ~Plant() = default;
  // Advances one physics step dt with the input held constant.
  virtual void Step(const controllers::InputVector& u) = 0;
  // The state the controller sees: (x, y) of the rear-axle midpoint (m), yaw (rad),
  // longitudinal speed (m/s), bicycle-equivalent steering angle (rad).
  virtual controllers::StateVector Measured() const = 0;
  // Simulated time since the start (s).
  virtual double time() const = 0;
};

}  // namespace testbed::engine
