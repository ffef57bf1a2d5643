#include "scene/law_loader.h"

#include "config/key_path.h"
#include "config/scene_error.h"

namespace testbed::scene {

std::unique_ptr<controllers::Controller> LoadLaw(const ValidScene& valid) {
  const Scene& scene = valid;
  try {
    return controllers::MakeController(scene.controller, scene.robot.wheelbase, valid.proof());
  } catch (const config::ConfigError& e) {
    // Blame the key the scene wrote; else the controller block; else the file.
    const std::string key = config::ChildKey("controller", e.issue().key());
    for (const std::string& at : {key, std::string("controller.type"), std::string("controller")}) {
      const auto place = scene.key_sources.find(at);
      if (place != scene.key_sources.end()) throw config::SceneError(place->second, key, e.issue().message);
    }
    config::Source file;
    file.label = std::make_shared<const std::string>(scene.source_path.empty() ? "<scene>" : scene.source_path);
    throw config::SceneError(file, key, e.issue().message);
  }
}

}  // namespace testbed::scene
