#include "scene/robot_config.h"

namespace testbed::scene {

controllers::RobotGeometry GeometryOf(const RobotConfig& r) {
  return {r.wheelbase,  r.track,       r.wheel_radius,        r.body.length,
          r.body.width, r.body.height, r.body.rear_overhang};
}

controllers::InputLimits InputLimitsOf(const RobotConfig& r) {
  return {r.max_accel, r.max_steer_rate, r.max_speed, r.max_steer};
}

}  // namespace testbed::scene
