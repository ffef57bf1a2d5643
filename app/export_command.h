// `testbed export`: the effective scene (the file with its overrides, every default filled
// in) as canonical YAML on stdout. Loading it gives the same scene, and the FNV-1a hash of
// it without its output block is the scene_hash of the scene's metrics.json.
#pragma once

#include <string>

#include "app/scene_options.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct ExportArgs {
  std::string scene;    // the scene file
  Overrides overrides;  // --plant, --set, --unset, in order
};

// Adds `export` and its options to `app`; returns the command.
CLI::App* AddExportCommand(CLI::App* app, ExportArgs* args);

int RunExportCommand(const ExportArgs& args);

}  // namespace testbed::app
