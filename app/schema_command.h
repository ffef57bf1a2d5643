// `testbed schema`: every key of the scene format (type, unit, default, constraints) as
// Markdown tables, as docs/scene-format.md holds them. It takes no options, so it has no
// Args struct.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

// Adds `schema` to `app`; returns the command.
CLI::App* AddSchemaCommand(CLI::App* app);

int RunSchemaCommand();

}  // namespace testbed::app
