#include "engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "controllers/control_stack.h"
#include "engine/collision_world.h"
#include "engine/divergence.h"
#include "engine/dynamic_plant.h"
#include "engine/kinematic_plant.h"
#include "engine/obstacle_motion.h"
#include "engine/sensing_model.h"

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

// ValidateTiming has checked that the ratio is a whole number.
long StepsPerControl(const scene::Scene& scene) { return std::lround(scene.control_period / scene.dt); }

// The time of physics step k (s). When dt is a whole number of nanoseconds, k·dt rounded
// to the nanosecond: 1791 steps of 1 ms are then 1.791 s (the double nearest to it), not
// k·dt's 1.7910000000000001, and times print as written.
double StepTime(long k, double dt) {
  const double t = static_cast<double>(k) * dt;
  const double dt_ns = dt * 1e9;
  if (std::abs(dt_ns - std::round(dt_ns)) > 1e-6 * dt_ns) return t;
  return std::round(t * 1e9) / 1e9;
}

void ObstaclePositions(const scene::Scene& scene, double t, std::vector<Eigen::Vector2d>* out) {
  out->resize(scene.obstacles.size());
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    (*out)[i] = ObstaclePosition(scene.obstacles[i].motion, t);
  }
}

void ObstacleVelocities(const scene::Scene& scene, double t, std::vector<Eigen::Vector2d>* out) {
  out->resize(scene.obstacles.size());
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    (*out)[i] = ObstacleVelocity(scene.obstacles[i].motion, t);
  }
}

// Clamps u to the robot's input limits; returns whether anything was clipped.
bool Saturate(const scene::RobotConfig& robot, InputVector* u) {
  const InputVector before = *u;
  (*u)[0] = std::clamp((*u)[0], -robot.max_accel, robot.max_accel);
  (*u)[1] = std::clamp((*u)[1], -robot.max_steer_rate, robot.max_steer_rate);
  return *u != before;
}

// What the controller is given every control step besides the measurements.
controllers::Observation ObservationTemplate(const scene::Scene& scene) {
  controllers::Observation obs;
  obs.goal = scene.goal.position;
  obs.goal_tolerance = scene.goal.tolerance;
  obs.robot = scene::GeometryOf(scene.robot);
  obs.limits = scene::InputLimitsOf(scene.robot);
  obs.control_period = scene.control_period;
  for (const scene::ObstacleConfig& o : scene.obstacles) {
    controllers::ObstacleObservation ob;
    ob.footprint = scene::FootprintOf(o.shape);
    obs.obstacles.push_back(ob);
  }
  return obs;
}

// The scene's controller stack around `law` (or the scene's own law, built now: a plug-in
// that no longer loads fails the run, as a compute error does).
controllers::ControlStack Stack(const scene::ValidScene& valid, std::shared_ptr<const controllers::Controller> law) {
  const scene::Scene& scene = valid;
  const controllers::StackSetting setting{scene.robot.wheelbase, scene::InputLimitsOf(scene.robot),
                                          scene.control_period};
  try {
    return controllers::MakeControlStack(scene.controller, setting, valid.proof(), std::move(law));
  } catch (const config::ConfigError& e) {
    // Only a plug-in's loading can fail a checked scene's law; anything else is a bug.
    if (!std::holds_alternative<controllers::PluginConfig>(scene.controller.law)) throw;
    throw controllers::LawError(std::string("cannot build the controller: ") + e.what());
  }
}

}  // namespace

// Everything that changes during a run, kept together so the loop stays small.
struct RunState {
  std::unique_ptr<Plant> plant;
  const controllers::ControlStack controller;
  std::unique_ptr<controllers::ControllerState> controller_state;
  controllers::Observation observation;
  CollisionWorld world;
  MetricsAccumulator metrics;
  std::vector<Eigen::Vector2d> obstacles;
  std::vector<Eigen::Vector2d> obstacle_velocities;
  InputVector applied = InputVector::Zero();
  std::optional<SensingModel> sensing;  // with a sensing block only: otherwise the truth is shown
  SensingState sensing_state;
  std::vector<controllers::ObstacleFootprint> footprints;
  RunResult result;
  double min_clearance;

