// Draws a WorldSnapshot of a scene into an image: ground with a 1 m grid, the robot from
// its meshes (chassis and four wheels), obstacles (person cylinders, boxes, spheres as
// cylinders), the goal ring, the robot's trail and the obstacles' paths; directional
// light with Lambert shading; 4x MSAA. Cameras: top-down orthographic over the bounds (the
// paper's view), a fixed perspective view, or a chase camera behind the robot.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/mesh_library.h"
#include "render/world_snapshot.h"
#include "scene/scene.h"

namespace testbed::render {

struct RenderConfig {
  int width = 1280;   // pixels
  int height = 720;   // pixels
  int samples = 4;    // MSAA samples (clamped to what the context offers)
  // World rectangle that must be visible (m): xmin, ymin, xmax, ymax. It is widened to the
  // image's aspect ratio, centred.
  Eigen::Vector4d bounds = {-5, -5, 5, 5};
  std::filesystem::path assets = "assets";  // chassis.obj, wheel.obj, person.obj, box.obj, goal.obj
  config::CameraMode camera = config::CameraMode::kTopDown;
  // kPerspective: eye and target (m); when eye == target both come from the bounds (looking
  // at their centre from the south-west, 42° above the horizon, the whole rectangle in view).
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

class Renderer {
 public:
  // Creates GL objects in `context` (which must outlive the renderer) and loads the
  // meshes. Throws std::invalid_argument for a bad size and std::runtime_error for a
  // mesh that cannot be loaded or a framebuffer that cannot be made.
  Renderer(const RenderConfig& config, const scene::Scene& scene, GlContext* context);
  // Same, with meshes already loaded (config.assets is then not read).
  Renderer(const RenderConfig& config, const scene::Scene& scene, const MeshLibrary& meshes,
           GlContext* context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image Render(const WorldSnapshot& world);

  // Pixel (column, row from the top) where the world point lands (m), with the camera of
  // the last Render (the chase camera moves with the robot).
  Eigen::Vector2d Project(const Eigen::Vector3d& world) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::render
