#include "app/schema_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/exit_code.h"
#include "config/schema_docs.h"
#include "scene/scene_schema.h"

namespace testbed::app {

CLI::App* AddSchemaCommand(CLI::App* app) {
  return app->add_subcommand(
      "schema", "Print every key of the scene format (type, unit, default, constraints) as Markdown tables");
}

int RunSchemaCommand() {
  config::DocTables tables;
  SchemaOf(config::Tag<scene::Scene>{}).Document("", "", &tables);
  std::printf("%s", config::MarkdownTables(tables).c_str());
  return kExitOk;
}

}  // namespace testbed::app
