#include "render/world_snapshot.h"

namespace testbed::render {

WorldSnapshot UprightSnapshot(const scene::RobotConfig& robot, double x, double y, double theta,
                              double phi) {
  WorldSnapshot w;
  w.robot = controllers::UprightBodyPoses(scene::GeometryOf(robot), x, y, theta, phi);
  return w;
}

}  // namespace testbed::render