  RunState(const scene::ValidScene& valid, std::shared_ptr<const controllers::Controller> law)
      : RunState(valid, *valid, std::move(law)) {}
  // What a run builds from its scene; nothing checks its part again (valid.proof()).
  RunState(const scene::ValidScene& valid, const scene::Scene& scene, std::shared_ptr<const controllers::Controller> law)
      : plant(MakePlant(valid)),
        controller(Stack(valid, std::move(law))),
        controller_state(controller.MakeState()),
        observation(ObservationTemplate(scene)),
        world(scene.robot, scene.obstacles, valid.proof()),
        metrics(scene),
        min_clearance(std::numeric_limits<double>::infinity()) {
    for (const controllers::ObstacleObservation& ob : observation.obstacles) footprints.push_back(ob.footprint);
    if (scene::HasSensing(scene.sensing)) {
      sensing.emplace(scene.sensing, static_cast<std::uint64_t>(scene.seed), scene.control_period,
                      scene.obstacles.size());
      sensing_state = sensing->MakeState();
    }
  }
};

namespace {

// The robot's state and the obstacles' centres at time t (after a physics step, or the
// start); why the run has diverged, if it has (then nothing else may see them).
std::optional<std::string> UpdatePoses(const scene::Scene& scene, double t, RunState* rs) {
  if (auto why = RobotDivergence(rs->plant->Measured(), scene.robot.max_speed)) return why;
  ObstaclePositions(scene, t, &rs->obstacles);
  rs->plant->FreeObstacleCentres(&rs->obstacles);
  return ObstacleDivergence(rs->obstacles, scene.obstacles);
}

// Collision detection and clearance at the current poses (time t, from UpdatePoses);
// returns true on any contact. A plant that detects contacts itself reports those of its
// last step instead (poses at that step's start, t_contacts); clearance is always the
// collision world's.
bool SenseContacts(double t, double t_contacts, RunState* rs) {
  const StateVector s = rs->plant->Measured();
  rs->world.SetPoses(Eigen::Vector3d(s[controllers::kX], s[controllers::kY], s[controllers::kTheta]), rs->obstacles);
  bool hit = false;
  if (rs->plant->DetectsContacts()) {
    for (const PlantContact& c : rs->plant->StepContacts()) rs->metrics.OnContact(t_contacts, c);
    hit = !rs->plant->StepContacts().empty();
  } else {
    // Only first contacts are recorded, so once every obstacle has been hit, Bullet's
    // narrow phase (costly while shapes overlap) has nothing left to tell.
    const std::vector<PlantContact> contacts =
        rs->metrics.AllObstaclesHit() ? std::vector<PlantContact>{} : rs->world.Contacts();
    for (const PlantContact& c : contacts) rs->metrics.OnContact(t, c);
    hit = !contacts.empty();
  }
  const double clearance = rs->world.MinClearance(rs->min_clearance);
  if (clearance < rs->min_clearance) {
    rs->min_clearance = clearance;
    rs->metrics.OnClearance(t, clearance);
  }
  return hit;
}

// The observation at control step j, time t: the measured state, the obstacle centres
// and velocities (prescribed, or the free bodies' own), or what the sensing model makes of
// them (then also recorded in *sample).
const controllers::Observation& Observe(const scene::Scene& scene, long j, double t, RunState* rs,
                                        ControlSample* sample) {
  controllers::Observation& obs = rs->observation;
  obs.time = t;
  obs.state = rs->plant->Measured();
  ObstacleVelocities(scene, t, &rs->obstacle_velocities);
  rs->plant->FreeObstacleVelocities(&rs->obstacle_velocities);
  if (rs->sensing) {
    sample->sensing.emplace();
    rs->sensing->Observe(j, t, obs.state, rs->obstacles, rs->obstacle_velocities, rs->footprints,
                         &rs->sensing_state, &obs, &*sample->sensing);
    return obs;
  }
  for (size_t i = 0; i < obs.obstacles.size(); ++i) {
    obs.obstacles[i].centre = rs->obstacles[i];
    obs.obstacles[i].velocity = rs->obstacle_velocities[i];
  }
  return obs;
}

// What the trajectory records of the poses at time t: the measured state, the obstacle
// centres and their clearances.
ControlSample PoseSample(double t, const RunState& rs) {
  ControlSample sample;
  sample.time = t;
  sample.state = rs.plant->Measured();
  sample.obstacles = rs.obstacles;
  sample.clearances.resize(rs.obstacles.size());
  for (size_t i = 0; i < rs.obstacles.size(); ++i) sample.clearances[i] = rs.world.Clearance(static_cast<int>(i));
  return sample;
}

// Control step j at time t up to the law: the poses, and the observation
// (rs->observation) the law is about to be given.
ControlSample BeginControl(const scene::Scene& scene, long j, double t, RunState* rs) {
  ControlSample sample = PoseSample(t, *rs);
  Observe(scene, j, t, rs, &sample);
  return sample;
}

// The rest of the control step: the law (and filters) on the observation, saturation,
// delay, the metrics and the trajectory's row.
void EndControl(const scene::Scene& scene, double t, RunState* rs, ControlSample sample, RunObserver* observer) {
  controllers::ControlOutput out = rs->controller.Compute(rs->observation, rs->controller_state.get());
  sample.commanded = out.u;
  sample.applied = out.u;
  const bool saturated = scene.robot.saturate_inputs && Saturate(scene.robot, &sample.applied);
  sample.law_values = std::move(out.step_values);
  sample.nominal = out.u_nominal;
  sample.filter = out.filter;
  rs->metrics.OnControl(sample.commanded, saturated, out.warm_solve);
  rs->metrics.OnFilter(t, out.filter);
  if (rs->sensing) {
    sample.applied = rs->sensing->Delay(sample.applied, &rs->sensing_state);
    rs->metrics.OnSensing(sample.state, sample.obstacles, rs->obstacle_velocities, *sample.sensing);
  }
  rs->applied = sample.applied;
  if (observer) observer->OnControlStep(sample);
  rs->result.trajectory.push_back(std::move(sample));
}

// The run's end at time t = duration: the poses, with no input (none is computed there).
ControlSample EndSample(double t, const RunState& rs) {
  ControlSample s = PoseSample(t, rs);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.commanded = s.applied = s.nominal = controllers::InputVector(nan, nan);
  return s;
}

// The state at time t (after a physics step, or the start) to the observer.
void Show(RunObserver* observer, double t, const StateVector& s, const RunState& rs) {
  if (!observer) return;
  observer->OnPhysicsStep(t, s, rs.obstacles);
  if (observer->WantsBodyPoses()) {
    if (const auto poses = rs.plant->BodyPoses()) observer->OnBodyPoses(t, *poses);
  }
}

// The metrics, with the law's run values, and the trajectory's law columns.
void FinishRun(RunState* rs) {
  rs->result.law_columns = rs->controller.Diagnostics().step;
  rs->result.metrics =
      rs->metrics.Finish(rs->controller.Diagnostics().run, rs->controller.RunValues(*rs->controller_state));
}

}  // namespace

