#include "scene/canonical_scene.h"

#include <algorithm>
#include <cstdint>

#include "config/yaml_writer.h"
#include "scene/scene_schema.h"

namespace testbed::scene {

std::string CanonicalSceneYaml(const Scene& scene) {
  return config::WriteYaml(config::WriteMap(SchemaOf(config::Tag<Scene>{}), scene));
}

std::string ExperimentYaml(const Scene& scene) {
  config::Node root = config::WriteMap(SchemaOf(config::Tag<Scene>{}), scene);
  std::erase_if(root.entries, [](const config::Node::Entry& e) { return e.key == kOutputKey; });
  return config::WriteYaml(root);
}

std::string SceneHash(const Scene& scene) { return Fnv1a64Hex(ExperimentYaml(scene)); }

std::string Fnv1a64Hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) hex[static_cast<size_t>(i)] = kDigits[h & 0xF];
  return hex;
}

}  // namespace testbed::scene
