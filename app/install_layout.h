// Where the command line finds its data at run time, relative to its own executable (so
// that a build tree and an installed, relocated package both work) unless the
// environment says otherwise: never a path compiled in from the source tree.
#pragma once

#include <filesystem>

namespace testbed::app {

// The directory of the running executable (/proc/self/exe); empty when unknown.
std::filesystem::path ExecutableDir();

// The project's meshes: $TESTBED_ASSETS when set and not empty; else
// <bin>/../share/testbed/assets (installed) when it exists; else <bin>/assets (the build
// tree's link to the repository's assets/). A missing directory is reported when a mesh
// is loaded from it.
std::filesystem::path DefaultAssetDir();

}  // namespace testbed::app
