// The renderer on a known scene: the context really renders, the frame is not blank, the
// robot's and the goal's pixels lie where their world positions project, the same frame
// renders to the same bytes, a missing mesh is an error naming the file, PNGs are valid.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <unistd.h>

#include "render/gl_context.h"
#include "render/mesh.h"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = fs::path(TESTBED_SOURCE_DIR) / "assets";

scene::Scene KnownScene() {
  scene::Scene s;
  s.goal.position = {3.0, 1.0};
  s.goal.tolerance = 0.3;
  scene::ObstacleConfig o;
  o.name = "post";
  o.motion = scene::FixedMotion{{0.0, 2.0}};
  s.obstacles.push_back(o);
  return s;
}

struct Fixture {
  scene::Scene scene = KnownScene();
  std::unique_ptr<GlContext> context = CreateOsMesaContext();
  RenderConfig config;
  std::unique_ptr<Renderer> renderer;
  WorldSnapshot world;
  Fixture() {
    config.width = 640;
    config.height = 480;
    config.bounds = {-4, -1, 4, 4};
    config.assets = kAssets;
    renderer = std::make_unique<Renderer>(config, scene, context.get());
    world = UprightSnapshot(scene.robot, -2.0, 1.0, 0.3, 0.2);
    controllers::BodyPose post;
    post.position = {0.0, 2.0, 0.5};
    world.obstacles.push_back(post);
    world.trail = {{-3, 1}, {-2.5, 1}, {-2, 1}};
  }
};

// The renderer's colours, by hue (shading scales all channels alike): robot blue, goal
// green, obstacle orange; ground, grid, sky and tyres are none of these.
bool Bluish(const std::uint8_t* p) { return p[2] > 40 && p[2] > 1.5 * p[0]; }
bool Greenish(const std::uint8_t* p) { return p[1] > 40 && p[1] > 1.3 * p[0] && p[1] > p[2]; }
bool Orange(const std::uint8_t* p) { return p[0] > 40 && p[0] > 2 * p[2] && p[0] > p[1]; }

TEST(Renderer, ContextIsCoreProfileOnMesa) {
  const auto context = CreateOsMesaContext();
  EXPECT_NE(context->Description().find("Core Profile"), std::string::npos) << context->Description();
}

TEST(Renderer, FrameIsNotBlankAndBodiesAreWhereTheyProject) {
  Fixture f;
  const Image img = f.renderer->Render(f.world);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  std::set<int> colours;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    colours.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  }
  EXPECT_GT(colours.size(), 20u);  // ground, grid, bodies, shading, antialiased edges

  const auto pixel = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d p = f.renderer->Project(world);
    return img.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  // Top of the chassis at its centre; the goal ring at its radius (0.9 of the tolerance
  // ring, i.e. inside the band from 0.8 to 1); the obstacle's top.
  // (Behind the heading arrow on the roof, which is white.)
  const Eigen::Vector3d chassis_top = f.world.robot.chassis.position +
                                      f.world.robot.chassis.orientation * Eigen::Vector3d(-0.28, 0, 0.1);
  EXPECT_TRUE(Bluish(pixel(chassis_top))) << "robot not at its projected position";
  EXPECT_TRUE(Greenish(pixel({3.0 + 0.9 * 0.3, 1.0, 0.02}))) << "goal ring not where it projects";
  EXPECT_TRUE(Orange(pixel({0.0, 2.0, 1.0}))) << "obstacle not where it projects";
  // Far from everything: ground.
  const std::uint8_t* ground = pixel({2.0, 3.5, 0.0});
  EXPECT_FALSE(Bluish(ground) || Greenish(ground) || Orange(ground));
  // The robot moved: its old pixel turns to ground.
  WorldSnapshot moved = UprightSnapshot(f.scene.robot, 1.0, 3.0, 0.0, 0.0);
  moved.obstacles = f.world.obstacles;
  const Image img2 = f.renderer->Render(moved);
  const Eigen::Vector2d p = f.renderer->Project(chassis_top);
  EXPECT_FALSE(Bluish(img2.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()))));
}

bool White(const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; }
bool Yellow(const std::uint8_t* p) { return p[0] > 180 && p[1] > 160 && p[2] < 120; }

