// `--set KEY=VALUE` and `--unset KEY` as the command line gives them, applied in order to
// a scene's document before it is read: an override is then validated exactly like the
// file, and every problem in it is a SceneError naming the option and its column.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "config/key_path.h"
#include "config/node.h"
#include "config/schema.h"

namespace testbed::config {

struct Override {
  enum class Kind { kSet, kUnset };
  Kind kind = Kind::kSet;
  std::string text;   // "controller.R=[5, 0]" (set) or "controller.apf" (unset)
  std::string label;  // how messages name it; "" = "--set TEXT" / "--unset TEXT"
};

Override Set(std::string text, std::string label = "");
Override Unset(std::string text, std::string label = "");

// Set: KEY's value becomes VALUE (one YAML value, a whole subtree for a map or sequence);
// missing maps on the way are created, and `seq[N]` with N = its length appends. Unset:
// KEY is removed if present (a declared key the scene does not set is no error).
// `declared` says whether the schema has a key path, so that `--unset` rejects a typo.
void ApplyOverrides(const std::vector<Override>& overrides, Node* root,
                    const std::function<bool(const KeyPath&)>& declared,
                    const std::vector<std::string>& top_level_keys);

template <class T>
void ApplyOverrides(const std::vector<Override>& overrides, const MapSchema<T>& schema, Node* root) {
  ApplyOverrides(
      overrides, root, [&schema](const KeyPath& p) { return schema.Declares(p, 0); }, schema.AllKeys());
}

}  // namespace testbed::config
