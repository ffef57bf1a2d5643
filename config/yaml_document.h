// YAML text to a Node tree (yaml-cpp stays behind this header). Syntax errors, an empty
// document, a second document, a top level that is not a map, non-scalar keys and
// repeated keys are SceneErrors at their place.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "config/node.h"

namespace testbed::config {

// Limits on a document, enforced before yaml-cpp sees it (so that neither a huge file nor
// deep nesting reaches the parser's recursion).
inline constexpr std::size_t kMaxDocumentBytes = std::size_t{16} << 20;  // 16 MiB
inline constexpr int kMaxDocumentDepth = 64;  // nested maps and sequences

// The bytes of a document file: `path` must name a regular file, or be "-" for standard
// input, of at most kMaxDocumentBytes. Never blocks on a FIFO or reads a device. Throws
// SceneError at PATH:1:1 (key "<file>"); `what` names the document ("scene").
std::string ReadDocumentFile(const std::string& path, std::string_view what);

// How errors and source_path name the document at `path`: "<stdin>" for "-", else the path.
std::string DocumentLabel(const std::string& path);

// The one document of a file. `what` names it in messages ("scene") and `keys_hint` says
// what its top-level map holds ("name, start and goal"). Text over kMaxDocumentBytes or
// nested deeper than kMaxDocumentDepth is a SceneError before it is parsed.
Node ParseYamlDocument(const std::string& text, const std::string& file_label,
                       std::string_view what, std::string_view keys_hint);

// A value typed on the command line, e.g. the `[5, 0]` of `--set controller.R=[5, 0]`:
// parsed as one YAML value (empty text = an empty value). Places are columns of `option`,
// the value starting at column `first_column` (1-based). `path` names the key in errors.
Node ParseOptionValue(std::string_view value, const std::shared_ptr<const std::string>& option,
                      int first_column, const std::string& path);

}  // namespace testbed::config