// The heading shows as an arrowhead on the roof, white forwards and yellow backwards.
TEST(Renderer, AnArrowOnTheRoofShowsTheHeadingAndReversing) {
  Fixture f;
  const Eigen::Vector3d roof = f.world.robot.chassis.position +
                               f.world.robot.chassis.orientation * Eigen::Vector3d(0.1, 0, 0.1);
  const Eigen::Vector2d at = f.renderer->Project(roof);
  const Image forwards = f.renderer->Render(f.world);
  EXPECT_TRUE(White(forwards.Pixel(static_cast<int>(at.x()), static_cast<int>(at.y()))));
  f.world.speed = -0.5;
  const Image backwards = f.renderer->Render(f.world);
  EXPECT_TRUE(Yellow(backwards.Pixel(static_cast<int>(at.x()), static_cast<int>(at.y()))));
}

// The goal ring is drawn over the robot: parked on the goal, the ring still shows.
TEST(Renderer, TheGoalRingShowsOverTheRobot) {
  Fixture f;
  WorldSnapshot parked = UprightSnapshot(f.scene.robot, 3.0 - 0.25, 1.0, 0.0, 0.0);  // body centre on the goal
  parked.obstacles = f.world.obstacles;
  const Image img = f.renderer->Render(parked);
  const Eigen::Vector2d ring = f.renderer->Project({3.0, 1.0 + 0.9 * 0.3, 0.02});
  EXPECT_TRUE(Greenish(img.Pixel(static_cast<int>(ring.x()), static_cast<int>(ring.y()))));
}

// A ghost (the centre the controller was shown) is an outline of the footprint's circle at
// the measured centre: its rim's pixels change, its middle does not.
bool Magenta(const std::uint8_t* p) { return p[0] > 120 && p[2] > 80 && p[1] < 0.6 * p[0]; }

TEST(Renderer, AGhostOutlinesWhereTheControllerSawTheObstacle) {
  Fixture f;
  WorldSnapshot seen = f.world;
  seen.ghosts = {Eigen::Vector2d(1.5, 3.0)};
  const Image with = f.renderer->Render(seen);
  const Image without = f.renderer->Render(f.world);
  int rim = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.5) / 8;  // between two of the loop's vertices
    const Eigen::Vector2d p = f.renderer->Project({1.5 + 0.25 * std::cos(a), 3.0 + 0.25 * std::sin(a), 0.012});
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (Magenta(with.Pixel(static_cast<int>(p.x()) + dx, static_cast<int>(p.y()) + dy))) {
          ++rim;
          dx = dy = 2;
        }
      }
    }
  }
  EXPECT_GE(rim, 7);
  const Eigen::Vector2d middle = f.renderer->Project({1.5, 3.0, 0.0});
  const int mx = static_cast<int>(middle.x()), my = static_cast<int>(middle.y());
  EXPECT_FALSE(Magenta(with.Pixel(mx, my)));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(with.Pixel(mx, my)[c], without.Pixel(mx, my)[c]);
}

// A sphere is shaded as a ball (its disc seen from above holds many tones), a cylinder's
// flat top as one tone.
TEST(Renderer, SpheresAreDrawnAsBalls) {
  const auto tones = [](scene::ShapeType type) {
    Fixture f;
    f.scene.obstacles[0].shape.type = type;
    f.scene.obstacles[0].shape.radius = 0.5;
    f.renderer = std::make_unique<Renderer>(f.config, f.scene, f.context.get());
    f.world.obstacles[0].position = {0.0, 2.0, 0.5};
    const Image img = f.renderer->Render(f.world);
    std::set<int> seen;
    for (double dx = -0.3; dx <= 0.3; dx += 0.05) {
      for (double dy = -0.3; dy <= 0.3; dy += 0.05) {
        const Eigen::Vector2d p = f.renderer->Project({dx, 2.0 + dy, 1.0});
        const std::uint8_t* c = img.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
        seen.insert(c[0] << 16 | c[1] << 8 | c[2]);
      }
    }
    return seen.size();
  };
  EXPECT_GT(tones(scene::ShapeType::kSphere), 10u);
  EXPECT_LE(tones(scene::ShapeType::kCylinder), 2u);
}

bool Red(const std::uint8_t* p) { return p[0] > 120 && p[0] > 3 * p[1] && p[0] > 3 * p[2]; }

