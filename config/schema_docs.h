// The schema's tables as Markdown, as docs/scene-format.md holds them between markers
// `<!-- schema: PATH -->` and `<!-- /schema -->`; `testbed schema` prints them and a test
// checks that the page holds every one of them verbatim.
#pragma once

#include <string>

#include "config/schema.h"

namespace testbed::config {

// "<!-- schema: robot.body -->" or "<!-- schema: obstacles[].motion (type: circular) -->".
std::string DocMarker(const DocTable& table);
inline constexpr const char* kDocEndMarker = "<!-- /schema -->";

// The table's rows as a Markdown table (key, type, unit, default, constraints).
std::string MarkdownTable(const DocTable& table);

// Every table, each between its marker and the end marker, one blank line apart.
std::string MarkdownTables(const DocTables& tables);

}  // namespace testbed::config
