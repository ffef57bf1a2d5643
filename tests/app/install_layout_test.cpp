// Where the command line looks for the project's meshes: $TESTBED_ASSETS alone, else the
// installation's share/testbed/assets, then the build tree's assets/ beside the
// executable; a missing mesh names every place looked at, in order.
#include "app/install_layout.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_files.h"

namespace testbed::app {
namespace {

namespace fs = std::filesystem;
using Paths = std::vector<fs::path>;
using testing_files::Capture;

TEST(InstallLayout, WithoutTestbedAssetsTheInstalledPlaceComesFirst) {
  unsetenv("TESTBED_ASSETS");
  const fs::path bin = ExecutableDir();
  const Paths both = {bin.parent_path() / "share" / "testbed" / "assets", bin / "assets"};
  if (fs::is_directory(both[0]) || fs::is_directory(both[1])) GTEST_SKIP() << "meshes beside the test";
  EXPECT_EQ(AssetDirCandidates(), both);
  EXPECT_EQ(DefaultAssetDir(), both.back());  // neither exists: the last
  EXPECT_EQ(AssetSearchPath(DefaultAssetDir()), both);
  EXPECT_EQ(AssetSearchPath("/elsewhere"), Paths{"/elsewhere"});  // --assets: that one alone
}

TEST(InstallLayout, TestbedAssetsIsTheOnlyPlaceWhenSet) {
  setenv("TESTBED_ASSETS", "/nowhere/assets", 1);
  EXPECT_EQ(AssetDirCandidates(), Paths{"/nowhere/assets"});
  EXPECT_EQ(DefaultAssetDir(), "/nowhere/assets");
  EXPECT_EQ(AssetSearchPath(DefaultAssetDir()), Paths{"/nowhere/assets"});
  setenv("TESTBED_ASSETS", "", 1);  // empty: as unset
  EXPECT_EQ(AssetDirCandidates().size(), 2u);
  unsetenv("TESTBED_ASSETS");
}

// A copy of `testbed` whose directory holds no assets/ (its libraries through a link):
// a rendered run is refused naming the installed place, then the build tree's.
TEST(InstallLayout, AMissingMeshNamesEveryPlaceTheCommandLineLooked) {
  const fs::path dir = fs::canonical(testing_files::FreshDir("install_layout", "bare", true));
  fs::create_directories(dir / "bin");
  fs::copy_file(TESTBED_CLI, dir / "bin" / "testbed");
  fs::create_directory_symlink(fs::path(TESTBED_CLI).parent_path() / "lib", dir / "bin" / "lib");
  const std::string run = (dir / "bin" / "testbed").string() + " run -q " + TESTBED_SOURCE_DIR +
                          "/scenes/regression/head-on-none.yaml --render --set output.render.fps=1 --out " +
                          (dir / "out").string();
  const testing_files::CommandResult r = Capture("env -u TESTBED_ASSETS " + run);
  EXPECT_EQ(r.code, 2) << r.out;
  const std::string installed = (dir / "share" / "testbed" / "assets" / "chassis.obj").string();
  const std::string beside = (dir / "bin" / "assets" / "chassis.obj").string();
  EXPECT_NE(r.out.find("the project's mesh 'chassis.obj' is missing: looked for '" + installed + "', then '" + beside +
                       "' (the project's meshes: --assets DIR or TESTBED_ASSETS=DIR)"),
            std::string::npos)
      << r.out;
  const testing_files::CommandResult set = Capture("TESTBED_ASSETS=" + (dir / "none").string() + " " + run);
  EXPECT_EQ(set.code, 2) << set.out;
  EXPECT_NE(set.out.find("looked for '" + (dir / "none" / "chassis.obj").string() + "' (the project's meshes"),
            std::string::npos)
      << set.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace testbed::app
