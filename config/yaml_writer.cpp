#include "config/yaml_writer.h"

#include <cstdio>

namespace testbed::config {
namespace {

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string Scalar(const Node& n) { return n.quoted ? Quoted(n.text) : n.text; }

// Flow style when nothing inside is a map or a sequence of maps.
bool FitsOnOneLine(const Node& n) {
  if (n.IsMap()) return n.entries.empty();
  if (!n.IsSequence()) return true;
  for (const Node& item : n.items) {
    if (item.IsMap() || (item.IsSequence() && !FitsOnOneLine(item))) return false;
  }
  return true;
}

void Block(const Node& map, const std::string& indent, std::string* out);

// `key: value` or `- value` continued: what follows the key or the dash.
void Value(const Node& value, const std::string& indent, std::string* out) {
  if (FitsOnOneLine(value)) {
    *out += ' ';
    *out += WriteFlow(value);
    *out += '\n';
  } else if (value.IsMap()) {
    *out += "\n";
    Block(value, indent + "  ", out);
  } else {  // a sequence holding maps
    *out += "\n";
    for (const Node& item : value.items) {
      if (item.IsMap() && !item.entries.empty()) {
        // The item's first key on the dash line, the others below it.
        std::string inner;
        Block(item, indent + "    ", &inner);
        *out += indent + "  - " + inner.substr(indent.size() + 4);
      } else {
        *out += indent + "  -";
        Value(item, indent + "  ", out);
      }
    }
  }
}

void Block(const Node& map, const std::string& indent, std::string* out) {
  for (const Node::Entry& e : map.entries) {
    *out += indent + e.key + ":";
    Value(e.value, indent, out);
  }
}

}  // namespace

std::string WriteFlow(const Node& node) {
  switch (node.kind) {
    case Node::Kind::kNull: return "null";
    case Node::Kind::kScalar: return Scalar(node);
    case Node::Kind::kSequence: {
      std::string out = "[";
      for (size_t i = 0; i < node.items.size(); ++i) {
        if (i) out += ", ";
        out += WriteFlow(node.items[i]);
      }
      return out + "]";
    }
    case Node::Kind::kMap: {
      std::string out = "{";
      for (size_t i = 0; i < node.entries.size(); ++i) {
        if (i) out += ", ";
        out += node.entries[i].key;
        out += ": ";
        out += WriteFlow(node.entries[i].value);
      }
      return out + "}";
    }
  }
  return "null";
}

std::string WriteYaml(const Node& map) {
  std::string out;
  Block(map, "", &out);
  return out;
}

}  // namespace testbed::config
