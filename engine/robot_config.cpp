#include "engine/robot_config.h"

namespace testbed::engine {

controllers::RobotGeometry GeometryOf(const RobotConfig& r) {
  return {r.wheelbase,  r.track,       r.wheel_radius,        r.body.length,
          r.body.width, r.body.height, r.body.rear_overhang};
}

}  // namespace testbed::engine
