#include "app/export_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/exit_code.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"

namespace testbed::app {

CLI::App* AddExportCommand(CLI::App* app, ExportArgs* a) {
  CLI::App* exporter = app->add_subcommand(
      "export", "Print the effective scene (the file with its overrides, every default filled in) as "
                "canonical YAML; metrics.json's scene_hash is the FNV-1a hash of this text without its output block");
  exporter->add_option("scene", a->scene, "Scene file (YAML)")->required();
  AddPlantOption(exporter, &a->overrides);
  AddOverrideOptions(exporter, &a->overrides);
  return exporter;
}

int RunExportCommand(const ExportArgs& a) {
  const scene::Scene scene = scene::LoadScene(a.scene, a.overrides);
  std::printf("# The effective scene of %s (testbed export); scene_hash %s\n%s", a.scene.c_str(),
              scene::SceneHash(scene).c_str(), scene::CanonicalSceneYaml(scene).c_str());
  return kExitOk;
}

}  // namespace testbed::app