std::unique_ptr<Plant> MakePlant(const scene::ValidScene& valid) {
  const scene::Scene& scene = *valid;
  switch (scene.plant) {
    case scene::PlantType::kKinematic:
      return std::make_unique<KinematicPlant>(
          KinematicPlantModel{scene.robot.wheelbase, scene.robot.max_steer, scene.dt}, scene.start, valid.proof());
    case scene::PlantType::kDynamic:
      return std::make_unique<DynamicPlant>(
          DynamicPlantModel{scene.robot, scene.dynamics, scene.obstacles, scene.dt, scene.control_period},
          scene.start, valid.proof());
  }
  throw std::invalid_argument("MakePlant: unknown plant type " +
                              std::to_string(static_cast<int>(scene.plant)));
}

RunResult RunScene(const scene::Scene& scene, RunObserver* observer) {
  return RunScene(scene::ValidScene(scene, "RunScene"), observer);
}

Simulation::Simulation(const scene::ValidScene& valid, RunObserver* observer,
                       std::shared_ptr<const controllers::Controller> law)
    : valid_(valid),
      observer_(observer),
      rs_(std::make_unique<RunState>(valid, std::move(law))),
      per_control_(StepsPerControl(*valid)),
      total_steps_(std::lround(valid->duration / valid->dt)) {
  rs_->result.trajectory.reserve(static_cast<size_t>(total_steps_ / per_control_ + 1));
  if (auto why = UpdatePoses(*valid_, 0.0, rs_.get())) {  // an obstacle's motion, at once
    rs_->metrics.OnNumericalFailure(0.0, *why);
    ended_ = true;
    return;
  }
  hit_ = SenseContacts(0.0, 0.0, rs_.get());
  rs_->metrics.OnState(0.0, rs_->plant->Measured(), rs_->applied);
  Show(observer_, 0.0, rs_->plant->Measured(), *rs_);
  Advance();
}

