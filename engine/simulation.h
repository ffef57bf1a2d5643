// One run of a scene: the plant stepped at dt, the controller at control_period with a
// zero-order hold, obstacles moved along their motions, Bullet collision detection and
// clearance every physics step, metrics and the per-control-step trajectory recorded.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "engine/metrics.h"
#include "engine/plant.h"
#include "engine/run_observer.h"
#include "scene/valid_scene.h"

namespace testbed::engine {

struct RunResult {
  RunMetrics metrics;
  std::vector<ControlSample> trajectory;  // one per control step
  // The state at t = duration when the run got there (absent when it stopped early): its
  // time, state, obstacle centres and clearances. No control is computed there, so its
  // inputs are NaN and it has no law values, filter step or sensing sample.
  std::optional<ControlSample> end;
  // The columns of ControlSample::law_values (the nominal law's step diagnostics).
  std::vector<controllers::DiagnosticColumn> law_columns;
};

struct RunState;

// A run stepped one control step at a time: built at t = 0, it stops at each control step
// with the observation the law is about to be given (Pending), and Control() computes the
// input with the law (and the scene's filters, delay and saturation) and simulates up to
// the next control step or the run's end. RunScene is a loop over it, so a run driven from
// outside (testbed.Env) is the same run, byte for byte. Not copyable; one thread at a time.
class Simulation {
 public:
  // As RunScene: `law` is the nominal law, or the scene's own built now when null.
  Simulation(const scene::ValidScene& scene, RunObserver* observer = nullptr,
             std::shared_ptr<const controllers::Controller> law = nullptr);
  Simulation(scene::ValidScene&&, RunObserver* = nullptr, std::shared_ptr<const controllers::Controller> = nullptr) =
      delete;  // it keeps a reference to the scene
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // The observation of the control step about to be computed; null once the run has
  // ended (its duration, a collision stop, a numerical failure).
  const controllers::Observation* Pending() const;
  // The observation last given to the law (or pending): after the run's end, its last.
  const controllers::Observation& LastObservation() const;
  // Computes the pending control step and simulates to the next one (or the end). Throws
  // controllers::LawError as RunScene does (the run has then ended); std::logic_error
  // once the run has ended.
  void Control();
  // Time simulated so far (s), the plant's state now (before any sensing noise), and the metrics so far (the
  // derived ones, e.g. final_error and settle_time, are set only by Finish).
  double time() const;
  controllers::StateVector State() const;
  const RunMetrics& MetricsSoFar() const;
  // Ends the run now (if it has not: its metrics say stopped_early) and gives its result;
  // call once.
  RunResult Finish();

 private:
  void Advance();      // physics steps until a control step or the end
  bool PhysicsStep();  // one; false when the run diverged (reported)

  const scene::ValidScene& valid_;
  RunObserver* observer_;
  std::unique_ptr<RunState> rs_;
  long per_control_;    // physics steps per control step
  long total_steps_;    // physics steps of the whole duration
  long k_ = 0;          // the next physics step
  bool hit_ = false;    // contact at the current poses
  bool ended_ = false;
  bool finished_ = false;
  ControlSample pending_;  // the pending control step's row, up to the law's part
};

// Builds the scene's plant (kinematic or Bullet dynamic), which does not check its part
// of the scene again.
std::unique_ptr<Plant> MakePlant(const scene::ValidScene& scene);

// Runs the scene to its end (or first collision when stop_on_collision); nothing checks
// the scene again. Numerical trouble is reported in the metrics. The nominal law is `law`
// when given (the scene's, built once by scene::LoadLaw, so a plug-in is not loaded again
// per run), else built from the scene now. A law that cannot be built or cannot compute a
// step (a plug-in's error) throws controllers::LawError: the run failed.
RunResult RunScene(const scene::ValidScene& scene, RunObserver* observer = nullptr,
                   std::shared_ptr<const controllers::Controller> law = nullptr);

// A scene built in code: checked once (scene::ValidScene; throws config::ConfigError
// naming its first problem), then run.
RunResult RunScene(const scene::Scene& scene, RunObserver* observer = nullptr);

}  // namespace testbed::engine
