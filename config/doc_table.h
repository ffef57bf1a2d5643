// The documentation of one configuration map as the schema produces it: a row per key.
// config/schema_docs.h writes the tables as Markdown.
#pragma once

#include <string>
#include <vector>

namespace testbed::config {

// The docs of one map: a row per key (docs/scene-format.md).
struct DocRow {
  std::string key;
  std::string type;          // "number", "integer", "`a` | `b`", "[x, y]", "map", ...
  std::string unit;
  std::string default_text;  // "`0.5`", "**required**", "—"
  std::string constraints;   // range and documentation
};

struct DocTable {
  std::string path;     // "robot.body", "obstacles[].motion"
  std::string variant;  // "type: circular" for an alternative's own keys, else ""
  std::vector<DocRow> rows;
};

using DocTables = std::vector<DocTable>;

}  // namespace testbed::config
