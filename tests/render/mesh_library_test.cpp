// The meshes a rendered run needs are all read before it runs, and a bad one is bad input
// that names where it was given.
#include "render/mesh_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/config_issue.h"
#include "scene/scene_loader.h"
#include "tests/test_files.h"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(TESTBED_SOURCE_DIR) / "assets";

TEST(MeshLibrary, AnUnreadableSceneMeshNamesItsFileLineAndKey) {
  const fs::path dir = testing_files::FreshDir("meshes", "garbage", true);
  std::ofstream(dir / "junk.obj") << "this is not a mesh\n";
  const fs::path scene_file = dir / "scene.yaml";
  std::ofstream(scene_file) << "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n"
                               "robot:\n  chassis_mesh: junk.obj\n";
  const scene::Scene scene = scene::LoadScene(scene_file.string());
  try {
    LoadMeshes(scene, {kAssets});
    FAIL() << "a file that is no mesh was accepted";
  } catch (const config::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(scene_file.string() + ":5:17: robot.chassis_mesh: mesh '", 0), 0u) << what;
  }
}

const char* const kScene = "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n";

// The message LoadMeshes throws for the project's meshes in `dirs`, or "" when it loads them.
std::string MissingMesh(const std::vector<fs::path>& dirs) {
  try {
    LoadMeshes(scene::LoadSceneFromString(kScene, "t.yaml"), dirs);
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshLibrary, AnEmptyAssetFolderIsBadInput) {
  const fs::path empty = testing_files::FreshDir("meshes", "empty", true);
  EXPECT_EQ(MissingMesh({empty}), "the project's mesh 'chassis.obj' is missing: looked for '" +
                                      (empty / "chassis.obj").string() +
                                      "' (the project's meshes: --assets DIR or TESTBED_ASSETS=DIR)");
  EXPECT_EQ(MissingMesh({kAssets}), "");
}

// The installed and the build tree's places, say: a missing mesh names both, in order.
TEST(MeshLibrary, AMissingMeshNamesEveryPathLookedAtInOrder) {
  const fs::path first = testing_files::FreshDir("meshes", "first", true);
  const fs::path second = testing_files::FreshDir("meshes", "second", false);  // not even a directory
  EXPECT_EQ(MissingMesh({first, second}), "the project's mesh 'chassis.obj' is missing: looked for '" +
                                              (first / "chassis.obj").string() + "', then '" +
                                              (second / "chassis.obj").string() +
                                              "' (the project's meshes: --assets DIR or TESTBED_ASSETS=DIR)");
  // Each mesh from the first directory that holds it; one there that is no mesh is not passed over.
  EXPECT_EQ(MissingMesh({first, kAssets}), "");
  std::ofstream(first / "wheel.obj") << "not a mesh\n";
  const std::string unreadable = MissingMesh({first, kAssets});
  EXPECT_EQ(unreadable.rfind("mesh '" + (first / "wheel.obj").string() + "': cannot read it", 0), 0u) << unreadable;
}

}  // namespace
}  // namespace testbed::render
