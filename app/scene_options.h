// The options by which the scene commands change the scene before it is read: --set and
// --unset, and the shorthands for them (--plant, --no-plots, --render). Each appends to
// the command's list of overrides, in the order given.
#pragma once

#include <string>
#include <vector>

#include "config/overrides.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

using Overrides = std::vector<config::Override>;

// --set KEY=VALUE and --unset KEY.
void AddOverrideOptions(CLI::App* command, Overrides* overrides);

// --plant NAME: --set plant=NAME, the name checked against the plants.
void AddPlantOption(CLI::App* command, Overrides* overrides);

// --no-plots (output.plots=false) and --render (output.render.enabled=true, `render_help`
// saying what it renders).
void AddOutputFlags(CLI::App* command, Overrides* overrides, const std::string& render_help);

}  // namespace testbed::app
