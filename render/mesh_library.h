// Every mesh a run's frames draw, each parsed once: the project's (assets/) and the ones a
// scene names (robot.chassis_mesh, robot.wheel_mesh, obstacles[i].shape.mesh). Loaded
// before a run starts, so that a bad mesh is bad input and nothing is run or written; one
// library serves every renderer of the run (both plants of `compare`).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "render/mesh.h"
#include "scene/scene.h"

namespace testbed::render {

struct MeshLibrary {
  Mesh chassis, wheel, person, box, goal, sphere, chevron;  // the project's, from assets/
  std::optional<Mesh> chassis_custom, wheel_custom;  // the scene's, when it names them
  std::vector<std::optional<Mesh>> obstacle_custom;  // one per scene obstacle
};

// The project's meshes, each from the first of `asset_dirs` that holds it
// (config::InputError naming every path looked at, in order, when none does: the
// installation or --assets is at fault), and the scene's (config::InputError
// "FILE: KEY: mesh 'PATH': reason" when assimp cannot read one: bad input).
MeshLibrary LoadMeshes(const scene::Scene& scene, const std::vector<std::filesystem::path>& asset_dirs);

}  // namespace testbed::render
