// testbed.Scene: a scene loaded (and checked once) from a file or YAML text with set/unset
// entries applied as --set and --unset are, kept with how it was made so that changing it
// loads it again with more entries (errors then name the entry). And the one rewrite the
// module makes of a scene: a Python callable as its nominal law (controller.type python).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "config/node.h"
#include "config/overrides.h"
#include "scene/valid_scene.h"

namespace testbed::python {

class PythonScene {
 public:
  // `source` is a path, or YAML text when `is_text` (named "<string>" in errors).
  PythonScene(std::string source, bool is_text, std::vector<config::Override> overrides);

  // The same scene with `overrides` applied after its own.
  PythonScene WithChanges(const std::vector<config::Override>& overrides) const;

  const scene::ValidScene& valid() const { return *valid_; }
  // The value at a dotted key of the effective scene (defaults included), as Python values.
  pybind11::object Get(const std::string& key) const;
  // The effective scene's canonical text (as `testbed export` prints it) and scene_hash.
  std::string ExportText() const;
  std::string Hash() const;

 private:
  std::string source_;
  bool is_text_;
  std::vector<config::Override> overrides_;
  std::shared_ptr<const scene::ValidScene> valid_;
};

// The `controller` subtree of a scene whose nominal law is the Python callable `name`:
// type python, its name, and the safety filter of `controller` (if it has one).
config::Node PythonController(const config::Node* controller, const std::string& name, const config::Source& at);

// `valid` with the Python callable `name` as its nominal law (PythonController).
scene::ValidScene WithPythonLaw(const scene::ValidScene& valid, const std::string& name);

// A Python value as the YAML text of a --set value (JSON, which YAML reads).
std::string YamlValueText(const pybind11::handle& value);

}  // namespace testbed::python
