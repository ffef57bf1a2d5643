// Whole-or-nothing file output: content goes to a temporary file beside the target,
// which is renamed over it only once everything was written and flushed.
#pragma once

#include <filesystem>
#include <string_view>

namespace testbed::common {

// Throws std::runtime_error naming the path when the write or the rename fails; the
// target is then left as it was.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace testbed::common
