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

// --set KEY=VALUE and --unset KEY. A --set value without '=' (`--set controller.cost ppf`)
// is bad input when the command line is parsed, before the words after it are taken for
// other arguments.
void AddOverrideOptions(CLI::App* command, Overrides* overrides);

// --plant NAME: --set plant=NAME, the name checked against the plants.
void AddPlantOption(CLI::App* command, Overrides* overrides);

// --no-plots (output.plots=false) and --render (output.render.enabled=true, `render_help`
// saying what it renders).
void AddOutputFlags(CLI::App* command, Overrides* overrides, const std::string& render_help);

// The message for a --set value without '=', e.g. "--set 'controller.cost ppf': expected
// KEY=VALUE (e.g. --set controller.cost=ppf)"; "" when `text` has one.
std::string MissingEqualsMessage(const std::string& text);

}  // namespace testbed::app
