// A whole file's bytes, for the readers of what the testbed wrote (run directories,
// a sweep's results and manifest).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace testbed::common {

// The bytes of `path`; nothing when it cannot be read (absent, no permission) or is not a
// regular file (a directory, a FIFO or a device: never blocks).
std::optional<std::string> ReadFileText(const std::filesystem::path& path);

}  // namespace testbed::common