// While their footprints overlap, the obstacle and the robot are drawn red.
TEST(Renderer, ObstaclesInContactAndTheRobotAreTintedRed) {
  Fixture f;
  const Eigen::Vector3d roof = f.world.robot.chassis.position +
                               f.world.robot.chassis.orientation * Eigen::Vector3d(-0.28, 0, 0.1);
  const auto at = [&](const Image& img, const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = f.renderer->Project(p);
    return img.Pixel(static_cast<int>(q.x()), static_cast<int>(q.y()));
  };
  const Image apart = f.renderer->Render(f.world);
  EXPECT_FALSE(Red(at(apart, {0.0, 2.0, 1.0})));
  EXPECT_FALSE(Red(at(apart, roof)));
  f.world.touching = {true};
  const Image touching = f.renderer->Render(f.world);
  EXPECT_TRUE(Red(at(touching, {0.0, 2.0, 1.0})));
  EXPECT_TRUE(Red(at(touching, roof)));
}

TEST(Renderer, SameFrameSameBytes) {
  Fixture f;
  const Image a = f.renderer->Render(f.world);
  const Image b = f.renderer->Render(f.world);
  Fixture g;  // a second context and renderer
  const Image c = g.renderer->Render(g.world);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_TRUE(a.rgb == c.rgb);
}

TEST(Renderer, PerspectiveCameraLooksAtItsTarget) {
  Fixture top;
  const Image flat = top.renderer->Render(top.world);
  scene::Scene scene = KnownScene();
  const auto context = CreateOsMesaContext();
  RenderConfig config = top.config;
  config.camera = config::CameraMode::kPerspective;
  config.eye = {-6, -6, 5};
  config.target = {0, 2, 0.5};
  Renderer r(config, scene, context.get());
  const Image img = r.Render(top.world);
  EXPECT_FALSE(img.rgb == flat.rgb);
  const Eigen::Vector2d centre = r.Project(config.target);
  EXPECT_NEAR(centre.x(), 320, 1.0);
  EXPECT_NEAR(centre.y(), 240, 1.0);
  // The target is the obstacle's centre: its colour fills the image centre.
  EXPECT_TRUE(Orange(img.Pixel(320, 240)));
}

TEST(Renderer, ChaseCameraKeepsTheRobotInView) {
  Fixture top;
  const scene::Scene scene = KnownScene();
  const auto context = CreateOsMesaContext();
  RenderConfig config = top.config;
  config.camera = config::CameraMode::kChase;
  Renderer r(config, scene, context.get());
  for (const Eigen::Vector3d& pose : {Eigen::Vector3d(-2, 1, 0.3), Eigen::Vector3d(3, -2, 2.5)}) {
    const WorldSnapshot w = UprightSnapshot(scene.robot, pose.x(), pose.y(), pose.z(), 0.0);
    const Image img = r.Render(w);
    // The roof behind the heading arrow.
    const Eigen::Vector2d p =
        r.Project(w.robot.chassis.position + w.robot.chassis.orientation * Eigen::Vector3d(-0.28, 0, 0.1));
    EXPECT_NEAR(p.x(), 320, 40) << "robot not centred left-right";
    ASSERT_GT(p.y(), 0);
    ASSERT_LT(p.y(), 480);
    EXPECT_TRUE(Bluish(img.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()))));
  }
}

// An obstacle between the chase camera and the robot is faded: the robot shows through
// it (still bluish), tinted by it (not the colour it has without the obstacle).
TEST(Renderer, ChaseCameraFadesAnObstacleThatHidesTheRobot) {
  scene::Scene scene = KnownScene();
  scene.obstacles[0].shape.height = 3.0;  // a tall post
  const auto context = CreateOsMesaContext();
  RenderConfig config;
  config.width = 640;
  config.height = 480;
  config.bounds = {-4, -1, 4, 4};
  config.assets = kAssets;
  config.camera = config::CameraMode::kChase;
  Renderer r(config, scene, context.get());
  // Heading +x: the camera stands 3 m behind the body and 1.8 m up; the post 1.2 m behind.
  WorldSnapshot w = UprightSnapshot(scene.robot, 0.0, 0.0, 0.0, 0.0);
  controllers::BodyPose post;
  post.position = w.robot.chassis.position + Eigen::Vector3d(-1.2, 0, 0);
  post.position.z() = 1.5;
  w.obstacles.push_back(post);
  WorldSnapshot alone = w;
  alone.obstacles[0].position = {10.0, 10.0, 1.5};  // out of sight
  const auto count = [](const Image& img, bool (*test)(const std::uint8_t*)) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) n += test(img.Pixel(x, y)) ? 1 : 0;
    return n;
  };
  const Image behind = r.Render(w);
  const Image clear = r.Render(alone);
  const int robot = count(clear, Bluish), through = count(behind, Bluish);
  ASSERT_GT(robot, 500);
  // Drawn opaque, the post would hide most of the body; faded, most of it shows.
  EXPECT_GT(through, robot / 2) << through << " of " << robot;
  EXPECT_FALSE(behind.rgb == clear.rgb);
}

