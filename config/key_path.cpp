#include "config/key_path.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <system_error>

namespace testbed::config {
namespace {

bool IsKeyChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

}  // namespace

KeyPath ParseKeyPath(std::string_view text, int first_column, std::string* error, int* error_column) {
  KeyPath path;
  size_t i = 0;
  const auto fail = [&](const std::string& what) {
    const int column = first_column + static_cast<int>(i);
    *error = what + " at column " + std::to_string(column);
    if (error_column) *error_column = column;
    return KeyPath{};
  };
  if (text.empty()) return fail("expected a key");
  while (i < text.size()) {
    if (text[i] == '[') {
      if (path.empty()) return fail("an index must follow a key");
      const size_t open = i++;
      const size_t digits = i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
      if (i == digits || i >= text.size() || text[i] != ']') {
        return fail("expected an index [N] with N = 0, 1, ...");
      }
      KeySegment seg;
      const std::from_chars_result r = std::from_chars(text.data() + digits, text.data() + i, seg.index);
      if (r.ec != std::errc()) {
        const std::string number(text.substr(digits, i - digits));
        i = digits;  // the message points at the index
        return fail("index " + number + " is too large");
      }
      seg.column = first_column + static_cast<int>(open);
      path.push_back(seg);
      ++i;
    } else {
      if (!path.empty()) {
        if (text[i] != '.') return fail("expected '.' or '['");
        ++i;
      }
      const size_t start = i;
      while (i < text.size() && IsKeyChar(text[i])) ++i;
      if (i == start) return fail("expected a key (letters, digits, '_')");
      path.push_back({std::string(text.substr(start, i - start)), 0,
                      first_column + static_cast<int>(start)});
    }
  }
  return path;
}

std::string FormatKeyPath(const KeyPath& path, std::size_t end) {
  std::string out;
  for (std::size_t i = 0; i < end && i < path.size(); ++i) {
    if (path[i].is_index()) {
      out += '[';
      out += std::to_string(path[i].index);
      out += ']';
    } else {
      if (!out.empty()) out += ".";
      out += path[i].key;
    }
  }
  return out;
}

bool PathsOverlap(const KeyPath& a, const KeyPath& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i].key != b[i].key || (a[i].is_index() && a[i].index != b[i].index)) return false;
  }
  return true;
}

}  // namespace testbed::config
