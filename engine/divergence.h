// When a run has diverged: the robot's state or an obstacle's centre is non-finite or
// beyond any meaningful range (|x|, |y| > 1e6 m, |v| > 1e3 · max_speed). The runner stops
// such a run there and reports it as a numerical failure, so that no output holds NaN or
// inf, or astronomic numbers, without the metrics saying why.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "controllers/bicycle_model.h"
#include "scene/obstacle_config.h"

namespace testbed::engine {

inline constexpr double kDivergedPosition = 1e6;    // m, |x| or |y|
inline constexpr double kDivergedSpeedFactor = 1e3;  // |v| / max_speed

// Why the robot's state `s` counts as diverged, or nothing. `max_speed` in m/s.
std::optional<std::string> RobotDivergence(const controllers::StateVector& s, double max_speed);

// Why an obstacle's centre (m) counts as diverged, or nothing.
std::optional<std::string> ObstacleDivergence(const std::vector<Eigen::Vector2d>& centres,
                                              const std::vector<scene::ObstacleConfig>& obstacles);

}  // namespace testbed::engine
