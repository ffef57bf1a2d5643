// The robot's actuation and state limits as the controllers see them (a scene's
// robot.max_accel, max_steer_rate, max_speed, max_steer): what a safety filter enforces
// and what `admissible` checks.
#pragma once

namespace testbed::controllers {

struct InputLimits {
  double max_accel = 5.0;       // |a| (m/s²)
  double max_steer_rate = 5.0;  // |ω| (rad/s)
  double max_speed = 3.0;       // |v| (m/s)
  double max_steer = 0.6;       // |φ|, the steering end-stop (rad)
};

}  // namespace testbed::controllers
