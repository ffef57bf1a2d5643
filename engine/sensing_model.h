// What a run's imperfect sensors and actuators do (the scene's `sensing` block): turns the
// true state and obstacle motions of each control step into what the controller is shown
// (noisy, biased, range- and view-limited, dropped, late), delays the commands and draws
// the disturbance of each physics step. Every draw is a pure function of (seed, source,
// obstacle, step): no draw depends on another source, the call order or the controller.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/observation.h"
#include "engine/sensing_sample.h"
#include "scene/sensing_config.h"

namespace testbed::engine {

// The independent random sources; a draw's stream is (source, obstacle).
enum class NoiseSource : std::uint32_t {
  kObstaclePosition = 1,
  kObstacleVelocity = 2,
  kDropout = 3,
  kState = 4,
  kDisturbanceAccel = 5,
  kDisturbanceYawRate = 6,
};

// Standard normal draw `index` (0, 1, ...) of `source` for `obstacle` at `step`.
double StandardNormal(std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step, int index);
// Uniform on [0, 1) for the same coordinates (one per step).
double UnitUniform(std::uint64_t seed, NoiseSource source, std::uint32_t obstacle, std::uint64_t step);

// What a run's sensing has measured or been sent and not yet shown or handed on: the
// mutable part, beside the constant SensingModel (as a controller's state beside it).
struct SensingState {
  struct Measurement {  // one obstacle's, at one sensing step
    MeasurementStatus status = MeasurementStatus::kMeasured;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();    // m
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  };
  struct Taken {  // one sensing step's
    long step = 0;       // control step
    double time = 0.0;   // s
    std::vector<Measurement> obstacles;
  };
  struct Track {  // what has arrived of one obstacle
    bool measured = false;                                    // a measurement has arrived
    MeasurementStatus latest = MeasurementStatus::kMeasured;  // of the latest arrived step
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();         // of the last measurement that arrived (m)
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();       // m/s
    double time = 0.0;                                        // when that one was taken (s)
  };
  std::deque<Taken> in_flight;                    // taken, not yet arrived
  std::vector<Track> tracks;                      // per obstacle
  std::deque<controllers::StateVector> states;    // measured, not yet shown (front: the one shown)
  std::deque<controllers::InputVector> commands;  // sent, not yet received
};

// The constant part: the configuration, the seed and the times in control periods.
class SensingModel {
 public:
  // control_period in s; `obstacles` the scene's count. The configuration is valid.
  SensingModel(const scene::SensingConfig& config, std::uint64_t seed, double control_period, size_t obstacles);

  SensingState MakeState() const;

  // Control step j at time t: takes this step's measurements of the truth (robot state s,
  // obstacle centres and velocities), and writes into *obs what has arrived by now:
  // obs->state and obs->obstacles (whose footprints come from `footprints`).
  void Observe(long j, double t, const controllers::StateVector& s, const std::vector<Eigen::Vector2d>& centres,
               const std::vector<Eigen::Vector2d>& velocities,
               const std::vector<controllers::ObstacleFootprint>& footprints, SensingState* state,
               controllers::Observation* obs, SensingSample* sample) const;

  // The input the plant receives from this control step on, given this step's command:
  // the command of input_delay ago, zero before the first arrives. Once per control step.
  controllers::InputVector Delay(const controllers::InputVector& command, SensingState* state) const;

  // The disturbance (longitudinal m/s², yaw rate rad/s) during physics step k.
  Eigen::Vector2d Disturbance(long k) const;

 private:
  SensingState::Taken Measure(long j, double t, const controllers::StateVector& s,
                              const std::vector<Eigen::Vector2d>& centres,
                              const std::vector<Eigen::Vector2d>& velocities) const;
  controllers::StateVector MeasureState(long j, const controllers::StateVector& s) const;

  scene::SensingConfig config_;
  std::uint64_t seed_;
  size_t obstacles_;
  long obstacle_latency_;  // control periods
  long obstacle_period_;   // control periods
  long state_latency_;     // control periods
  long input_delay_;       // control periods
};

}  // namespace testbed::engine
