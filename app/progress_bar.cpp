#include "app/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace testbed::app {
namespace {

constexpr double kFirstDraw = 0.5;        // s of wall time before a terminal bar appears
constexpr double kTerminalPeriod = 0.1;   // s between redraws on a terminal
constexpr double kLinePeriod = 1.0;       // s between lines when forced off a terminal
constexpr int kWidth = 30;                // characters of the bar

std::string Duration(double seconds) {
  char text[32];
  if (!std::isfinite(seconds)) return "?";
  if (seconds < 60) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 3600) std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
  else std::snprintf(text, sizeof text, "%d h %02d min", static_cast<int>(seconds) / 3600, static_cast<int>(seconds) / 60 % 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string what, double total, std::string unit, Mode mode)
    : what_(std::move(what)), total_(total), unit_(std::move(unit)), start_(Clock::now()), last_draw_(start_) {
  terminal_ = isatty(fileno(stderr)) != 0;
  enabled_ = total_ > 0 && (mode == Mode::kForced || (mode == Mode::kAuto && terminal_));
}

ProgressBar::~ProgressBar() { Finish(); }

std::string ProgressBar::Line(double done, double elapsed) const {
  const double fraction = std::clamp(done / total_, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "  %-10s [%.*s%*s] %3.0f%%  %.4g / %.4g %s", what_.c_str(), filled,
                "##############################", kWidth - filled, "", 100 * fraction, done, total_,
                unit_.c_str());
  std::string text = line;
  if (rate > 0) {
    const bool simulated = unit_ == "s";
    std::snprintf(line, sizeof line, simulated ? ", %.3g x real time" : ", %.3g %s/s", rate, unit_.c_str());
    text += line;
    if (fraction < 1) text += ", " + Duration((total_ - done) / rate) + " left";
  }
  return text;
}

void ProgressBar::Draw(double done, bool last) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::string line = Line(done, elapsed);
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), last ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::Update(double done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const Clock::time_point now = Clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  if (terminal_ && (since_start < kFirstDraw || since_draw < kTerminalPeriod)) return;
  if (!terminal_ && since_draw < kLinePeriod) return;
  last_draw_ = now;
  Draw(done, false);
}

void ProgressBar::Finish(std::optional<double> done) {
  if (done) done_ = *done;
  if (finished_) return;
  finished_ = true;
  if (enabled_ && (shown_ || !terminal_)) Draw(done_, true);
}

RunProgress::RunProgress(engine::RunObserver* inner, const std::string& what, double duration,
                         ProgressBar::Mode mode)
    : inner_(inner), bar_(what, duration, "s", mode) {}

void RunProgress::OnControlStep(const engine::ControlSample& sample) {
  if (inner_) inner_->OnControlStep(sample);
}

void RunProgress::OnObservation(const controllers::Observation& observation) {
  if (inner_) inner_->OnObservation(observation);
}

void RunProgress::OnPhysicsStep(double t, const controllers::StateVector& s,
                                const std::vector<Eigen::Vector2d>& obstacles) {
  if (inner_) inner_->OnPhysicsStep(t, s, obstacles);
  last_t_ = t;
  if (++steps_ % 64 == 0) bar_.Update(t);  // the clock is read every 64 steps only
}

bool RunProgress::WantsBodyPoses() const { return inner_ && inner_->WantsBodyPoses(); }

void RunProgress::OnBodyPoses(double t, const controllers::RobotBodyPoses& poses) {
  if (inner_) inner_->OnBodyPoses(t, poses);
}

}  // namespace testbed::app
