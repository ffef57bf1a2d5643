// The canonical text of a scene: every key the schema declares for it, defaults included,
// in declaration order, as config/yaml_writer.h writes YAML. Loading it gives the same
// scene back, so it is what `testbed export` prints and what scene_hash hashes.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace testbed::scene {

std::string CanonicalSceneYaml(const Scene& scene);

// FNV-1a 64 of CanonicalSceneYaml(scene), as 16 lowercase hex digits.
std::string SceneHash(const Scene& scene);

// FNV-1a 64 of any bytes, as 16 lowercase hex digits.
std::string Fnv1a64Hex(std::string_view bytes);

}  // namespace testbed::scene
