#include "engine/sensing_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/counter_rng.h"
#include "math/random_variates.h"

namespace testbed::engine {
namespace {

using controllers::InputVector;
using controllers::StateVector;

// Draws per (source, obstacle, step): room for eight normals of two draws each.
constexpr std::uint64_t kDrawsPerStep = 16;

math::CounterRng StreamAt(std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step,
                          int index) {
  const std::uint64_t stream = (static_cast<std::uint64_t>(source) << 32) | obstacle;
  return math::CounterRng(seed, stream, step * kDrawsPerStep + 2 * static_cast<std::uint64_t>(index));
}

// σ·z for a standard normal z, without a draw when σ = 0 (so that the value is exact).
double Scaled(double sigma, std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step,
              int index) {
  return sigma == 0.0 ? 0.0 : sigma * StandardNormal(seed, source, obstacle, step, index);
}

// The angle of `rel` from the heading θ, in (−π, π].
double Bearing(const Eigen::Vector2d& rel, double theta) {
  return std::remainder(std::atan2(rel.y(), rel.x()) - theta, 2.0 * std::numbers::pi);
}

// The measurements of one sensing step arrive: each obstacle's track takes its status
// and, when it was measured, its values.
void Arrive(const SensingState::Taken& taken, std::vector<SensingState::Track>* tracks) {
  for (size_t i = 0; i < tracks->size(); ++i) {
    SensingState::Track& track = (*tracks)[i];
    const SensingState::Measurement& m = taken.obstacles[i];
    track.latest = m.status;
    if (m.status != MeasurementStatus::kMeasured) continue;
    track.measured = true;
    track.centre = m.centre;
    track.velocity = m.velocity;
    track.time = taken.time;
  }
}

}  // namespace

double StandardNormal(std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step, int index) {
  math::CounterRng rng = StreamAt(seed, source, obstacle, step, index);
  return math::Normal(&rng, 0.0, 1.0);
}

double UnitUniform(std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step) {
  math::CounterRng rng = StreamAt(seed, source, obstacle, step, 0);
  return rng.NextUnit();
}

SensingModel::SensingModel(const scene::SensingConfig& config, std::uint64_t seed, double control_period,
                           size_t obstacles)
    : config_(config),
      seed_(seed),
      obstacles_(obstacles),
      obstacle_latency_(scene::ControlPeriods(config.obstacles.latency, control_period)),
      obstacle_period_(scene::ControlPeriods(config.obstacles.period.value_or(control_period), control_period)),
      state_latency_(scene::ControlPeriods(config.state.latency, control_period)),
      input_delay_(scene::ControlPeriods(config.actuation.input_delay, control_period)) {}

SensingState SensingModel::MakeState() const {
  SensingState state;
  state.tracks.resize(obstacles_);
  return state;
}

SensingState::Taken SensingModel::Measure(long j, double t, const StateVector& s,
                                          const std::vector<Eigen::Vector2d>& centres,
                                          const std::vector<Eigen::Vector2d>& velocities) const {
  const scene::ObstacleSensingConfig& c = config_.obstacles;
  const Eigen::Vector2d axle(s[controllers::kX], s[controllers::kY]);
  const bool all_round = c.field_of_view >= 2.0 * std::numbers::pi;
  const auto step = static_cast<std::uint64_t>(j);
  SensingState::Taken taken{j, t, std::vector<SensingState::Measurement>(centres.size())};
  for (size_t i = 0; i < centres.size(); ++i) {
    SensingState::Measurement& m = taken.obstacles[i];
    const auto id = static_cast<std::uint32_t>(i);
    const Eigen::Vector2d rel = centres[i] - axle;
    if (c.range && rel.norm() > *c.range) {
      m.status = MeasurementStatus::kOutOfRange;
    } else if (!all_round && rel.squaredNorm() > 0.0 &&
               std::abs(Bearing(rel, s[controllers::kTheta])) > 0.5 * c.field_of_view) {
      m.status = MeasurementStatus::kOutOfView;
    } else if (c.dropout > 0.0 && UnitUniform(seed_, NoiseSource::kDropout, id, step) < c.dropout) {
      m.status = MeasurementStatus::kDropped;
    } else {
      m.centre = centres[i] + c.position_bias +
                 Eigen::Vector2d(Scaled(c.position_std, seed_, NoiseSource::kObstaclePosition, id, step, 0),
                                 Scaled(c.position_std, seed_, NoiseSource::kObstaclePosition, id, step, 1));
      m.velocity = velocities[i] + c.velocity_bias +
                   Eigen::Vector2d(Scaled(c.velocity_std, seed_, NoiseSource::kObstacleVelocity, id, step, 0),
                                   Scaled(c.velocity_std, seed_, NoiseSource::kObstacleVelocity, id, step, 1));
    }
  }
  return taken;
}

StateVector SensingModel::MeasureState(long j, const StateVector& s) const {
  StateVector out = s;
  for (int c = 0; c < 5; ++c) {
    out[c] += Scaled(config_.state.noise_std[c], seed_, NoiseSource::kState, 0, static_cast<std::uint64_t>(j), c);
  }
  return out;
}

void SensingModel::Observe(long j, double t, const StateVector& s, const std::vector<Eigen::Vector2d>& centres,
                           const std::vector<Eigen::Vector2d>& velocities,
                           const std::vector<controllers::ObstacleFootprint>& footprints, SensingState* state,
                           controllers::Observation* obs, SensingSample* sample) const {
  sample->taken.clear();
  if (j % obstacle_period_ == 0) {
    state->in_flight.push_back(Measure(j, t, s, centres, velocities));
    for (const SensingState::Measurement& m : state->in_flight.back().obstacles) sample->taken.push_back(m.status);
  }
  // The measurement taken latency ago has arrived; before that, the t = 0 one.
  const long arrived = std::max(j - obstacle_latency_, 0L);
  while (!state->in_flight.empty() && state->in_flight.front().step <= arrived) {
    Arrive(state->in_flight.front(), &state->tracks);
    state->in_flight.pop_front();
  }

  state->states.push_back(MeasureState(j, s));
  while (static_cast<long>(state->states.size()) > state_latency_ + 1) state->states.pop_front();
  obs->state = state->states.front();
  sample->state = obs->state;

  obs->obstacles.clear();
  sample->obstacles.assign(state->tracks.size(), ShownObstacle{});
  for (size_t i = 0; i < state->tracks.size(); ++i) {
    const SensingState::Track& track = state->tracks[i];
    const bool in_sight = track.latest != MeasurementStatus::kOutOfRange && track.latest != MeasurementStatus::kOutOfView;
    if (!track.measured || !in_sight) continue;
    ShownObstacle& shown = sample->obstacles[i];
    shown.present = true;
    shown.fresh = track.latest == MeasurementStatus::kMeasured;
    shown.age = t - track.time;
    shown.velocity = track.velocity;
    shown.centre = track.centre;
    if (!shown.fresh && config_.obstacles.on_dropout == scene::DropoutPolicy::kExtrapolate) {
      shown.centre += track.velocity * shown.age;
    }
    controllers::ObstacleObservation ob;
    ob.centre = shown.centre;
    ob.velocity = shown.velocity;
    ob.footprint = footprints[i];
    ob.seen = shown.fresh;
    ob.age = shown.age;
    obs->obstacles.push_back(ob);
  }
}

InputVector SensingModel::Delay(const InputVector& command, SensingState* state) const {
  state->commands.push_back(command);
  if (static_cast<long>(state->commands.size()) <= input_delay_) return InputVector::Zero();
  const InputVector u = state->commands.front();
  state->commands.pop_front();
  return u;
}

Eigen::Vector2d SensingModel::Disturbance(long k) const {
  const scene::DisturbanceConfig& d = config_.actuation.disturbance;
  const auto step = static_cast<std::uint64_t>(k);
  return {d.accel + Scaled(d.accel_std, seed_, NoiseSource::kDisturbanceAccel, 0, step, 0),
          d.yaw_rate + Scaled(d.yaw_rate_std, seed_, NoiseSource::kDisturbanceYawRate, 0, step, 0)};
}

}  // namespace testbed::engine
