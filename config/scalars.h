// Reading one scalar of a configuration document with YAML 1.2 core-schema rules:
// yaml-cpp's own conversions accept too much (quoted numbers, yes/no as booleans, .nan).
// Every problem is a SceneError at the node, naming its key path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "config/node.h"

namespace testbed::config {

[[noreturn]] void Fail(const Source& at, const std::string& path, const std::string& message);
[[noreturn]] void Fail(const Node& at, const std::string& path, const std::string& message);

// Whether a plain scalar's text is a number (finite or not: ReadNumber then refuses `.inf`),
// an integer (in range or not) or a boolean, by the rules of the readers below: what a YAML
// tag `!!float`, `!!int` or `!!bool` may stand on.
bool IsNumberText(std::string_view text);
bool IsIntegerText(std::string_view text);
bool IsBoolText(std::string_view text);

double ReadNumber(const Node& n, const std::string& path, std::string_view unit);
long ReadInteger(const Node& n, const std::string& path);
bool ReadBool(const Node& n, const std::string& path);
std::string ReadString(const Node& n, const std::string& path);

// The unit of element i of a vector whose unit is a list ("s, m, m"), else the unit.
std::string_view ElementUnit(std::string_view unit, size_t i);

// " (did you mean 'x'?)" when one of `allowed` is a plausible typo of `word`, else "".
std::string DidYouMean(std::string_view word, const std::vector<std::string>& allowed);
std::string Join(const std::vector<std::string>& names);

}  // namespace testbed::config
