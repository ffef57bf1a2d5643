// Reads a scene from a YAML file (format: docs/scene-format.md), applies the command
// line's overrides, and validates the result with ValidateScene, once: what it returns is
// a ValidScene. Every problem becomes a SceneError naming the file (or the option), line,
// column and key.
#pragma once

#include <string>
#include <vector>

#include "config/overrides.h"
#include "config/scene_error.h"
#include "scene/valid_scene.h"

namespace testbed::scene {

using config::SceneError;

// Loads and validates the scene at `path` ("-": standard input, named "<stdin>" in errors)
// with `overrides` applied in order. Throws SceneError on any problem.
ValidScene LoadScene(const std::string& path, const std::vector<config::Override>& overrides = {});

// Same, from YAML text; `file_label` names the source in errors and source_path.
ValidScene LoadSceneFromString(const std::string& yaml_text, const std::string& file_label,
                               const std::vector<config::Override>& overrides = {});

// A scene document's tree (ParseSceneDocument), e.g. a sweep's base scene with a run's
// values set (config::SetNode with SceneOverrideSchema()), read and validated as
// LoadSceneFromString does. `file_label` names the base file in errors and source_path.
config::Node ParseSceneDocument(const std::string& yaml_text, const std::string& file_label);
ValidScene SceneFromDocument(const config::Node& root, const std::string& file_label);

// The scene schema as overrides and SetNode ask for it.
const config::OverrideSchema& SceneOverrideSchema();

}  // namespace testbed::scene