Simulation::~Simulation() = default;

const controllers::Observation* Simulation::Pending() const { return ended_ ? nullptr : &rs_->observation; }

const controllers::Observation& Simulation::LastObservation() const { return rs_->observation; }

double Simulation::time() const { return StepTime(k_, valid_->dt); }

controllers::StateVector Simulation::State() const { return rs_->plant->Measured(); }

const RunMetrics& Simulation::MetricsSoFar() const { return rs_->metrics.SoFar(); }

// One physics step k from the applied input; false when the run has diverged (reported).
bool Simulation::PhysicsStep() {
  const scene::Scene& scene = *valid_;
  RunState& rs = *rs_;
  const double t = StepTime(k_, scene.dt);
  if (rs.sensing) rs.plant->SetDisturbance(rs.sensing->Disturbance(k_));
  ObstacleVelocities(scene, t, &rs.obstacle_velocities);
  rs.plant->SetObstacles(rs.obstacles, rs.obstacle_velocities);
  rs.plant->Step(rs.applied);
  ++k_;
  const double t_next = StepTime(k_, scene.dt);
  if (auto why = UpdatePoses(scene, t_next, &rs)) {
    rs.metrics.OnNumericalFailure(t_next, *why);
    return false;
  }
  const StateVector s = rs.plant->Measured();
  hit_ = SenseContacts(t_next, t, &rs);
  rs.metrics.OnState(t_next, s, rs.applied);
  rs.metrics.OnTilt(t_next, rs.plant->tilt());
  Show(observer_, t_next, s, rs);
  return true;
}

void Simulation::Advance() {
  const scene::Scene& scene = *valid_;
  while (true) {
    if (k_ >= total_steps_) {
      rs_->result.end = EndSample(StepTime(k_, scene.dt), *rs_);
      break;
    }
    if (hit_ && scene.stop_on_collision) {
      rs_->metrics.OnCollisionStop();
      break;
    }
    if (k_ % per_control_ == 0) {
      pending_ = BeginControl(scene, k_ / per_control_, StepTime(k_, scene.dt), rs_.get());
      if (observer_) observer_->OnObservation(rs_->observation);
      return;
    }
    if (!PhysicsStep()) break;
  }
  ended_ = true;
}

void Simulation::Control() {
  if (ended_) throw std::logic_error("Simulation::Control: the run has ended");
  try {
    EndControl(*valid_, StepTime(k_, valid_->dt), rs_.get(), std::move(pending_), observer_);
  } catch (...) {
    ended_ = true;  // the law failed: the run ends here (pending_ is spent)
    throw;
  }
  if (!PhysicsStep()) {
    ended_ = true;
    return;
  }
  Advance();
}

RunResult Simulation::Finish() {
  if (finished_) throw std::logic_error("Simulation::Finish: called twice");
  finished_ = true;
  if (!ended_) rs_->metrics.OnEndedEarly();
  ended_ = true;
  FinishRun(rs_.get());
  return std::move(rs_->result);
}

RunResult RunScene(const scene::ValidScene& valid, RunObserver* observer,
                   std::shared_ptr<const controllers::Controller> law) {
  Simulation simulation(valid, observer, std::move(law));
  while (simulation.Pending()) simulation.Control();
  return simulation.Finish();
}

}  // namespace testbed::engine
