#include "scene/scene_validation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "common/output_names.h"
#include "controllers/cbf_barrier.h"
#include "scene/scene_limits.h"
#include "scene/scene_schema.h"

namespace testbed::scene {
namespace {

using config::Issue;
using config::MaybeIssue;
using config::Prefixed;
using config::Tag;

std::string Num(double v) { return config::MessageNumber(v); }

std::string WithUnit(double v, std::string_view unit) { return Num(v) + " " + std::string(unit); }

// Wheels that cannot exist: front and rear wheels overlapping, left and right wheels
// overlapping, a tyre wider than its diameter, wheels larger than the body, the inner
// front wheel turned past 90 degrees.
MaybeIssue CheckWheels(const RobotConfig& r) {
  if (!(2 * r.wheel_radius < r.wheelbase)) {
    return Issue(std::vector<std::string>{"robot.wheel_radius", "robot.wheelbase"},
                 "wheel diameter " + WithUnit(2 * r.wheel_radius, "m") +
                     " must be shorter than the wheelbase " + WithUnit(r.wheelbase, "m") +
                     " (front and rear wheels would overlap)");
  }
  if (!(r.wheel_width < r.track)) {
    return Issue(std::vector<std::string>{"robot.wheel_width", "robot.track"},
                 "wheel_width = " + WithUnit(r.wheel_width, "m") + " must be narrower than the track " +
                     WithUnit(r.track, "m") + " (left and right wheels would overlap)");
  }
  if (!(r.wheel_width < 2 * r.wheel_radius)) {
    return Issue(std::vector<std::string>{"robot.wheel_width", "robot.wheel_radius"},
                 "wheel_width = " + WithUnit(r.wheel_width, "m") +
                     " must be less than the wheel diameter " + WithUnit(2 * r.wheel_radius, "m"));
  }
  if (!(0.5 * r.track * std::tan(r.max_steer) < r.wheelbase)) {
    return Issue(std::vector<std::string>{"robot.max_steer", "robot.track"},
                 "max_steer = " + WithUnit(r.max_steer, "rad") +
                     " turns the inner front wheel past 90 degrees: track/2 * tan(max_steer) must be "
                     "less than the wheelbase " + WithUnit(r.wheelbase, "m"));
  }
  if (!(2 * r.wheel_radius < r.body.length)) {
    return Issue(std::vector<std::string>{"robot.wheel_radius", "robot.body.length", "robot.body"},
                 "wheel_radius = " + WithUnit(r.wheel_radius, "m") +
                     " is larger than the body: the diameter must be shorter than body.length " +
                     WithUnit(r.body.length, "m"));
  }
  return std::nullopt;
}

// Rules of each motion beyond its bounds; keys relative to the motion.
MaybeIssue CheckMotion(const FixedMotion&) { return std::nullopt; }
MaybeIssue CheckMotion(const ConstantVelocityMotion&) { return std::nullopt; }
MaybeIssue CheckMotion(const ConstantAccelerationMotion&) { return std::nullopt; }

MaybeIssue CheckMotion(const CircularMotion& m) {
  if ((m.start - m.centre).norm() == 0.0) {
    return Issue("centre", "centre coincides with start, so the circle has radius 0; the radius is "
                           "|start - centre| (m)");
  }
  return std::nullopt;
}

MaybeIssue CheckMotion(const WaypointsMotion& m) {
  if (m.waypoints.empty()) return Issue("waypoints", "expected at least one [x, y] point after start (m)");
  double length = 0.0;
  Eigen::Vector2d previous = m.start;
  for (const Eigen::Vector2d& p : m.waypoints) {
    length += (p - previous).norm();
    previous = p;
  }
  // A path of zero length has no duration to traverse at any speed.
  if (length == 0.0) return Issue("waypoints", "the path from start through all waypoints has zero length");
  return std::nullopt;
}

MaybeIssue CheckMotion(const TimedWaypointsMotion& m) {
  if (m.waypoints.empty()) return Issue("waypoints", "expected at least one [t, x, y] point (s, m, m)");
  if (m.waypoints.front()[0] < 0) {
    return Issue("waypoints[0][0]", "the first time must be >= 0 s, found " + WithUnit(m.waypoints.front()[0], "s"));
  }
  for (size_t i = 1; i < m.waypoints.size(); ++i) {
    if (!(m.waypoints[i][0] > m.waypoints[i - 1][0])) {
      return Issue(config::IndexKey(config::IndexKey("waypoints", i), 0),
                   "time " + WithUnit(m.waypoints[i][0], "s") + " is not after the previous point's " +
                       WithUnit(m.waypoints[i - 1][0], "s") + "; times must increase strictly");
    }
  }
  for (size_t i = 0; i < m.waypoints.size(); ++i) {
    for (int c : {1, 2}) {
      const std::string key = config::IndexKey(config::IndexKey("waypoints", i), static_cast<size_t>(c));
      if (MaybeIssue issue = config::CheckRange(m.waypoints[i][c], kCoordinateRange, "m", key)) return issue;
    }
  }
  return std::nullopt;
}

}  // namespace

MaybeIssue ValidateName(const std::string& name, const std::string& key) {
  if (name == "." || name == "..") {
    return Issue(key, "name '" + name + "' is not a name (it would make the output directory its parent)");
  }
  if (name.size() > kMaxNameBytes) {
    return Issue(key, "name is " + std::to_string(name.size()) + " bytes long; at most " +
                          std::to_string(kMaxNameBytes) + " (it names output directories and columns)");
  }
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return std::isalnum(c) || c == '_' || c == '.' || c == '-';
  });
  if (ok) return std::nullopt;
  return Issue(key, "name " + config::Quoted(name) + " must be non-empty and use only letters, digits, '_', '.' "
                    "and '-' (it becomes part of output file and column names)");
}

