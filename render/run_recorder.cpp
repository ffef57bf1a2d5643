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
#include "scene/view_region.h"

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
double ValidatedFps(const scene::Scene& scene) {
  config::ThrowIfIssue("RunRecorder", config::Prefixed("output.render", ValidateRenderOutput(scene.output.render)));
  return scene.output.render.fps;
}
}  // namespace

RunRecorder::RunRecorder(const scene::Scene& scene)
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
    frames_.push_back({t, s, obstacles, std::nullopt, input_, touching_, ghosts_});
  }
}

void RunRecorder::OnControlStep(const engine::ControlSample& sample) {
  input_ = sample.applied;
  touching_.assign(sample.clearances.size(), false);
  for (size_t j = 0; j < sample.clearances.size(); ++j) touching_[j] = sample.clearances[j] <= 0;
  ghosts_.clear();
  if (!sample.sensing) return;
  for (const engine::ShownObstacle& o : sample.sensing->obstacles) {
    ghosts_.push_back(o.present ? std::optional<Eigen::Vector2d>(o.centre) : std::nullopt);
  }
}

// Poses belong to the frame just taken at the same physics step.
void RunRecorder::OnBodyPoses(double t, const controllers::RobotBodyPoses& poses) {
  for (size_t k = frames_.size(); k-- > 0 && frames_[k].time == t;) frames_[k].bodies = poses;
}

WorldSnapshot SnapshotAt(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                         size_t k, bool with_trails) {
  const RunRecorder::Frame& f = frames.at(k);
  WorldSnapshot w = UprightSnapshot(scene.robot, f.state[controllers::kX], f.state[controllers::kY],
                                    f.state[controllers::kTheta], f.state[controllers::kPhi]);
  w.time = f.time;
  w.speed = f.state[controllers::kV];
  w.touching = f.touching;
  w.ghosts = f.ghosts;
  if (f.bodies) w.robot = *f.bodies;
  for (size_t j = 0; j < f.obstacles.size() && j < scene.obstacles.size(); ++j) {
    controllers::BodyPose b;
    const double z = 0.5 * scene::TopHeight(scene.obstacles[j].shape);  // centre height
    b.position = Eigen::Vector3d(f.obstacles[j].x(), f.obstacles[j].y(), z);
    w.obstacles.push_back(b);
  }
  if (!with_trails) return w;
  w.obstacle_trails.resize(scene.obstacles.size());
  for (size_t i = 0; i <= k; ++i) AppendToTrails(frames[i], &w);
  return w;
}

void AppendToTrails(const RunRecorder::Frame& f, WorldSnapshot* w) {
  w->trail.push_back(f.state.head<2>());  // x, y
  for (size_t j = 0; j < f.obstacles.size() && j < w->obstacle_trails.size(); ++j) {
    w->obstacle_trails[j].push_back(f.obstacles[j]);
  }
}

WorldSnapshot NextSnapshot(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames, size_t k,
                           WorldSnapshot previous) {
  WorldSnapshot w = SnapshotAt(scene, frames, k, false);
  w.trail = std::move(previous.trail);
  w.obstacle_trails = std::move(previous.obstacle_trails);
  w.obstacle_trails.resize(scene.obstacles.size());
  AppendToTrails(frames.at(k), &w);
  return w;
}

Eigen::Vector4d RunBounds(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                          std::optional<double> reach_time) {
  Eigen::Vector4d r;  // [x_min, x_max, y_min, y_max]
  if (scene.output.render.region) {
    r = *scene.output.render.region;
  } else if (scene.output.plots.region) {  // the route figure's, as the docs promise
    r = *scene.output.plots.region;
  } else {
    scene::ViewRegion view(scene, reach_time);
    for (const RunRecorder::Frame& f : frames) view.Add(f.time, f.state.head<2>(), f.obstacles);
    r = view.Region();
  }
  return {r[0], r[2], r[1], r[3]};
}

