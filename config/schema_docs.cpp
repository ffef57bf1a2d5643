#include "config/schema_docs.h"

namespace testbed::config {
namespace {

// A table cell: '|' escaped (also inside code spans, where GitHub would split the cell).
std::string Cell(const std::string& text, const char* empty = "—") {
  if (text.empty()) return empty;
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string DocMarker(const DocTable& table) {
  const std::string path = table.path.empty() ? "top level" : table.path;
  return "<!-- schema: " + path + (table.variant.empty() ? "" : " (" + table.variant + ")") + " -->";
}

std::string MarkdownTable(const DocTable& table) {
  if (table.rows.empty()) return "No keys of its own.\n";
  std::string out = "| key | type | unit | default | constraints |\n| --- | --- | --- | --- | --- |\n";
  for (const DocRow& r : table.rows) {
    out += "| `" + r.key + "` | " + Cell(r.type) + " | " + Cell(r.unit) + " | " + Cell(r.default_text) +
           " | " + Cell(r.constraints, "") + " |\n";
  }
  return out;
}

std::string MarkdownTables(const DocTables& tables) {
  std::string out;
  for (const DocTable& t : tables) {
    if (!out.empty()) out += "\n";
    out += DocMarker(t) + "\n" + MarkdownTable(t) + kDocEndMarker + "\n";
  }
  return out;
}

}  // namespace testbed::config
