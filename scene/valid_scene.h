// A scene every rule of which holds (ValidateScene): what RunScene runs. The loader makes
// one from a document it has checked once (blaming the document's place); the constructor
// makes one from a scene built in code with the same check. Nothing checks it again.
#pragma once

#include <string>
#include <string_view>

#include "config/validation_proof.h"
#include "scene/scene.h"

namespace testbed::config {
struct Node;
}  // namespace testbed::config

namespace testbed::scene {

class ValidScene {
 public:
  // Checks `scene` with ValidateScene; throws config::ConfigError (its what() starts with
  // `context`) naming the first problem.
  explicit ValidScene(Scene scene, std::string_view context = "ValidScene");

  const Scene& get() const { return scene_; }
  operator const Scene&() const { return scene_; }  // a valid scene is a scene
  const Scene& operator*() const { return scene_; }
  const Scene* operator->() const { return &scene_; }

  // A sweep's per-run seed, set after the check because it depends on whether the scene
  // has sensing; checked by the seed's own rule. Throws config::ConfigError.
  void SetSeed(long seed);

  // What the plants, the collision world and the controllers built from this scene
  // accept instead of checking their part again.
  config::ValidationProof proof() const { return {}; }

 private:
  struct Checked {};
  ValidScene(Scene scene, Checked);
  friend ValidScene SceneFromDocument(const config::Node& root, const std::string& file_label);

  Scene scene_;
};

}  // namespace testbed::scene
