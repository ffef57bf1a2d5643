#include "config/config_issue.h"

#include <utility>

namespace testbed::config {

ConfigIssue Issue(std::string key, std::string message) {
  return {{std::move(key)}, std::move(message)};
}

ConfigIssue Issue(std::vector<std::string> keys, std::string message) {
  if (keys.empty()) keys.emplace_back();
  return {std::move(keys), std::move(message)};
}

std::string Quoted(std::string_view text, char quote) {
  constexpr size_t kLongest = 60, kKept = 40;
  if (text.size() <= kLongest) return quote + std::string(text) + quote;
  return quote + std::string(text.substr(0, kKept)) + "..." + quote + " (" + std::to_string(text.size()) +
         " characters)";
}

std::string ChildKey(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  if (key.empty()) return std::string(parent);
  // An index ("[2]") attaches without a dot.
  return std::string(parent) + (key.front() == '[' ? "" : ".") + std::string(key);
}

std::string IndexKey(std::string_view parent, size_t index) {
  std::string key(parent);
  key += '[';
  key += std::to_string(index);
  key += ']';
  return key;
}

MaybeIssue Prefixed(std::string_view prefix, MaybeIssue issue) {
  if (issue) {
    for (std::string& key : issue->keys) key = ChildKey(prefix, key);
  }
  return issue;
}

ConfigError::ConfigError(std::string_view context, ConfigIssue issue)
    : std::invalid_argument(std::string(context) + ": " + issue.key() + ": " + issue.message),
      issue_(std::move(issue)) {}

void ThrowIfIssue(std::string_view context, const MaybeIssue& issue) {
  if (issue) throw ConfigError(context, *issue);
}

}  // namespace testbed::config
