// Writes a Node tree as YAML text, one way only: maps as indented blocks in their entry
// order, sequences of scalars in flow style ([1, 2]), strings double-quoted, numbers as
// given. The canonical scene (and so scene_hash) is this text of the schema's map.
#pragma once

#include <string>

#include "config/node.h"

namespace testbed::config {

// A map as a YAML block document, ending in a newline.
std::string WriteYaml(const Node& map);

// Any node on one line: "[50, 50, 1, 1, 30]", "{w: 1, s: 1}", "\"text\"".
std::string WriteFlow(const Node& node);

}  // namespace testbed::config
