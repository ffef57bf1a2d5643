// The meshes a rendered run needs are all read before it runs, and a bad one is bad input
// that names where it was given.
#include "render/mesh_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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
    LoadMeshes(scene, kAssets);
    FAIL() << "a file that is no mesh was accepted";
  } catch (const config::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(scene_file.string() + ":5:17: robot.chassis_mesh: mesh '", 0), 0u) << what;
  }
}

TEST(MeshLibrary, AnEmptyAssetFolderIsBadInput) {
  const fs::path empty = testing_files::FreshDir("meshes", "empty", true);
  const scene::Scene scene = scene::LoadSceneFromString("name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", "t.yaml");
  try {
    LoadMeshes(scene, empty);
    FAIL() << "an empty asset folder was accepted";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chassis.obj': no such file (the project's meshes"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(LoadMeshes(scene, kAssets));
}

}  // namespace
}  // namespace testbed::render