MaybeIssue ValidateSceneName(const std::string& name, const std::string& key) {
  if (MaybeIssue issue = ValidateName(name, key)) return issue;
  const std::string problem = common::ReservedNameProblem(name);
  if (problem.empty()) return std::nullopt;
  return Issue(key, "name " + config::Quoted(name) + " " + problem + "; it names the output directory");
}

MaybeIssue ValidatePhysicsStep(double dt) {
  Scene probe;
  probe.dt = dt;
  return SchemaOf(Tag<Scene>{}).CheckKey("dt", probe);
}

MaybeIssue ValidateTiming(double duration, double dt, double control_period) {
  Scene probe;
  probe.duration = duration;
  probe.dt = dt;
  probe.control_period = control_period;
  for (const char* key : {"duration", "dt", "control_period"}) {
    if (MaybeIssue issue = SchemaOf(Tag<Scene>{}).CheckKey(key, probe)) return issue;
  }
  const std::vector<std::string> blame = {"control_period", "dt"};
  const std::string period = "control_period = " + WithUnit(control_period, "s");
  if (control_period < dt * (1.0 - kWholeMultipleTolerance)) {
    return Issue(blame, period + " is shorter than dt = " + WithUnit(dt, "s") +
                            "; it must be a whole multiple of dt");
  }
  const double ratio = control_period / dt;
  if (!IsWholeRatio(ratio)) {
    return Issue(blame, period + " is not a whole multiple of dt = " + WithUnit(dt, "s") + " (ratio " +
                            Num(ratio) + ")");
  }
  const double steps = duration / dt;
  if (steps > kMaxPhysicsSteps) {
    return Issue(std::vector<std::string>{"duration", "dt"},
                 "duration / dt = " + Num(steps) + " physics steps; at most " + Num(kMaxPhysicsSteps) +
                     " (a longer run would not fit in memory)");
  }
  if (!IsWholeRatio(steps)) {
    return Issue(std::vector<std::string>{"duration", "dt"},
                 "duration = " + WithUnit(duration, "s") + " is not a whole multiple of dt = " +
                     WithUnit(dt, "s") + " (ratio " + Num(steps) + ")");
  }
  return std::nullopt;
}

MaybeIssue ValidateRobot(const RobotConfig& robot) {
  if (MaybeIssue issue = Prefixed("robot", SchemaOf(Tag<RobotConfig>{}).Check(robot))) return issue;
  if (robot.body.rear_overhang >= robot.body.length) {
    return Issue(std::vector<std::string>{"robot.body.rear_overhang", "robot.body.length", "robot.body"},
                 "rear_overhang = " + WithUnit(robot.body.rear_overhang, "m") +
                     " must be shorter than the body length " + WithUnit(robot.body.length, "m"));
  }
  return CheckWheels(robot);
}