namespace {

// The command line renders into a fresh directory (outputs::OutputDirectory), so nothing of
// an earlier run is there to be mistaken for this one's; nothing is deleted here.
void PrepareOutputDir(const config::RenderOutputConfig& rc, const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir.string() + "'");
  if (rc.frames != config::FrameOutput::kNone) {
    fs::create_directories(out_dir / kFramesDir, ec);
    if (ec) throw std::runtime_error("cannot create '" + (out_dir / kFramesDir).string() + "'");
  }
}

RenderConfig RenderConfigFor(const scene::Scene& scene, const std::vector<RunRecorder::Frame>& frames,
                             std::optional<double> reach_time) {
  const config::RenderOutputConfig& rc = scene.output.render;
  RenderConfig config;
  config.width = rc.width;
  config.height = rc.height;
  config.bounds = RunBounds(scene, frames, reach_time);
  config.camera = rc.camera;
  if (rc.eye && rc.target) {
    config.eye = *rc.eye;
    config.target = *rc.target;
  }
  return config;
}

// The overlay's text for a frame: one line, or two (time and speed; inputs).
std::vector<std::string> OverlayLines(double t, double v, double a, double omega, int lines) {
  char first[96], second[96];
  std::snprintf(first, sizeof first, "t %6.2f s   v %6.2f m/s", t, v);
  std::snprintf(second, sizeof second, "a %7.2f m/s^2   omega %7.2f rad/s", a, omega);
  if (lines == 2) return {first, second};
  return {std::string(first) + "   " + second};
}

void DrawOverlay(const TextOverlay& overlay, const OverlayLayout& layout, const RunRecorder::Frame& f,
                 Image* image) {
  const std::vector<std::string> lines = OverlayLines(f.time, f.state[controllers::kV], f.input[controllers::kAccel],
                                                      f.input[controllers::kSteerRate], layout.lines);
  for (size_t i = 0; i < lines.size(); ++i) {
    overlay.Draw(image, layout.margin, layout.margin + static_cast<int>(i) * overlay.LineHeight(), lines[i]);
  }
}

// A scale bar in the bottom-left corner of a top-down frame: a round length (1, 2 or 5
// times a power of ten metres) about a sixth of the width, labelled.
void DrawScaleBar(const Renderer& renderer, const TextOverlay& label, const OverlayLayout& layout, Image* image) {
  const double px_per_m = (renderer.Project({1, 0, 0}) - renderer.Project({0, 0, 0})).norm();
  if (!(px_per_m > 0) || !std::isfinite(px_per_m)) return;
  const double wanted = image->width / 6.0 / px_per_m;  // m
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  double length = decade;
  for (const double step : {2.0, 5.0}) {
    if (step * decade <= wanted) length = step * decade;
  }
  const int bar = static_cast<int>(std::lround(length * px_per_m));
  const int x0 = layout.margin, y1 = image->height - layout.margin, y0 = y1 - 5;
  char text[32];
  std::snprintf(text, sizeof text, "%g m", length);
  label.Draw(image, x0, y0 - label.LineHeight() - 2, text);
  for (int y = std::max(0, y0); y < std::min(image->height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image->width, x0 + bar); ++x) {
      std::uint8_t* p = &image->rgb[3 * (static_cast<size_t>(y) * image->width + x)];
      const bool edge = y == y0 || y == y1 - 1 || x == x0 || x == x0 + bar - 1;
      p[0] = p[1] = p[2] = edge ? 255 : 20;
    }
  }
}

