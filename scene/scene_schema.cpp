#include "scene/scene_schema.h"

#include <numbers>

#include "scene/scene_limits.h"

namespace testbed::scene {
namespace {

using config::kAtLeastOne;
using config::kNonNegative;
using config::kPositive;
using config::MapSchema;
using config::Tag;

// 0 < φ_max < π/2.
constexpr config::Range kSteerLimit{0.0, true, std::numbers::pi / 2, true, "pi/2",
                                    "tan phi is singular there"};

template <class S>
using Getter = typename MapSchema<S>::template Getter<double>;

// Components of a vector as map keys.
Getter<controllers::StateVector> StateComponent(int i) {
  return [i](controllers::StateVector& s) -> double& { return s[i]; };
}

Getter<GoalConfig> GoalCoordinate(int i) {
  return [i](GoalConfig& g) -> double& { return g.position[i]; };
}

}  // namespace

const MapSchema<BodyConfig>& SchemaOf(Tag<BodyConfig>) {
  using B = BodyConfig;
  static const MapSchema<B> schema = MapSchema<B>()
      .Field("length", &B::length, {.unit = "m", .range = kPositive, .doc = "along the heading"})
      .Field("width", &B::width, {.unit = "m", .range = kPositive})
      .Field("height", &B::height, {.unit = "m", .range = kPositive})
      .Field("rear_overhang", &B::rear_overhang,
             {.unit = "m", .range = kNonNegative,
              .doc = "rear face of the body behind the rear axle; < `length`"});
  return schema;
}

const MapSchema<RobotConfig>& SchemaOf(Tag<RobotConfig>) {
  using R = RobotConfig;
  static const MapSchema<R> schema = MapSchema<R>()
      .Field("wheelbase", &R::wheelbase,
             {.unit = "m", .range = kPositive,
              .doc = "rear to front axle, `L` of the model (also the controller's `L`)"})
      .Field("track", &R::track,
             {.unit = "m", .range = kPositive, .doc = "distance between left and right wheels"})
      .Field("wheel_radius", &R::wheel_radius, {.unit = "m", .range = kPositive})
      .Field("wheel_width", &R::wheel_width, {.unit = "m", .range = kPositive})
      .Field("mass", &R::mass, {.unit = "kg", .range = kPositive})
      .Field("max_steer", &R::max_steer,
             {.unit = "rad", .range = kSteerLimit, .doc = "steering joint limit `|φ| ≤ φ_max`"})
      .Field("max_speed", &R::max_speed,
             {.unit = "m/s", .range = kPositive, .doc = "`|v|` limit for `admissible`"})
      .Field("max_accel", &R::max_accel,
             {.unit = "m/s^2", .range = kPositive, .doc = "`|a|` limit for `admissible` and saturation"})
      .Field("max_steer_rate", &R::max_steer_rate,
             {.unit = "rad/s", .range = kPositive, .doc = "`|ω|` limit for `admissible` and saturation"})
      .Field("saturate_inputs", &R::saturate_inputs,
             {.doc = "clamp `(a, ω)` to the limits above before the plant"})
      .Field("body", &R::body, {.doc = "the body box used for collisions"})
      .Field("chassis_mesh", &R::chassis_mesh,
             {.doc = "rendering only: a mesh drawn instead of `assets/chassis.obj` (see below)",
              .path = true, .default_doc = "the project's"})
      .Field("wheel_mesh", &R::wheel_mesh,
             {.doc = "rendering only: a mesh drawn instead of `assets/wheel.obj` (see below)",
              .path = true, .default_doc = "the project's"});
  return schema;
}

const MapSchema<DynamicsConfig>& SchemaOf(Tag<DynamicsConfig>) {
  using D = DynamicsConfig;
  static const MapSchema<D> schema = MapSchema<D>()
      .Field("gravity", &D::gravity, {.unit = "m/s^2", .range = kPositive})
      .Field("wheel_mass", &D::wheel_mass,
             {.unit = "kg", .range = kPositive,
              .doc = "each wheel; `4·wheel_mass < robot.mass` (the chassis gets the rest)"})
      .Field("ground_friction", &D::ground_friction,
             {.range = kNonNegative, .doc = "Coulomb coefficient of the ground"})
      .Field("wheel_friction", &D::wheel_friction,
             {.range = kNonNegative,
              .doc = "of the tyres (and the chassis); a contact uses the product of the two"})
      .Field("drive", &D::drive, {.doc = "driven wheels"})
      .Field("max_wheel_torque", &D::max_wheel_torque,
             {.unit = "N*m", .range = kPositive, .doc = "torque limit per driven wheel"})
      .Field("speed_gain", &D::speed_gain,
             {.unit = "1/s", .range = kNonNegative,
              .doc = "`k_v` of the speed loop (force per speed error, per unit mass)"})
      .Field("steer_rate", &D::steer_rate,
             {.unit = "rad/s", .range = kPositive, .doc = "steering servo speed limit"})
      .Field("steer_torque", &D::steer_torque,
             {.unit = "N*m", .range = kPositive, .doc = "steering servo torque limit"})
      .Field("solver_iterations", &D::solver_iterations,
             {.range = kAtLeastOne, .doc = "Bullet's constraint-solver iterations per step (its default)"});
  return schema;
}

const MapSchema<controllers::StateVector>& StartSchema() {
  using controllers::StateVector;
  static const MapSchema<StateVector> schema = MapSchema<StateVector>()
      .Field<double>("x", StateComponent(controllers::kX),
                     {.unit = "m", .range = kCoordinateRange, .doc = "initial x of the rear-axle midpoint", .required = true})
      .Field<double>("y", StateComponent(controllers::kY),
                     {.unit = "m", .range = kCoordinateRange, .doc = "initial y of the rear-axle midpoint", .required = true})
      .Field<double>("theta", StateComponent(controllers::kTheta), {.unit = "rad", .doc = "heading"})
      .Field<double>("v", StateComponent(controllers::kV), {.unit = "m/s", .range = kSpeedRange, .doc = "speed"})
      .Field<double>("phi", StateComponent(controllers::kPhi),
                     {.unit = "rad", .doc = "steering angle, `|phi| ≤ robot.max_steer`"});
  return schema;
}

const MapSchema<GoalConfig>& SchemaOf(Tag<GoalConfig>) {
  static const MapSchema<GoalConfig> schema = MapSchema<GoalConfig>()
      .Field<double>("x", GoalCoordinate(0), {.unit = "m", .range = kCoordinateRange, .doc = "goal x (`x_d`)", .required = true})
      .Field<double>("y", GoalCoordinate(1), {.unit = "m", .range = kCoordinateRange, .doc = "goal y (`y_d`)", .required = true})
      .Field("tolerance", &GoalConfig::tolerance,
             {.unit = "m", .range = kPositive, .doc = "\"reached\" means `ρ < tolerance`"});
  return schema;
}

const MapSchema<ShapeConfig>& SchemaOf(Tag<ShapeConfig>) {
  using S = ShapeConfig;
  static const MapSchema<S> schema = MapSchema<S>()
      .Field("type", &S::type, {.doc = "the shape; keys of another shape type are errors"})
      .Field("radius", &S::radius,
             {.unit = "m", .range = kPositive, .when_key = "type", .when = {"cylinder", "sphere"}})
      .Field("height", &S::height,
             {.unit = "m", .range = kPositive, .doc = "upright, axis along z",
              .when_key = "type", .when = {"cylinder"}})
      .Field("size", &S::size,
             {.unit = "m", .range = kPositive, .doc = "full extents", .shape = "[sx, sy, sz]",
              .when_key = "type", .when = {"box"}})
      .Field("yaw", &S::yaw, {.unit = "rad", .doc = "about z", .when_key = "type", .when = {"box"}})
      .Field("mesh", &S::mesh,
             {.doc = "rendering only: a mesh drawn instead of the project's (see below)",
              .path = true, .default_doc = "the project's"});
  return schema;
}

const MapSchema<FixedMotion>& SchemaOf(Tag<FixedMotion>) {
  static const MapSchema<FixedMotion> schema = MapSchema<FixedMotion>()
      .Field("start", &FixedMotion::start,
             {.unit = "m", .range = kCoordinateRange, .doc = "position at t = 0", .required = true, .shape = "[x, y]"});
  return schema;
}

const MapSchema<ConstantVelocityMotion>& SchemaOf(Tag<ConstantVelocityMotion>) {
  using M = ConstantVelocityMotion;
  static const MapSchema<M> schema = MapSchema<M>()
      .Field("start", &M::start, {.unit = "m", .range = kCoordinateRange, .doc = "position at t = 0", .required = true, .shape = "[x, y]"})
      .Field("velocity", &M::velocity,
             {.unit = "m/s", .range = kSpeedRange, .doc = "`p(t) = start + velocity·t`", .required = true, .shape = "[vx, vy]"});
  return schema;
}

const MapSchema<ConstantAccelerationMotion>& SchemaOf(Tag<ConstantAccelerationMotion>) {
  using M = ConstantAccelerationMotion;
  static const MapSchema<M> schema = MapSchema<M>()
      .Field("start", &M::start, {.unit = "m", .range = kCoordinateRange, .doc = "position at t = 0", .required = true, .shape = "[x, y]"})
      .Field("velocity", &M::velocity, {.unit = "m/s", .range = kSpeedRange, .doc = "velocity at t = 0", .shape = "[vx, vy]"})
      .Field("acceleration", &M::acceleration,
             {.unit = "m/s^2", .range = kAccelerationRange, .doc = "`p(t) = start + velocity·t + ½·acceleration·t²`",
              .required = true, .shape = "[ax, ay]"});
  return schema;
}

const MapSchema<CircularMotion>& SchemaOf(Tag<CircularMotion>) {
  using M = CircularMotion;
  static const MapSchema<M> schema = MapSchema<M>()
      .Field("start", &M::start, {.unit = "m", .range = kCoordinateRange, .doc = "position at t = 0", .required = true, .shape = "[x, y]"})
      .Field("centre", &M::centre,
             {.unit = "m", .range = kCoordinateRange,
              .doc = "of the circle; must differ from `start` (the radius is `|start − centre|`)",
              .required = true, .shape = "[cx, cy]"})
      .Field("angular_rate", &M::angular_rate,
             {.unit = "rad/s", .doc = "ω0 at t = 0, counter-clockwise positive", .required = true})
      .Field("angular_acceleration", &M::angular_acceleration,
             {.unit = "rad/s^2", .doc = "α = dω/dt: angle `ω0·t + ½·α·t²`"});
  return schema;
}

const MapSchema<WaypointsMotion>& SchemaOf(Tag<WaypointsMotion>) {
  using M = WaypointsMotion;
  static const MapSchema<M> schema = MapSchema<M>()
      .Field("start", &M::start, {.unit = "m", .range = kCoordinateRange, .doc = "position at t = 0", .required = true, .shape = "[x, y]"})
      .Field("waypoints", &M::waypoints,
             {.unit = "m", .range = kCoordinateRange, .doc = "the path after `start`: at least one point, non-zero length",
              .required = true, .shape = "[x, y]", .items = "[x, y] points"})
      .Field("speed", &M::speed,
             {.unit = "m/s", .range = kPathSpeedRange, .doc = "constant path speed", .required = true})
      .Field("loop", &M::loop,
             {.doc = "after the last point, back to `start` and repeat (else stop there)"});
  return schema;
}

const MapSchema<TimedWaypointsMotion>& SchemaOf(Tag<TimedWaypointsMotion>) {
  using M = TimedWaypointsMotion;
  static const MapSchema<M> schema = MapSchema<M>()
      .Field("waypoints", &M::waypoints,
             {.unit = "s, m, m",
              .doc = "arrival time and position of each point: at least one, times ≥ 0 and strictly "
                     "increasing; linear in between, at the first point before its time, at the last after",
              .required = true, .shape = "[t, x, y]", .items = "[t, x, y] points"});
  return schema;
}

const MapSchema<MotionConfig>& SchemaOf(Tag<MotionConfig>) {
  static const MapSchema<MotionConfig> schema = MapSchema<MotionConfig>()
      .Variant<MotionConfig>("type", [](MotionConfig& m) -> MotionConfig& { return m; },
                             {.what = "motion type",
                              .doc = "how the centre moves; keys of another motion type are errors",
                              .required = true});
  return schema;
}

const MapSchema<ObstacleConfig>& SchemaOf(Tag<ObstacleConfig>) {
  using O = ObstacleConfig;
  static const MapSchema<O> schema = MapSchema<O>()
      .Field("name", &O::name,
             {.doc = "only `A–Z a–z 0–9 _ . -` (it names trajectory.csv columns); unique among the "
                     "scene's obstacles, default names included",
              .default_doc = "`obstacle1`, `obstacle2`, … (1-based position in the list)"})
      .Field("shape", &O::shape, {.doc = "upright cylinder, radius 0.25 m, height 1 m by default"})
      .Field("motion", &O::motion,
             {.doc = "how the obstacle moves, e.g. {type: fixed, start: [x, y]}", .required = true})
      .Field("mass", &O::mass,
             {.unit = "kg", .range = kNonNegative,
              .doc = "0: immovable; > 0: a free body on the dynamic plant (see below)"});
  return schema;
}

const MapSchema<OutputConfig>& SchemaOf(Tag<OutputConfig>) {
  using O = OutputConfig;
  static const MapSchema<O> schema = MapSchema<O>()
      .Field("trajectory", &O::trajectory, {.doc = "write `trajectory.csv`"})
      .Field("plots", &O::plots,
             {.doc = "`run` and `compare` draw `plots/` with gnuplot: `true`, `false`, or a map",
              .scalar_key = "enabled"})
      .Field("render", &O::render, {.doc = "frames and video of `run` (and of both runs of `compare`)"});
  return schema;
}

const MapSchema<ExpectConfig>& SchemaOf(Tag<ExpectConfig>) {
  using E = ExpectConfig;
  static const MapSchema<E> schema = MapSchema<E>()
      .Field("collision", &E::collision, {.doc = "passes when a collision happened (`true`) / did not (`false`)"})
      .Field("reach_within", &E::reach_within,
             {.unit = "s", .range = kPositive, .doc = "passes when `reach_time` exists and is ≤ this"})
      .Field("min_clearance_above", &E::min_clearance_above,
             {.unit = "m", .doc = "passes when `min_clearance` ≥ this (may be negative)"})
      .Field("final_error_below", &E::final_error_below,
             {.unit = "m", .range = kNonNegative, .doc = "passes when `final_error` ≤ this"})
      .Field("max_riccati_failures", &E::max_riccati_failures,
             {.range = {0.0, false}, .doc = "passes when `riccati_failures` ≤ this (sdre and lqr only)"})
      .Field("admissible", &E::admissible, {.doc = "passes when `admissible` equals this"})
      .Field("filter_slack", &E::filter_slack,
             {.doc = "passes when the safety filter needed its slack (`true`) / never did (`false`); "
                     "needs `controller.safety_filter`"});
  return schema;
}

const MapSchema<Scene>& SchemaOf(Tag<Scene>) {
  static const MapSchema<Scene> schema = MapSchema<Scene>()
      .Field("name", &Scene::name,
             {.doc = "a short identifier used in output names; only `A–Z a–z 0–9 _ . -`", .required = true})
      .Field("description", &Scene::description, {.doc = "free text"})
      .Field("duration", &Scene::duration,
             {.unit = "s", .range = kDurationRange,
              .doc = "simulated time: a whole multiple of `dt` (relative tolerance 1e-9), at most 1e8 physics steps"})
      .Field("dt", &Scene::dt, {.unit = "s", .range = kPhysicsStepRange, .doc = "physics step"})
      .Field("control_period", &Scene::control_period,
             {.unit = "s", .range = kPositive,
              .doc = "≥ `dt` and a whole multiple of `dt` (relative tolerance 1e-9); the controller "
                     "output is held in between"})
      .Field("stop_on_collision", &Scene::stop_on_collision, {.doc = "end the run at the first contact"})
      .Field("plant", &Scene::plant,
             {.doc = "ideal bicycle model (RK4), or the Bullet four-wheeled robot; `--plant` overrides it"})
      .Field("seed", &Scene::seed,
             {.range = kNonNegative,
              .doc = "at most 2^63 − 1; the one source of the run's random draws (the `sensing` noise); a sweep sets it per run",
              .omit_default = true})
      .Field("robot", &Scene::robot, {.doc = "see below"})
      .Field("dynamics", &Scene::dynamics,
             {.doc = "physics of the dynamic plant (ignored by the kinematic one)"})
      .Map("start", &Scene::start, StartSchema(),
           {.doc = "initial state {x, y, theta, v, phi}", .required = true})
      .Field("goal", &Scene::goal, {.doc = "goal point {x, y, tolerance}", .required = true})
      .Field("obstacles", &Scene::obstacles, {.doc = "see below", .items = "obstacles"})
      .Field("controller", &Scene::controller, {.doc = "see below"})
      .Field("sensing", &Scene::sensing,
             {.doc = "imperfect sensing and actuation, all off by default (see below, docs/sensing.md)",
              .omit_default = true})
      .Field(kOutputKey, &Scene::output, {.doc = "see below"})
      .Field("expect", &Scene::expect, {.doc = "assertions of `testbed check`; none by default"});
  return schema;
}

}  // namespace testbed::scene
