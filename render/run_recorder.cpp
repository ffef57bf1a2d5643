#include "render/run_recorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "render/gl_context.h"
#include "render/mesh.h"
#include "render/renderer.h"
#include "render/text_overlay.h"
#include "render/video_encoder.h"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

bool Keep(const config::RenderOutputConfig& r, size_t k, size_t last) {
  switch (r.frames) {
    case config::FrameOutput::kNone: return false;
    case config::FrameOutput::kAll: return true;
    case config::FrameOutput::kEvery: return k % static_cast<size_t>(r.every) == 0;
    case config::FrameOutput::kLast: return k == last;
  }
  return false;
}

}  // namespace

namespace {
double ValidatedFps(const engine::Scene& scene) {
  config::ThrowIfIssue("RunRecorder", config::Prefixed("output.render", ValidateRenderOutput(scene.output.render)));
  return scene.output.render.fps;
}
}  // namespace

RunRecorder::RunRecorder(const engine::Scene& scene)
    : fps_(ValidatedFps(scene)),
      dt_(scene.dt),
      max_frames_(static_cast<size_t>(std::floor(scene.duration * fps_ + 1e-9)) + 1) {}

// Frame k is taken at the first physics step with t ≥ k / fps − dt/2; when frames come
// faster than physics steps, a step fills every frame time it reaches (so the video
// keeps its clock).
void RunRecorder::OnPhysicsStep(double t, const controllers::StateVector& s,
                                const std::vector<Eigen::Vector2d>& obstacles) {
  while (frames_.size() < max_frames_ &&
         t >= static_cast<double>(frames_.size()) / fps_ - 0.5 * dt_) {
    frames_.push_back({t, s, obstacles, std::nullopt, input_});
  }
}

// Poses belong to the frame just taken at the same physics step.
void RunRecorder::OnBodyPoses(double t, const controllers::RobotBodyPoses& poses) {
  for (size_t k = frames_.size(); k-- > 0 && frames_[k].time == t;) frames_[k].bodies = poses;
}

WorldSnapshot SnapshotAt(const engine::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                         size_t k) {
  const RunRecorder::Frame& f = frames.at(k);
  WorldSnapshot w = UprightSnapshot(scene.robot, f.state[controllers::kX], f.state[controllers::kY],
                                    f.state[controllers::kTheta], f.state[controllers::kPhi]);
  w.time = f.time;
  if (f.bodies) w.robot = *f.bodies;
  for (size_t j = 0; j < f.obstacles.size() && j < scene.obstacles.size(); ++j) {
    controllers::BodyPose b;
    const double z = 0.5 * engine::TopHeight(scene.obstacles[j].shape);  // centre height
    b.position = Eigen::Vector3d(f.obstacles[j].x(), f.obstacles[j].y(), z);
    w.obstacles.push_back(b);
  }
  w.obstacle_trails.resize(scene.obstacles.size());
  for (size_t i = 0; i <= k; ++i) {
    w.trail.push_back(frames[i].state.head<2>());  // x, y
    for (size_t j = 0; j < frames[i].obstacles.size() && j < w.obstacle_trails.size(); ++j) {
      w.obstacle_trails[j].push_back(frames[i].obstacles[j]);
    }
  }
  return w;
}

Eigen::Vector4d RunBounds(const engine::Scene& scene, const std::vector<RunRecorder::Frame>& frames) {
  const double goal_ring = std::max(scene.goal.tolerance, 0.1);
  Eigen::Vector2d lo = scene.goal.position.array() - goal_ring;
  Eigen::Vector2d hi = scene.goal.position.array() + goal_ring;
  lo = lo.cwiseMin(scene.start.head<2>());
  hi = hi.cwiseMax(scene.start.head<2>());
  double obstacle_reach = 0;  // largest footprint radius (m)
  for (const engine::ObstacleConfig& o : scene.obstacles) {
    const engine::ShapeConfig& s = o.shape;
    obstacle_reach = std::max(obstacle_reach, s.type == engine::ShapeType::kBox
                                                  ? 0.5 * std::hypot(s.size.x(), s.size.y())
                                                  : s.radius);
  }
  // A diverged run could reach astronomic (or non-finite) positions: such samples are
  // left out, and the rectangle is capped, so that the frame stays drawable.
  constexpr double kLimit = 1e4;  // m
  const auto usable = [](const Eigen::Vector2d& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() < kLimit; };
  for (const RunRecorder::Frame& f : frames) {
    if (usable(f.state.head<2>())) {
      lo = lo.cwiseMin(f.state.head<2>());
      hi = hi.cwiseMax(f.state.head<2>());
    }
    for (const Eigen::Vector2d& o : f.obstacles) {
      if (!usable(o)) continue;
      lo = lo.cwiseMin((o.array() - obstacle_reach).matrix());
      hi = hi.cwiseMax((o.array() + obstacle_reach).matrix());
    }
  }
  const double margin = 0.5 + scene.robot.body.length;
  return {lo.x() - margin, lo.y() - margin, hi.x() + margin, hi.y() + margin};
}

