#include "engine/divergence.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace testbed::engine {
namespace {

std::string Num(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace

std::optional<std::string> RobotDivergence(const controllers::StateVector& s, double max_speed) {
  if (!s.allFinite()) return "non-finite plant state";
  const double reach = std::max(std::abs(s[controllers::kX]), std::abs(s[controllers::kY]));
  if (reach > kDivergedPosition) {
    return "diverged: the robot is at (" + Num(s[controllers::kX]) + ", " + Num(s[controllers::kY]) +
           ") m, beyond " + Num(kDivergedPosition) + " m";
  }
  if (std::abs(s[controllers::kV]) > kDivergedSpeedFactor * max_speed) {
    return "diverged: the robot's speed is " + Num(s[controllers::kV]) + " m/s, beyond " +
           Num(kDivergedSpeedFactor) + " x max_speed";
  }
  return std::nullopt;
}

std::optional<std::string> ObstacleDivergence(const std::vector<Eigen::Vector2d>& centres,
                                              const std::vector<scene::ObstacleConfig>& obstacles) {
  for (size_t i = 0; i < centres.size() && i < obstacles.size(); ++i) {
    const Eigen::Vector2d& c = centres[i];
    if (!c.allFinite()) return "obstacle '" + obstacles[i].name + "' has a non-finite centre";
    if (c.cwiseAbs().maxCoeff() > kDivergedPosition) {
      return "diverged: obstacle '" + obstacles[i].name + "' is at (" + Num(c.x()) + ", " + Num(c.y()) +
             ") m, beyond " + Num(kDivergedPosition) + " m";
    }
  }
  return std::nullopt;
}

}  // namespace testbed::engine
