// YAML text to a Node tree (yaml-cpp stays behind this header). Syntax errors, an empty
// document, a second document, a top level that is not a map, non-scalar keys and
// repeated keys are SceneErrors at their place.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "config/node.h"

namespace testbed::config {

// The one document of a file. `what` names it in messages ("scene") and `keys_hint` says
// what its top-level map holds ("name, start and goal").
Node ParseYamlDocument(const std::string& text, const std::string& file_label,
                       std::string_view what, std::string_view keys_hint);

// A value typed on the command line, e.g. the `[5, 0]` of `--set controller.R=[5, 0]`:
// parsed as one YAML value (empty text = an empty value). Places are columns of `option`,
// the value starting at column `first_column` (1-based). `path` names the key in errors.
Node ParseOptionValue(std::string_view value, const std::shared_ptr<const std::string>& option,
                      int first_column, const std::string& path);

}  // namespace testbed::config