MaybeIssue ValidateDynamics(const DynamicsConfig& d, const RobotConfig& robot) {
  if (MaybeIssue issue = Prefixed("dynamics", SchemaOf(Tag<DynamicsConfig>{}).Check(d))) return issue;
  if (!(4 * d.wheel_mass < robot.mass)) {
    return Issue(std::vector<std::string>{"dynamics.wheel_mass", "robot.mass", "dynamics"},
                 "four wheels of " + WithUnit(d.wheel_mass, "kg") + " weigh " +
                     WithUnit(4 * d.wheel_mass, "kg") + ", not less than robot.mass " +
                     WithUnit(robot.mass, "kg") + " (the chassis would have no mass)");
  }
  for (const auto& [key, size] : {std::pair{"length", robot.body.length}, {"width", robot.body.width},
                                  {"height", robot.body.height}}) {
    if (!(size > 4 * kChassisMargin)) {
      return Issue(std::vector<std::string>{config::ChildKey("robot.body", key), "robot.body"},
                   "the dynamic plant's chassis needs a body larger than " +
                       WithUnit(4 * kChassisMargin, "m") + " (twice its rounded edges), found " +
                       WithUnit(size, "m"));
    }
  }
  return std::nullopt;
}

MaybeIssue ValidateStart(const controllers::StateVector& start, const RobotConfig& robot) {
  if (!start.allFinite()) return Issue("start", "the start state must be finite");
  if (MaybeIssue issue = Prefixed("start", StartSchema().Check(start))) return issue;
  const double phi = std::abs(start[controllers::kPhi]);
  if (phi > robot.max_steer) {
    return Issue(std::vector<std::string>{"start.phi", "robot.max_steer"},
                 "|phi| = " + WithUnit(phi, "rad") + " exceeds the steering limit robot.max_steer = " +
                     WithUnit(robot.max_steer, "rad"));
  }
  return std::nullopt;
}

MaybeIssue ValidateObstacle(const ObstacleConfig& o, size_t index) {
  const std::string at = config::IndexKey("obstacles", index);
  if (MaybeIssue issue = ValidateName(o.name, config::ChildKey(at, "name"))) return issue;
  if (MaybeIssue issue = Prefixed(at, SchemaOf(Tag<ObstacleConfig>{}).Check(o))) return issue;
  const MaybeIssue motion = std::visit([](const auto& m) { return CheckMotion(m); }, o.motion);
  if (MaybeIssue issue = Prefixed(config::ChildKey(at, "motion"), motion)) return issue;
  const bool keeps_start_and_velocity =
      std::holds_alternative<FixedMotion>(o.motion) || std::holds_alternative<ConstantVelocityMotion>(o.motion);
  if (o.mass > 0 && !keeps_start_and_velocity) {
    return Issue(config::ChildKey(at, "mass"),
                 "a free body (mass > 0) takes only its start and initial velocity from its motion, "
                 "so the motion must be fixed or constant_velocity, found " +
                     std::string(MotionName(o.motion)));
  }
  return std::nullopt;
}

MaybeIssue ValidateObstacles(const std::vector<ObstacleConfig>& obstacles) {
  if (obstacles.size() > kMaxObstacles) {
    return Issue("obstacles", std::to_string(obstacles.size()) + " obstacles; a scene may have at most " +
                                  std::to_string(kMaxObstacles));
  }
  std::unordered_map<std::string_view, size_t> first_of;  // name -> first index (linear, not quadratic)
  first_of.reserve(obstacles.size());
  for (size_t i = 0; i < obstacles.size(); ++i) {
    if (MaybeIssue issue = ValidateObstacle(obstacles[i], i)) return issue;
    const auto [it, fresh] = first_of.emplace(obstacles[i].name, i);
    if (!fresh) {
      const size_t j = it->second;
      const std::string at = config::IndexKey("obstacles", i);
      return Issue(std::vector<std::string>{config::ChildKey(at, "name"), at},
                   "obstacle name " + config::Quoted(obstacles[i].name) + " is already used by " +
                       config::IndexKey("obstacles", j) +
                       "; names must be unique (an obstacle without a name is named obstacle<N>, "
                       "N its 1-based position)");
    }
  }
  return std::nullopt;
}

