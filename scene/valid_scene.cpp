#include "scene/valid_scene.h"

#include <utility>

#include "config/config_issue.h"
#include "scene/scene_schema.h"
#include "scene/scene_validation.h"

namespace testbed::scene {

ValidScene::ValidScene(Scene scene, std::string_view context) : scene_(std::move(scene)) {
  config::ThrowIfIssue(context, ValidateScene(scene_));
}

ValidScene::ValidScene(Scene scene, Checked) : scene_(std::move(scene)) {}

void ValidScene::SetSeed(long seed) {
  const long before = scene_.seed;
  scene_.seed = seed;
  if (config::MaybeIssue issue = SchemaOf(config::Tag<Scene>{}).CheckKey("seed", scene_)) {
    scene_.seed = before;  // still the valid scene it was
    throw config::ConfigError("ValidScene::SetSeed", *issue);
  }
}

}  // namespace testbed::scene