TEST(Renderer, MissingMeshIsAnErrorNamingTheFile) {
  const scene::Scene scene = KnownScene();
  const auto context = CreateOsMesaContext();
  RenderConfig config;
  config.assets = "/nonexistent/assets";
  try {
    Renderer r(config, scene, context.get());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/assets/chassis.obj"), std::string::npos)
        << e.what();
  }
  const fs::path bad = fs::temp_directory_path() / ("bad_mesh_" + std::to_string(getpid()) + ".obj");
  std::ofstream(bad) << "this is not a mesh\n";
  EXPECT_THROW(LoadMesh(bad), std::runtime_error);
  fs::remove(bad);
}

TEST(Renderer, SceneNamedMeshReplacesTheDefaultUnscaled) {
  Fixture f;
  const Eigen::Vector3d corner(0.42, 2.42, 1.0);  // inside a 1 m cube at (0, 2), outside r = 0.25
  const Image plain = f.renderer->Render(f.world);
  const Eigen::Vector2d p = f.renderer->Project(corner);
  EXPECT_FALSE(Orange(plain.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()))));
  scene::Scene scene = KnownScene();
  scene.obstacles[0].shape.mesh = (kAssets / "box.obj").string();  // a 1 m cube, in metres
  Renderer r(f.config, scene, f.context.get());
  const Image img = r.Render(f.world);
  EXPECT_TRUE(Orange(img.Pixel(static_cast<int>(p.x()), static_cast<int>(p.y()))));
}

TEST(Renderer, UnreadableSceneMeshNamesTheKey) {
  Fixture f;
  const fs::path bad = fs::temp_directory_path() / ("junk_" + std::to_string(getpid()) + ".obj");
  std::ofstream(bad) << "junk junk junk\n";
  scene::Scene scene = KnownScene();
  scene.obstacles[0].shape.mesh = bad.string();
  try {
    Renderer r(f.config, scene, f.context.get());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles[0].shape.mesh: mesh '" + bad.string()), std::string::npos)
        << e.what();
  }
  fs::remove(bad);
}

TEST(Renderer, ProjectAssetsLoad) {
  for (const char* name : {"chassis.obj", "wheel.obj", "person.obj", "box.obj", "goal.obj"}) {
    const Mesh m = LoadMesh(kAssets / name);
    EXPECT_GT(m.indices.size(), 0u) << name;
    EXPECT_EQ(m.indices.size() % 3, 0u) << name;
  }
}

TEST(Renderer, RejectsBadSizesAndBounds) {
  const scene::Scene scene = KnownScene();
  const auto context = CreateOsMesaContext();
  RenderConfig config;
  config.assets = kAssets;
  config.width = 8;
  EXPECT_THROW(Renderer(config, scene, context.get()), std::invalid_argument);
  config.width = 64;
  config.bounds = {1, 1, 0, 2};
  EXPECT_THROW(Renderer(config, scene, context.get()), std::invalid_argument);
}

TEST(Renderer, PngIsValid) {
  Fixture f;
  const fs::path p = fs::temp_directory_path() / ("frame_" + std::to_string(getpid()) + ".png");
  WritePng(f.renderer->Render(f.world), p);
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string png = s.str();
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(static_cast<unsigned char>(png[18]) << 8 | static_cast<unsigned char>(png[19]), 640);
  EXPECT_FALSE(fs::exists(p.string() + ".partial"));
  fs::remove(p);
}

}  // namespace
}  // namespace testbed::render
