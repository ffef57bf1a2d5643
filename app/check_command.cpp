#include "app/check_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/exit_code.h"
#include "app/progress_option.h"
#include "app/run_outputs.h"
#include "app/timed_run.h"
#include "config/yaml_document.h"
#include "outputs/expectations.h"
#include "outputs/output_stage.h"
#include "scene/law_loader.h"
#include "scene/scene_loader.h"

namespace testbed::app {
namespace {

// Where the scene's name was given: the override that set it, else the `name` key of its
// file (the key is required, so there is one).
config::Source NamePlace(const std::string& text, const std::string& label, const Overrides& overrides) {
  config::Node root = scene::ParseSceneDocument(text, label);
  config::ApplyOverrides(overrides, &root, scene::SceneOverrideSchema());
  const config::Node::Entry* name = root.FindEntry("name");
  if (name == nullptr) return {std::make_shared<const std::string>(label)};  // line 1, column 1
  return name->value.source.option ? name->value.source : name->key_source;
}

// Every scene, loaded and checked before any runs: a bad one is exit 2 with nothing
// written. With --out, each writes to DIR/<name>, so names must differ.
struct Loaded {
  scene::ValidScene scene;
  std::shared_ptr<const controllers::Controller> law;  // built once: a bad plug-in is exit 2 here
};

std::vector<Loaded> LoadAll(const CheckArgs& a) {
  std::vector<Loaded> loaded;
  for (size_t i = 0; i < a.scenes.size(); ++i) {
    const std::string& path = a.scenes[i];
    const std::string text = config::ReadDocumentFile(path, "scene");  // kept: standard input is read once
    scene::ValidScene valid = scene::LoadSceneFromString(text, config::DocumentLabel(path), a.overrides);
    std::shared_ptr<const controllers::Controller> law = scene::LoadLaw(valid);
    loaded.push_back({std::move(valid), std::move(law)});
    if (a.out.empty()) continue;
    for (size_t k = 0; k < i; ++k) {
      if (loaded[k].scene->name != loaded[i].scene->name) continue;
      throw config::SceneError(NamePlace(text, loaded[i].scene->source_path, a.overrides), "name",
                               "scene name '" + loaded[i].scene->name + "' is also the name of " + a.scenes[k] +
                                   "; with --out each scene writes to DIR/<name>");
    }
  }
  return loaded;
}

// Runs one scene against its expectations (writing its outputs into `dir` when given);
// returns whether they all held.
bool Check(const std::string& path, const Loaded& loaded, outputs::OutputDirectory* dir, ProgressBar::Mode progress) {
  const scene::ValidScene& valid = loaded.scene;
  const scene::Scene& scene = valid;
  if (scene.expect.empty()) {
    std::printf("SKIP %s: no expect: block\n", path.c_str());
    return true;
  }
  const TimedRun run = RunTimed(valid, loaded.law, progress, scene.name);
  if (dir != nullptr) {  // no plots: check never draws
    Writing(*dir, [&] { return outputs::WriteOutputs({{{dir->staging(), &scene, &run.result, ""}}}); });
    Commit(*dir);
  }
  const std::vector<std::string> failures = outputs::CheckExpectations(scene.expect, run.result.metrics);
  if (failures.empty()) {
    std::printf("PASS %s\n", path.c_str());
    return true;
  }
  for (const std::string& f : failures) std::printf("FAIL %s: %s\n", path.c_str(), f.c_str());
  return false;
}

}  // namespace

CLI::App* AddCheckCommand(CLI::App* app, CheckArgs* a) {
  CLI::App* check = app->add_subcommand("check", "Run scenes and compare with their expect: blocks");
  check->add_option("scenes", a->scenes, "Scene files (YAML)")->required();
  check->add_option("--out,-o", a->out, "Also write each run's outputs to DIR/<scene name>");
  AddOverrideOptions(check, &a->overrides);
  AddProgressOption(check, &a->progress);
  return check;
}

int RunCheckCommand(const CheckArgs& a) {
  const std::vector<Loaded> loaded = LoadAll(a);
  std::vector<outputs::OutputDirectory> dirs;  // claimed before any run: a refusal is exit 2
  if (!a.out.empty()) {
    for (const Loaded& l : loaded) {
      const scene::Scene& scene = l.scene;
      dirs.push_back(outputs::OutputDirectory::Claim(std::filesystem::path(a.out) / scene.name, RunNames(false)));
    }
  }
  int failed = 0;
  for (size_t i = 0; i < loaded.size(); ++i) {
    failed += !Check(a.scenes[i], loaded[i], dirs.empty() ? nullptr : &dirs[i], ProgressMode(false, a.progress));
  }
  std::printf("%zu scene(s), %d failed\n", loaded.size(), failed);
  return failed == 0 ? kExitOk : kExitFailed;
}

}  // namespace testbed::app
