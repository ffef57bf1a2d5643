// Rendering of a whole run: a RunObserver that keeps the robot's measured state and the
// obstacle centres at every frame time (t = k / fps), and RenderRun, which afterwards
// draws those frames (top-down) into PNG files and an MP4 as the scene's output.render
// says. With rendering off nothing is recorded, so it costs nothing.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "engine/run_observer.h"
#include "render/mesh_library.h"
#include "render/render_module.h"
#include "render/text_overlay.h"
#include "render/world_snapshot.h"
#include "scene/scene.h"

namespace testbed::render {

class RunRecorder final : public engine::RunObserver {
 public:
  struct Frame {
    double time = 0.0;  // s: the physics step that served frame time k / fps (within dt)
    controllers::StateVector state;                  // measured (x, y, θ, v, φ)
    std::vector<Eigen::Vector2d> obstacles;          // centres (m)
    std::optional<controllers::RobotBodyPoses> bodies;  // from plants with real bodies
    controllers::InputVector input = controllers::InputVector::Zero();  // applied (a, ω) in force
    std::vector<bool> touching;  // per obstacle: planar clearance ≤ 0 at the last control step
    std::vector<std::optional<Eigen::Vector2d>> ghosts;  // per obstacle: shown centre (sensing only)
  };

  // Frames at the scene's output.render.fps, frame 0 the run's start (the runner shows
  // it as t = 0: the recorder evaluates no motion of its own). Throws
  // config::ConfigError for a render configuration ValidateRenderOutput rejects.
  explicit RunRecorder(const scene::Scene& scene);
  void OnPhysicsStep(double t, const controllers::StateVector& s,
                     const std::vector<Eigen::Vector2d>& obstacles) override;
  void OnControlStep(const engine::ControlSample& sample) override;
  bool WantsBodyPoses() const override { return true; }
  void OnBodyPoses(double t, const controllers::RobotBodyPoses& poses) override;
  const std::vector<Frame>& frames() const { return frames_; }

 private:
  double fps_;
  double dt_;
  size_t max_frames_;  // ⌊duration · fps⌋ + 1
  std::vector<Frame> frames_;
  controllers::InputVector input_ = controllers::InputVector::Zero();
  std::vector<bool> touching_;
  std::vector<std::optional<Eigen::Vector2d>> ghosts_;  // from the last control step
};

// The snapshot of frame k: the robot's bodies where the plant had them (the dynamic
// plant), else upright at the measured pose; obstacles; the robot's and obstacles' paths
// up to that frame.
WorldSnapshot SnapshotAt(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                         size_t k, bool with_trails = true);

// The snapshot of frame k from that of frame k − 1 (empty for k = 0): its trails extended
// by frame k's points, in constant time per frame.
WorldSnapshot NextSnapshot(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames, size_t k,
                           WorldSnapshot previous);

// Appends frame f's robot and obstacle positions to w's trails.
void AppendToTrails(const RunRecorder::Frame& f, WorldSnapshot* w);

// World rectangle (xmin, ymin, xmax, ymax, m) the cameras frame: output.render.region,
// else output.plots.region, else scene::ViewRegion of the frames, with obstacles until
// reach_time (s: when the robot first reached the goal, RunMetrics::reach_time; none: the
// whole run).
Eigen::Vector4d RunBounds(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                          std::optional<double> reach_time);

// Where the overlay (t, v, a, ω) goes: one line at 18 px when it fits, else two lines at
// the largest size (≤ 18 px) that fits the width; none below kMinOverlayWidth.
inline constexpr int kMinOverlayWidth = 320;  // pixels
inline constexpr int kOverlayPixels = 18;     // the font's size when there is room (pixels)
struct OverlayLayout {
  int lines = 1;
  int pixel_size = kOverlayPixels;
  int margin = 12;  // from the image's top-left corner (pixels)
};
// Throws std::runtime_error when the font cannot be loaded.
std::optional<OverlayLayout> FitOverlay(int width, const std::filesystem::path& font = DefaultOverlayFont());

// Renders every recorded frame with the scene's output.render settings into out_dir:
// frames/frame_NNNNNN.png (all, every n-th, or the last) and video.mp4; reach_time as for
// RunBounds. `progress`
// (optional) is called after each frame with (done, total). Throws std::runtime_error
// when the context, a mesh, a file or ffmpeg fails.
RenderReport RenderRun(const scene::Scene& scene, const RunRecorder& recorder, const MeshLibrary& meshes,
                       std::optional<double> reach_time, const std::filesystem::path& out_dir,
                       const RenderProgress& progress = nullptr);

}  // namespace testbed::render