// Each obstacle's name just above and right of its top centre, where it projects.
void DrawNames(const scene::Scene& scene, const Renderer& renderer, const TextOverlay& label,
               const RunRecorder::Frame& f, Image* image) {
  for (size_t j = 0; j < f.obstacles.size() && j < scene.obstacles.size(); ++j) {
    const double top = scene::TopHeight(scene.obstacles[j].shape);
    const Eigen::Vector2d p = renderer.Project({f.obstacles[j].x(), f.obstacles[j].y(), top});
    if (!p.allFinite() || p.x() < 0 || p.y() < 0 || p.x() >= image->width || p.y() >= image->height) continue;
    label.Draw(image, static_cast<int>(p.x()) + 8, static_cast<int>(p.y()) - 8 - label.LineHeight(),
               scene.obstacles[j].name);
  }
}

fs::path FramePath(const fs::path& out_dir, size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", k);
  return out_dir / kFramesDir / name;
}

}  // namespace

std::optional<OverlayLayout> FitOverlay(int width, const std::filesystem::path& font) {
  if (width < kMinOverlayWidth) return std::nullopt;
  const TextOverlay probe(font, kOverlayPixels);
  const auto widest = [&probe](int lines) {  // the widest text a run can print, at kOverlayPixels
    int w = 0;
    for (const std::string& l : OverlayLines(-999.99, -999.99, -9999.99, -9999.99, lines)) {
      w = std::max(w, probe.TextWidth(l));
    }
    return w;
  };
  OverlayLayout layout;
  layout.margin = std::clamp(width / 100, 4, 12);
  const int room = width - 2 * layout.margin - 12;  // the band reaches 6 px beyond the text
  if (widest(1) <= room) return layout;
  layout.lines = 2;
  layout.pixel_size = std::max(6, std::min(kOverlayPixels, kOverlayPixels * room / widest(2)));
  return layout;
}

RenderReport RenderRun(const scene::Scene& scene, const RunRecorder& recorder, const MeshLibrary& meshes,
                       std::optional<double> reach_time, const fs::path& out_dir, const RenderProgress& progress) {
  const config::RenderOutputConfig& rc = scene.output.render;
  const std::vector<RunRecorder::Frame>& frames = recorder.frames();
  PrepareOutputDir(rc, out_dir);
  const std::unique_ptr<GlContext> context = CreateOsMesaContext();
  Renderer renderer(RenderConfigFor(scene, frames, reach_time), scene, meshes, context.get());
  std::optional<TextOverlay> overlay;
  std::optional<OverlayLayout> layout;
  RenderReport report;
  if (rc.overlay) {
    layout = FitOverlay(rc.width);
    if (layout) {
      overlay.emplace(DefaultOverlayFont(), layout->pixel_size);
    } else {
      report.note = "overlay left out: " + std::to_string(rc.width) + " px is narrower than the " +
                    std::to_string(kMinOverlayWidth) + " px it needs";
    }
  }
  std::optional<TextOverlay> names;
  if (rc.names) names.emplace(DefaultOverlayFont(), std::clamp(rc.width / 100, 10, 16));
  std::optional<VideoEncoder> video;
  if (rc.video) video.emplace(out_dir / kVideoFile, rc.width, rc.height, rc.fps);
  const auto t0 = std::chrono::steady_clock::now();
  double encode = 0;  // s
  const auto timed = [&encode](auto&& encode_step) {
    const auto e0 = std::chrono::steady_clock::now();
    encode_step();
    encode += Seconds(e0);
  };
  WorldSnapshot world;  // grows frame by frame: linear in the frames, not quadratic
  for (size_t k = 0; k < frames.size(); ++k) {
    world = NextSnapshot(scene, frames, k, std::move(world));
    Image image = renderer.Render(world);
    if (names) DrawNames(scene, renderer, *names, frames[k], &image);
    if (overlay) DrawOverlay(*overlay, *layout, frames[k], &image);
    if (overlay && rc.camera == config::CameraMode::kTopDown) DrawScaleBar(renderer, *overlay, *layout, &image);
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
    report.video = out_dir / kVideoFile;
  }
  report.encode_seconds = encode;
  report.render_seconds = Seconds(t0) - encode;
  return report;
}

}  // namespace testbed::render