namespace {

// The CBF filter bounds a box by the disc through its corners: a long box would block far
// more than itself (a 4:1 box's disc has 3.3 times its area), so longer ones are refused.
constexpr double kMaxFilterBoxAspect = 4.0;

MaybeIssue ValidateSafetyFilterScene(const Scene& s) {
  const std::string at = "controller.safety_filter";
  if (MaybeIssue issue = Prefixed(at, controllers::ValidateSafetyFilter(s.controller.safety_filter, s.control_period))) {
    // The period rule is between two keys: blame control_period when limit_gain was not set.
    if (issue->key() == config::ChildKey(at, "limit_gain")) issue->keys.push_back("control_period");
    return issue;
  }
  if (!std::holds_alternative<controllers::CbfFilterConfig>(s.controller.safety_filter)) {
    if (!s.expect.filter_slack) return std::nullopt;
    return Issue(std::vector<std::string>{"expect.filter_slack"},
                 "expect.filter_slack needs a safety filter, and controller.safety_filter is none");
  }
  const double offset = controllers::RobotDiscOf(GeometryOf(s.robot)).offset;
  if (!(offset > 0.0)) {
    return Issue(std::vector<std::string>{"robot.body.rear_overhang", config::ChildKey(at, "type")},
                 "the cbf safety filter keeps apart a disc centred on the body box, which must lie ahead of "
                 "the rear axle (body.length / 2 - rear_overhang = " +
                     WithUnit(offset, "m") +
                     " here): on the axle steering no longer enters the barrier rows and the filter can only brake");
  }
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const ShapeConfig& shape = s.obstacles[i].shape;
    if (shape.type != ShapeType::kBox) continue;
    const double aspect = shape.size.head<2>().maxCoeff() / shape.size.head<2>().minCoeff();
    if (aspect <= kMaxFilterBoxAspect) continue;
    return Issue(std::vector<std::string>{config::ChildKey(config::IndexKey("obstacles", i), "shape.size"),
                                          config::ChildKey(at, "type")},
                 "the cbf safety filter bounds a box by the disc through its corners, and this box is " +
                     config::MessageNumber(aspect) + " times longer than wide (at most " +
                     config::MessageNumber(kMaxFilterBoxAspect) +
                     " is supported: the disc would block far more than the box); split it into shorter boxes");
  }
  return std::nullopt;
}

}  // namespace

MaybeIssue ValidateScene(const Scene& s) {
  // The top level's own fields first (nested blocks below, each by its function).
  if (MaybeIssue issue = SchemaOf(Tag<Scene>{}).Check(s, false)) return issue;
  if (MaybeIssue issue = ValidateSceneName(s.name, "name")) return issue;
  if (MaybeIssue issue = ValidateTiming(s.duration, s.dt, s.control_period)) return issue;
  if (MaybeIssue issue = ValidateRobot(s.robot)) return issue;
  const MaybeIssue dynamics = s.plant == PlantType::kDynamic
                                  ? ValidateDynamics(s.dynamics, s.robot)
                                  : Prefixed("dynamics", SchemaOf(Tag<DynamicsConfig>{}).Check(s.dynamics));
  if (dynamics) return dynamics;
  if (MaybeIssue issue = ValidateStart(s.start, s.robot)) return issue;
  if (MaybeIssue issue = Prefixed("goal", SchemaOf(Tag<GoalConfig>{}).Check(s.goal))) return issue;
  if (MaybeIssue issue = ValidateObstacles(s.obstacles)) return issue;
  if (MaybeIssue issue = Prefixed("controller", controllers::ValidateController(s.controller, s.robot.wheelbase))) {
    return issue;
  }
  if (MaybeIssue issue = ValidateSafetyFilterScene(s)) return issue;
  if (s.expect.max_riccati_failures && !controllers::WeightsOf(s.controller.law)) {
    return Issue(std::vector<std::string>{"expect.max_riccati_failures", "controller.type"},
                 "expect.max_riccati_failures needs a law that solves a Riccati equation (sdre, lqr), and "
                 "controller.type is " + std::string(controllers::LawName(s.controller.law)));
  }
  if (MaybeIssue issue = Prefixed("sensing", ValidateSensing(s.sensing, s.control_period))) return issue;
  if (MaybeIssue issue = Prefixed("output", SchemaOf(Tag<OutputConfig>{}).Check(s.output, false))) return issue;
  if (MaybeIssue issue = Prefixed("output.render", config::ValidateRenderOutput(s.output.render))) return issue;
  if (MaybeIssue issue = Prefixed("output.plots", ValidatePlotOutput(s.output.plots))) return issue;
  return Prefixed("expect", SchemaOf(Tag<ExpectConfig>{}).Check(s.expect));
}

}  // namespace testbed::scene
