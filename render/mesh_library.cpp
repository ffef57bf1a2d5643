#include "render/mesh_library.h"

#include <stdexcept>
#include <string>

#include "config/config_issue.h"
#include "config/scene_error.h"

namespace testbed::render {
namespace {

// A scene-named mesh, or none when the scene names none; errors name the scene key.
std::optional<Mesh> SceneMesh(const scene::Scene& scene, const std::string& key, const std::string& path) {
  if (path.empty()) return std::nullopt;
  try {
    return LoadMesh(path);
  } catch (const std::runtime_error& e) {
    const auto place = scene.key_sources.find(key);
    throw config::InputError((place != scene.key_sources.end() ? config::PlaceText(place->second) : scene.source_path) +
                             ": " + key + ": " + e.what());
  }
}

constexpr const char* kWhereFrom = " (the project's meshes: --assets DIR or TESTBED_ASSETS=DIR)";

// One of the project's meshes, from the first directory that holds it: missing or bad, the
// installation (or --assets) is at fault; bad input either way (exit 2), found before
// anything runs. A missing one names every path looked at, in order.
Mesh ProjectMesh(const std::vector<std::filesystem::path>& dirs, const char* name) {
  std::string looked;
  for (const std::filesystem::path& dir : dirs) {
    const std::filesystem::path path = dir / name;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      looked += (looked.empty() ? "'" : ", then '") + path.string() + "'";
      continue;
    }
    try {
      return LoadMesh(path);
    } catch (const std::runtime_error& e) {
      throw config::InputError(e.what() + std::string(kWhereFrom));
    }
  }
  throw config::InputError("the project's mesh '" + std::string(name) + "' is missing: looked for " + looked +
                           kWhereFrom);
}

}  // namespace

MeshLibrary LoadMeshes(const scene::Scene& scene, const std::vector<std::filesystem::path>& asset_dirs) {
  MeshLibrary m;
  m.chassis_custom = SceneMesh(scene, "robot.chassis_mesh", scene.robot.chassis_mesh);
  m.wheel_custom = SceneMesh(scene, "robot.wheel_mesh", scene.robot.wheel_mesh);
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    m.obstacle_custom.push_back(
        SceneMesh(scene, "obstacles[" + std::to_string(i) + "].shape.mesh", scene.obstacles[i].shape.mesh));
  }
  m.chassis = ProjectMesh(asset_dirs, "chassis.obj");
  m.wheel = ProjectMesh(asset_dirs, "wheel.obj");
  m.person = ProjectMesh(asset_dirs, "person.obj");
  m.box = ProjectMesh(asset_dirs, "box.obj");
  m.goal = ProjectMesh(asset_dirs, "goal.obj");
  m.sphere = ProjectMesh(asset_dirs, "sphere.obj");
  m.chevron = ProjectMesh(asset_dirs, "chevron.obj");
  return m;
}

}  // namespace testbed::render
