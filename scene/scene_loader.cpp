// Reads a scene file into a Scene through its schema (scene/scene_schema.h): parsing is
// strict (unknown, repeated and unused keys, types, finiteness), then every rule of
// ValidateScene runs; the first problem is reported at the node that caused it.
#include "scene/scene_loader.h"

#include <utility>

#include "common/file_sha256.h"
#include "config/scalars.h"
#include "config/yaml_document.h"
#include "scene/scene_schema.h"
#include "scene/scene_validation.h"

namespace testbed::scene {
namespace {

// The node a validation issue names: the first of its keys the document sets, else the
// nearest node above the first key.
[[noreturn]] void Blame(const config::Node& root, const config::ConfigIssue& issue) {
  const config::Node* fallback = &root;
  for (size_t k = 0; k < issue.keys.size(); ++k) {
    std::string error;
    const config::KeyPath path = config::ParseKeyPath(issue.keys[k], 1, &error);
    const config::Node* at = &root;
    size_t depth = 0;
    for (; depth < path.size(); ++depth) {
      const config::KeySegment& seg = path[depth];
      const config::Node* next = nullptr;
      if (seg.is_index()) {
        if (at->IsSequence() && seg.index < at->items.size()) next = &at->items[seg.index];
      } else if (at->IsMap()) {
        next = at->Find(seg.key);
      }
      if (!next) break;
      at = next;
    }
    if (!path.empty() && depth == path.size()) throw SceneError(at->source, issue.keys[k], issue.message);
    if (k == 0) fallback = at;
  }
  throw SceneError(fallback->source, issue.key(), issue.message);
}

// Obstacles the document leaves unnamed get their default names ("" stays an error).
void NameUnnamedObstacles(const config::Node& root, std::vector<ObstacleConfig>* obstacles) {
  const config::Node* list = root.Find("obstacles");
  for (size_t i = 0; i < obstacles->size(); ++i) {
    const config::Node& entry = list->items[i];
    if (!entry.IsMap() || !entry.Find("name")) (*obstacles)[i].name = DefaultObstacleName(i);
  }
}

// The place of every file key and plug-in key the document sets (see Scene::key_sources).
void RecordKeySources(const config::Node& root, Scene* scene) {
  const auto record = [scene](const config::Node* node, const std::string& key) {
    if (node != nullptr) scene->key_sources[key] = node->source;
  };
  if (const config::Node* controller = root.Find("controller")) {
    record(controller, "controller");
    for (const char* key : {"type", "library", "library_sha256", "params"}) {
      record(controller->Find(key), config::ChildKey("controller", key));
    }
  }
  if (const config::Node* robot = root.Find("robot")) {
    record(robot->Find("chassis_mesh"), "robot.chassis_mesh");
    record(robot->Find("wheel_mesh"), "robot.wheel_mesh");
  }
  const config::Node* list = root.Find("obstacles");
  for (size_t i = 0; list != nullptr && i < list->items.size(); ++i) {
    const config::Node* shape = list->items[i].Find("shape");
    record(shape != nullptr ? shape->Find("mesh") : nullptr,
           config::ChildKey(config::IndexKey("obstacles", i), "shape.mesh"));
  }
}

// A plug-in's library_sha256: what the file's bytes hash to now, and an error at the key
// when the scene gave another (the library changed since the scene was written).
void PinLibrary(const config::Node& root, Scene* scene) {
  auto* plugin = std::get_if<controllers::PluginConfig>(&scene->controller.law);
  if (!plugin) return;
  const config::Node& controller = *root.Find("controller");
  const std::optional<std::string> sha = common::FileSha256(plugin->library);
  if (!sha) config::Fail(*controller.Find("library"), "controller.library", "cannot read '" + plugin->library + "'");
  if (!plugin->library_sha256.empty() && plugin->library_sha256 != *sha) {
    config::Fail(*controller.Find("library_sha256"), "controller.library_sha256",
                 "'" + plugin->library + "' has changed since the scene was written: its SHA-256 is " + *sha +
                     ", the scene's " + plugin->library_sha256);
  }
  plugin->library_sha256 = *sha;
}

}  // namespace

const config::OverrideSchema& SceneOverrideSchema() {
  static const config::OverrideSchema schema = config::OverrideSchemaOf(SchemaOf(config::Tag<Scene>{}));
  return schema;
}

config::Node ParseSceneDocument(const std::string& yaml_text, const std::string& file_label) {
  return config::ParseYamlDocument(yaml_text, file_label, "scene", "name, start and goal");
}

ValidScene LoadSceneFromString(const std::string& yaml_text, const std::string& file_label,
                               const std::vector<config::Override>& overrides) {
  config::Node root = ParseSceneDocument(yaml_text, file_label);
  config::ApplyOverrides(overrides, &root, SceneOverrideSchema());
  return SceneFromDocument(root, file_label);
}

ValidScene SceneFromDocument(const config::Node& root, const std::string& file_label) {
  Scene scene;
  config::ReadMap(SchemaOf(config::Tag<Scene>{}), root, "", &scene);
  NameUnnamedObstacles(root, &scene.obstacles);
  RecordKeySources(root, &scene);
  PinLibrary(root, &scene);
  scene.source_path = file_label;
  if (const config::MaybeIssue issue = ValidateScene(scene)) Blame(root, *issue);
  return ValidScene(std::move(scene), ValidScene::Checked{});
}

ValidScene LoadScene(const std::string& path, const std::vector<config::Override>& overrides) {
  const std::string text = config::ReadDocumentFile(path, "scene");
  return LoadSceneFromString(text, config::DocumentLabel(path), overrides);
}

}  // namespace testbed::scene
