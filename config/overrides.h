// `--set KEY=VALUE` and `--unset KEY` as the command line gives them, applied in order to
// a scene's document before it is read: an override is then validated exactly like the
// file, and every problem in it is a SceneError naming the option and its column.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/key_path.h"
#include "config/node.h"
#include "config/schema.h"

namespace testbed::config {

// The node at `path` below `root`, if there is one.
std::optional<Node> FindNode(const Node& root, const KeyPath& path);

struct Override {
  enum class Kind { kSet, kUnset };
  Kind kind = Kind::kSet;
  std::string text;   // "controller.R=[5, 0]" (set) or "controller.apf" (unset)
  std::string label;  // how messages name it; "" = "--set TEXT" / "--unset TEXT"
};

Override Set(std::string text, std::string label = "");
Override Unset(std::string text, std::string label = "");

// What ApplyOverrides asks of the schema.
struct OverrideSchema {
  std::function<bool(const KeyPath&)> declared;  // the schema has this key path
  std::vector<std::string> top_level_keys;       // for "did you mean" on a first key
  // The effective value at a path of the document (defaults filled in), for an index
  // into a sequence the document leaves at its default (`--set controller.Q[2]=7`).
  std::function<std::optional<Node>(const Node& document, const KeyPath& path)> effective;
};

// Set: KEY's value becomes VALUE (one YAML value, a whole subtree for a map or sequence);
// missing maps on the way are created, an index into a sequence left at its default
// starts from that default, and `seq[N]` with N = its length appends. Unset: KEY is
// removed if present (a declared key the scene does not set is no error; an undeclared one is).
void ApplyOverrides(const std::vector<Override>& overrides, Node* root, const OverrideSchema& schema);

// "the scene format has no key 'controller.apf.x'" (with a "did you mean" for a first
// key), or "" when the schema declares `path`.
std::string UndeclaredKeyMessage(const KeyPath& path, const OverrideSchema& schema);

// Sets the value at `path` to `value`, a tree from another document (a sweep file), as
// --set does; problems with the path itself are placed at `at`. The caller checks that
// the path is declared (UndeclaredKeyMessage).
void SetNode(const KeyPath& path, Node value, const Source& at, Node* root, const OverrideSchema& schema);

// What ApplyOverrides asks of a struct's schema.
template <class T>
OverrideSchema OverrideSchemaOf(const MapSchema<T>& schema) {
  OverrideSchema s;
  s.declared = [&schema](const KeyPath& p) { return schema.Declares(p, 0); };
  s.top_level_keys = schema.AllKeys();
  s.effective = [&schema](const Node& document, const KeyPath& path) -> std::optional<Node> {
    T value{};
    ReadMap(schema, document, "", &value);
    return FindNode(WriteMap(schema, value), path);
  };
  return s;
}

template <class T>
void ApplyOverrides(const std::vector<Override>& overrides, const MapSchema<T>& schema, Node* root) {
  ApplyOverrides(overrides, root, OverrideSchemaOf(schema));
}

}  // namespace testbed::config