namespace {

// The command line renders into a fresh directory (outputs::OutputDirectory), so nothing of
// an earlier run is there to be mistaken for this one's; nothing is deleted here.
void PrepareOutputDir(const config::RenderOutputConfig& rc, const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir.string() + "'");
  if (rc.frames != config::FrameOutput::kNone) {
    fs::create_directories(out_dir / "frames", ec);
    if (ec) throw std::runtime_error("cannot create '" + (out_dir / "frames").string() + "'");
  }
}

RenderConfig RenderConfigFor(const engine::Scene& scene, const std::vector<RunRecorder::Frame>& frames) {
  const config::RenderOutputConfig& rc = scene.output.render;
  RenderConfig config;
  config.width = rc.width;
  config.height = rc.height;
  config.bounds = RunBounds(scene, frames);
  config.camera = rc.camera;
  if (rc.eye && rc.target) {
    config.eye = *rc.eye;
    config.target = *rc.target;
  }
  return config;
}

void DrawOverlay(const TextOverlay& overlay, const RunRecorder::Frame& f, Image* image) {
  char text[160];
  std::snprintf(text, sizeof text, "t %6.2f s   v %6.2f m/s   a %7.2f m/s^2   omega %7.2f rad/s",
                f.time, f.state[controllers::kV], f.input[controllers::kAccel],
                f.input[controllers::kSteerRate]);
  overlay.Draw(image, 12, 10, text);
}

fs::path FramePath(const fs::path& out_dir, size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", k);
  return out_dir / "frames" / name;
}

}  // namespace

RenderReport RenderRun(const engine::Scene& scene, const RunRecorder& recorder, const MeshLibrary& meshes,
                       const fs::path& out_dir, const RenderProgress& progress) {
  const config::RenderOutputConfig& rc = scene.output.render;
  const std::vector<RunRecorder::Frame>& frames = recorder.frames();
  PrepareOutputDir(rc, out_dir);
  const std::unique_ptr<GlContext> context = CreateOsMesaContext();
  Renderer renderer(RenderConfigFor(scene, frames), scene, meshes, context.get());
  std::optional<TextOverlay> overlay;
  if (rc.overlay) overlay.emplace();
  std::optional<VideoEncoder> video;
  if (rc.video) video.emplace(out_dir / "video.mp4", rc.width, rc.height, rc.fps);
  RenderReport report;
  const auto t0 = std::chrono::steady_clock::now();
  double encode = 0;  // s
  const auto timed = [&encode](auto&& encode_step) {
    const auto e0 = std::chrono::steady_clock::now();
    encode_step();
    encode += Seconds(e0);
  };
  for (size_t k = 0; k < frames.size(); ++k) {
    Image image = renderer.Render(SnapshotAt(scene, frames, k));
    if (overlay) DrawOverlay(*overlay, frames[k], &image);
    if (Keep(rc, k, frames.size() - 1)) {
      WritePng(image, FramePath(out_dir, k));
      report.pngs.push_back(FramePath(out_dir, k));
    }
    if (video) timed([&] { video->Add(image); });
    ++report.frames;
    if (progress) progress(report.frames, static_cast<int>(frames.size()));
  }
  if (video) {
    timed([&] { video->Finish(); });
    report.video = out_dir / "video.mp4";
  }
  report.encode_seconds = encode;
  report.render_seconds = Seconds(t0) - encode;
  return report;
}

}  // namespace testbed::render
