// Whole-or-nothing file output: content goes to a temporary file beside the target,
// written in full (short writes continued, every error checked), flushed to the disk
// (fsync) and closed, and only then renamed over the target.
#pragma once

#include <filesystem>
#include <string_view>

namespace testbed::common {

// Throws std::runtime_error naming the path and the system's reason ("No space left on
// device", "File too large") when any step fails; the target is then left as it was and
// the temporary file removed.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// The temporary file WriteFileAtomically writes beside `path` (path + ".partial"): what a
// process killed in the middle of that write leaves behind.
std::filesystem::path PartialPath(const std::filesystem::path& path);

// Writes `content` to `path` (created or truncated) with the same checks, without the
// rename: for scratch files that a tool reads next. Throws like WriteFileAtomically.
void WriteFileChecked(const std::filesystem::path& path, std::string_view content);

}  // namespace testbed::common
