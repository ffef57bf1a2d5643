// A configuration problem found by a validation function: the keys to blame (dotted paths
// such as "robot.max_steer", relative to the configuration validated) and what is wrong.
// The scene loader maps the key to FILE:LINE:COLUMN; constructors throw it as ConfigError.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::config {

struct ConfigIssue {
  // Best first: the loader blames the first key the scene sets, so that a rule between
  // two keys points at the one the user wrote. Never empty.
  std::vector<std::string> keys;
  std::string message;

  const std::string& key() const { return keys.front(); }
};

using MaybeIssue = std::optional<ConfigIssue>;

ConfigIssue Issue(std::string key, std::string message);
ConfigIssue Issue(std::vector<std::string> keys, std::string message);

// `text` in quotes (single by default) for a message, cut to its first 40 characters
// (and its length said) when longer than 60: a huge value is not echoed whole.
std::string Quoted(std::string_view text, char quote = '\'');

// "a" + "b" = "a.b", "" + "b" = "b"; IndexKey("a", 3) = "a[3]".
std::string ChildKey(std::string_view parent, std::string_view key);
std::string IndexKey(std::string_view parent, size_t index);

// The issue with every key placed under `prefix` (a key path or "").
MaybeIssue Prefixed(std::string_view prefix, MaybeIssue issue);

// Thrown by a constructor handed a configuration that its validation function rejects.
// The loader validates first, so from the command line this is a bug (exit code 3); a
// program that builds configurations in code gets the key and the message.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string_view context, ConfigIssue issue);
  const ConfigIssue& issue() const { return issue_; }

 private:
  ConfigIssue issue_;
};

// Throws ConfigError(context, *issue) when there is an issue.
void ThrowIfIssue(std::string_view context, const MaybeIssue& issue);

// Bad input that has no place in a file (a mesh assimp cannot read, say): exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace testbed::config
