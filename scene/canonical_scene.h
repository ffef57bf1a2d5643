// The canonical text of a scene: every key the schema declares for it, defaults included,
// in declaration order, as config/yaml_writer.h writes YAML. Loading it gives the same
// scene back, so it is what `testbed export` prints; without its output block it is the
// experiment, which scene_hash identifies.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace testbed::scene {

std::string CanonicalSceneYaml(const Scene& scene);

// The canonical text without the output block: two runs with the same experiment text
// simulate the same thing, whatever they write.
std::string ExperimentYaml(const Scene& scene);

// FNV-1a 64 of ExperimentYaml(scene), as 16 lowercase hex digits: metrics.json's and
// comparison.json's scene_hash.
std::string SceneHash(const Scene& scene);

// FNV-1a 64 of any bytes, as 16 lowercase hex digits.
std::string Fnv1a64Hex(std::string_view bytes);

}  // namespace testbed::scene
