#include "render/world_snapshot.h"

namespace testbed::render {

WorldSnapshot UprightSnapshot(const engine::RobotConfig& robot, double x, double y, double theta,
                              double phi) {
  WorldSnapshot w;
  w.robot = controllers::UprightBodyPoses(engine::GeometryOf(robot), x, y, theta, phi);
  return w;
}

}  // namespace testbed::render
