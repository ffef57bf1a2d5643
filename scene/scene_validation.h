// The rules of a scene, one function per configuration. Each returns the first problem:
// the keys to blame (paths from the scene's root, e.g. "robot.max_steer") and a message.
// The loader maps the key to FILE:LINE:COLUMN; the plants, the collision world and the
// runner call the same functions on what they are given and throw config::ConfigError.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "config/config_issue.h"
#include "scene/scene.h"

namespace testbed::scene {

// A name that becomes part of file and column names: non-empty, `A–Z a–z 0–9 _ . -`.
config::MaybeIssue ValidateName(const std::string& name, const std::string& key);

// A scene's name, which names its output directory: a name as above that
// common::ReservedNameProblem also accepts (no leading '.', no suffix of the testbed's
// hidden directories).
config::MaybeIssue ValidateSceneName(const std::string& name, const std::string& key);

// duration and dt (> 0), control_period a whole multiple of dt (relative tolerance 1e-9).
config::MaybeIssue ValidateTiming(double duration, double dt, double control_period);
// dt > 0 alone, for a plant that has no control period.
config::MaybeIssue ValidatePhysicsStep(double dt);

// Bounds, a body longer than its rear overhang, wheels that can exist (apart front to
// rear and left to right, narrower than their diameter, inside the body's length, the
// inner front wheel short of 90° at full lock).
config::MaybeIssue ValidateRobot(const RobotConfig& robot);

// What the dynamic plant needs besides ValidateRobot: the bounds of `dynamics`, four
// wheels lighter than the robot (the chassis gets the rest) and a body larger than twice
// its rounded edges. (Its physics step, ≥ 1 µs, is every plant's: the scene's dt range.)
config::MaybeIssue ValidateDynamics(const DynamicsConfig& dynamics, const RobotConfig& robot);

// The start state: finite, |φ| ≤ robot.max_steer.
config::MaybeIssue ValidateStart(const controllers::StateVector& start, const RobotConfig& robot);

// One obstacle at `index` of the scene's list: name, shape and motion bounds, a circle of
// non-zero radius, a path of non-zero length, increasing times, a free body's motion.
config::MaybeIssue ValidateObstacle(const ObstacleConfig& obstacle, size_t index);

// Every obstacle, and no two with the same name.
config::MaybeIssue ValidateObstacles(const std::vector<ObstacleConfig>& obstacles);

// Every rule of the scene, the cross-block ones included (the dynamic robot when the plant
// is dynamic, the controller for the robot's wheelbase).
config::MaybeIssue ValidateScene(const Scene& scene);

}  // namespace testbed::scene
