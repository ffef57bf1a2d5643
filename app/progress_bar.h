// A progress line on stderr for long work (a simulation, rendering): a bar, how much of
// the total is done, the rate and the time left. On a terminal it is redrawn in place at
// most ten times a second, from half a second in (short work shows nothing); when forced
// (--progress) and stderr is not a terminal, a plain line every second and one at the end.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "engine/run_observer.h"

namespace testbed::app {

class ProgressBar {
 public:
  enum class Mode { kAuto, kForced, kOff };  // kAuto: only on a terminal

  // `total` of `unit` (e.g. simulated "s", or "frames"); `rate_unit` names the rate
  // ("x real time" when done and total are simulated seconds).
  ProgressBar(std::string what, double total, std::string unit, Mode mode);
  ~ProgressBar();  // Finish()
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Update(double done);
  // The last line (when anything was shown, or forced), then a newline; `done` as Update.
  void Finish(std::optional<double> done = std::nullopt);

  // The line for `done` after `elapsed` seconds; exposed for tests.
  std::string Line(double done, double elapsed) const;

 private:
  using Clock = std::chrono::steady_clock;
  void Draw(double done, bool last);

  std::string what_;
  double total_;
  std::string unit_;
  bool enabled_ = false;
  bool terminal_ = false;
  bool shown_ = false;
  bool finished_ = false;
  double done_ = 0.0;
  Clock::time_point start_;
  Clock::time_point last_draw_;
};

// Forwards a run's events to `inner` (if any) and shows the simulated time on a bar.
class RunProgress : public engine::RunObserver {
 public:
  RunProgress(engine::RunObserver* inner, const std::string& what, double duration, ProgressBar::Mode mode);

  void OnControlStep(const engine::ControlSample& sample) override;
  void OnObservation(const controllers::Observation& observation) override;
  void OnPhysicsStep(double t, const controllers::StateVector& s,
                     const std::vector<Eigen::Vector2d>& obstacles) override;
  bool WantsBodyPoses() const override;
  void OnBodyPoses(double t, const controllers::RobotBodyPoses& poses) override;
  void Finish() { bar_.Finish(last_t_); }

 private:
  engine::RunObserver* inner_;
  ProgressBar bar_;
  long steps_ = 0;
  double last_t_ = 0.0;  // s
};

}  // namespace testbed::app
