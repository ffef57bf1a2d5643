// The run recorder: one frame per 1/fps (the start included), the frame times, body
// poses from the dynamic plant (and none from the kinematic one) reaching the snapshots,
// trails growing with the frames, bounds holding the whole run.
#include "render/run_recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "engine/simulation.h"
#include "render/gl_context.h"
#include "render/renderer.h"

namespace testbed::render {
namespace {

scene::Scene ShortScene(scene::PlantType plant, double fps = 10.0) {
  scene::Scene s;
  s.duration = 1.0;
  s.output.render.fps = fps;
  s.plant = plant;
  s.goal.position = {2.0, 0.5};
  scene::ObstacleConfig o;
  o.name = "walker";
  o.motion = scene::ConstantVelocityMotion{{1.0, 2.0}, {0.0, -0.5}};
  s.obstacles.push_back(o);
  return s;
}

TEST(RunRecorder, OneFramePerPeriodIncludingTheStart) {
  const scene::Scene scene = ShortScene(scene::PlantType::kKinematic);
  RunRecorder rec(scene);
  engine::RunScene(scene, &rec);
  ASSERT_EQ(rec.frames().size(), 11u);  // t = 0, 0.1, ..., 1.0
  for (size_t k = 0; k < rec.frames().size(); ++k) {
    EXPECT_NEAR(rec.frames()[k].time, 0.1 * static_cast<double>(k), 1e-9) << k;
    EXPECT_FALSE(rec.frames()[k].bodies.has_value()) << "the kinematic plant has no bodies";
  }
  EXPECT_NEAR(rec.frames().back().obstacles[0].y(), 1.5, 1e-9);
  const WorldSnapshot w = SnapshotAt(scene, rec.frames(), 5);
  EXPECT_EQ(w.trail.size(), 6u);
  EXPECT_EQ(w.obstacle_trails[0].size(), 6u);
  EXPECT_NEAR(w.obstacles[0].position.z(), 0.5, 1e-12);  // a 1 m cylinder stands on the ground
  const Eigen::Vector4d b = RunBounds(scene, rec.frames(), std::nullopt);
  for (const RunRecorder::Frame& f : rec.frames()) {
    EXPECT_TRUE(f.state[0] > b[0] && f.state[0] < b[2] && f.state[1] > b[1] && f.state[1] < b[3]);
  }
}

// Snapshots built frame by frame hold what snapshots built from scratch hold, and a
// renderer that drew the earlier frames (its trails appended on the GPU) draws frame k to
// the same bytes as a fresh one.
TEST(RunRecorder, IncrementalSnapshotsAndTrailsEqualFreshOnes) {
  const scene::Scene scene = ShortScene(scene::PlantType::kKinematic, 30.0);
  RunRecorder rec(scene);
  engine::RunScene(scene, &rec);
  const auto context = CreateOsMesaContext();
  RenderConfig config;
  config.width = 320;
  config.height = 240;
  config.bounds = RunBounds(scene, rec.frames(), std::nullopt);
  config.assets = std::filesystem::path(TESTBED_SOURCE_DIR) / "assets";
  Renderer incremental(config, scene, context.get());
  WorldSnapshot w;
  for (size_t k = 0; k < rec.frames().size(); ++k) {
    w = NextSnapshot(scene, rec.frames(), k, std::move(w));
    const WorldSnapshot fresh = SnapshotAt(scene, rec.frames(), k);
    ASSERT_EQ(w.trail, fresh.trail) << k;
    ASSERT_EQ(w.obstacle_trails, fresh.obstacle_trails) << k;
    const Image drawn = incremental.Render(w);
    if (k % 10 != 9) continue;
    Renderer once(config, scene, context.get());
    EXPECT_TRUE(drawn.rgb == once.Render(fresh).rgb) << "frame " << k;
  }
  // Back to an earlier frame: the trails start again.
  Renderer once(config, scene, context.get());
  EXPECT_TRUE(incremental.Render(SnapshotAt(scene, rec.frames(), 3)).rgb ==
              once.Render(SnapshotAt(scene, rec.frames(), 3)).rgb);
}

TEST(RunRecorder, DynamicPlantFramesCarryTheBodiesPoses) {
  const scene::Scene scene = ShortScene(scene::PlantType::kDynamic);
  RunRecorder rec(scene);
  engine::RunScene(scene, &rec);
  ASSERT_EQ(rec.frames().size(), 11u);
  // Every frame, the start included (the runner shows t = 0 too), has the plant's bodies.
  for (size_t k = 0; k < rec.frames().size(); ++k) ASSERT_TRUE(rec.frames()[k].bodies.has_value()) << k;
  EXPECT_EQ(rec.frames()[0].time, 0.0);
  EXPECT_NEAR(rec.frames()[0].bodies->wheels[0].position.z(), scene.robot.wheel_radius, 1e-3);
  const RunRecorder::Frame& last = rec.frames().back();
  const WorldSnapshot w = SnapshotAt(scene, rec.frames(), rec.frames().size() - 1);
  EXPECT_TRUE(w.robot.chassis.position.isApprox(last.bodies->chassis.position));
  EXPECT_TRUE(w.robot.wheels[2].position.isApprox(last.bodies->wheels[2].position));
  // The rear-left wheel sits half a track left of the measured rear-axle point.
  const Eigen::Vector2d axle = last.state.head<2>();
  EXPECT_NEAR((w.robot.wheels[2].position.head<2>() - axle).norm(), 0.5 * scene.robot.track, 0.01);
}

// Frames faster than physics steps: every frame time still gets a frame (the step's).
TEST(RunRecorder, FramesFasterThanStepsKeepTheClock) {
  scene::Scene scene = ShortScene(scene::PlantType::kKinematic, 240.0);
  scene.dt = 0.01;
  scene.control_period = 0.01;
  RunRecorder rec(scene);
  engine::RunScene(scene, &rec);
  EXPECT_EQ(rec.frames().size(), 241u);
  for (size_t k = 0; k < rec.frames().size(); ++k) {
    EXPECT_NEAR(rec.frames()[k].time, static_cast<double>(k) / 240.0, scene.dt + 1e-9) << k;
  }
}

TEST(RunRecorder, BoundsIgnoreDivergedSamplesAndHoldObstacleBodies) {
  scene::Scene scene = ShortScene(scene::PlantType::kKinematic);
  scene.obstacles[0].shape.radius = 2.0;
  std::vector<RunRecorder::Frame> frames(2);
  frames[0].state = controllers::StateVector::Zero();
  frames[0].obstacles = {{10.0, 0.0}};
  frames[1].state << 1e30, std::nan(""), 0, 0, 0;
  frames[1].obstacles = {{10.0, 0.0}};
  const Eigen::Vector4d b = RunBounds(scene, frames, std::nullopt);
  EXPECT_TRUE(b.allFinite());
  EXPECT_GT(b[2], 12.0);  // obstacle centre 10 m plus its 2 m radius
  EXPECT_LT(b[2], 20.0);
}

// output.render.region fixes the cameras' rectangle (xmin, ymin, xmax, ymax); without it
// the obstacles count until reach_time only.
TEST(RunRecorder, BoundsAreTheRegionKeyOrTheRunUntilTheGoalWasReached) {
  scene::Scene scene = ShortScene(scene::PlantType::kKinematic);
  std::vector<RunRecorder::Frame> frames(2);
  frames[0].state = controllers::StateVector::Zero();
  frames[0].obstacles = {{1.0, 0.0}};
  frames[1].time = 2.0;
  frames[1].state = controllers::StateVector::Zero();
  frames[1].obstacles = {{1.0, 40.0}};
  EXPECT_GT(RunBounds(scene, frames, std::nullopt)[3], 40.0);
  EXPECT_LT(RunBounds(scene, frames, 1.0)[3], 10.0);
  scene.output.plots.region = Eigen::Vector4d(-5, 5, -5, 5);  // the route's, when render has none
  EXPECT_EQ(RunBounds(scene, frames, 1.0), Eigen::Vector4d(-5, -5, 5, 5));
  scene.output.render.region = Eigen::Vector4d(-1, 2, -3, 4);
  EXPECT_EQ(RunBounds(scene, frames, 1.0), Eigen::Vector4d(-1, -3, 2, 4));
}

// The scene's own rules for output.render.
// The overlay fits any width from 320 px: one line at 18 px when there is room, else two
// lines at the size that fits; none below 320 px.
TEST(RunRecorder, TheOverlayFitsEveryWidthFrom320Pixels) {
  const std::optional<OverlayLayout> wide = FitOverlay(1280);
  ASSERT_TRUE(wide);
  EXPECT_EQ(wide->lines, 1);
  EXPECT_EQ(wide->pixel_size, kOverlayPixels);
  for (const int width : {320, 400, 640}) {
    const std::optional<OverlayLayout> narrow = FitOverlay(width);
    ASSERT_TRUE(narrow) << width;
    EXPECT_EQ(narrow->lines, 2) << width;
    const TextOverlay font(DefaultOverlayFont(), narrow->pixel_size);
    const int widest = font.TextWidth("a -9999.99 m/s^2   omega -9999.99 rad/s");
    EXPECT_LE(narrow->margin + widest + 6, width) << width;  // the band too
    EXPECT_GE(narrow->pixel_size, 10) << width;
  }
  EXPECT_FALSE(FitOverlay(319));
}

// output.render.names prints each obstacle's name beside it: the frames change.
TEST(RunRecorder, NamesAreDrawnBesideTheirObstacles) {
  scene::Scene scene = ShortScene(scene::PlantType::kKinematic);
  scene.output.render.width = 320;
  scene.output.render.height = 240;
  scene.output.render.video = false;
  scene.output.render.overlay = false;
  RunRecorder rec(scene);
  engine::RunScene(scene, &rec);
  const MeshLibrary meshes = LoadMeshes(scene, {std::filesystem::path(TESTBED_SOURCE_DIR) / "assets"});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("names_" + std::to_string(getpid()));
  RenderRun(scene, rec, meshes, std::nullopt, dir / "plain");
  scene.output.render.names = true;
  RenderRun(scene, rec, meshes, std::nullopt, dir / "named");
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string frame = "frames/frame_000010.png";
  EXPECT_NE(read(dir / "plain" / frame), read(dir / "named" / frame));
  std::filesystem::remove_all(dir);
}

TEST(RunRecorder, RejectsWhatTheSceneRulesReject) {
  try {
    RunRecorder rec(ShortScene(scene::PlantType::kKinematic, 0.0));
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "output.render.fps");
  }
  EXPECT_THROW(RunRecorder(ShortScene(scene::PlantType::kKinematic, 300.0)), config::ConfigError);
}

}  // namespace
}  // namespace testbed::render
