#include "render/mesh_library.h"

#include <stdexcept>
#include <string>

#include "config/config_issue.h"

namespace testbed::render {
namespace {

// A scene-named mesh, or none when the scene names none; errors name the scene key.
std::optional<Mesh> SceneMesh(const scene::Scene& scene, const std::string& key, const std::string& path) {
  if (path.empty()) return std::nullopt;
  try {
    return LoadMesh(path);
  } catch (const std::runtime_error& e) {
    const auto place = scene.file_key_places.find(key);
    throw config::InputError((place != scene.file_key_places.end() ? place->second : scene.source_path) +
                             ": " + key + ": " + e.what());
  }
}

// One of the project's meshes: missing, the installation (or --assets) is at fault; bad
// input either way (exit 2), found before anything runs.
Mesh ProjectMesh(const std::filesystem::path& assets, const char* name) {
  try {
    return LoadMesh(assets / name);
  } catch (const std::runtime_error& e) {
    throw config::InputError(std::string(e.what()) +
                             " (the project's meshes: --assets DIR or TESTBED_ASSETS=DIR)");
  }
}

}  // namespace

MeshLibrary LoadMeshes(const scene::Scene& scene, const std::filesystem::path& assets) {
  MeshLibrary m;
  m.chassis_custom = SceneMesh(scene, "robot.chassis_mesh", scene.robot.chassis_mesh);
  m.wheel_custom = SceneMesh(scene, "robot.wheel_mesh", scene.robot.wheel_mesh);
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    m.obstacle_custom.push_back(
        SceneMesh(scene, "obstacles[" + std::to_string(i) + "].shape.mesh", scene.obstacles[i].shape.mesh));
  }
  m.chassis = ProjectMesh(assets, "chassis.obj");
  m.wheel = ProjectMesh(assets, "wheel.obj");
  m.person = ProjectMesh(assets, "person.obj");
  m.box = ProjectMesh(assets, "box.obj");
  m.goal = ProjectMesh(assets, "goal.obj");
  m.sphere = ProjectMesh(assets, "sphere.obj");
  m.chevron = ProjectMesh(assets, "chevron.obj");
  return m;
}

}  // namespace testbed::render
