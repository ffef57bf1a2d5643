// --assets DIR, the mesh directory of the commands that render, defaulting to where the
// installation keeps its meshes (app/install_layout.h).
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

// Sets `*assets` to the default, then adds the option that overrides it (an existing directory).
void AddAssetsOption(CLI::App* command, std::string* assets);

}  // namespace testbed::app
