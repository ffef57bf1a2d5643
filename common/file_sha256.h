// The SHA-256 of a file's bytes, as 64 lower-case hex digits (OpenSSL's, the well-kept one
// Debian ships): what pins a plug-in's library in a scene.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace testbed::common {

// Nothing when the file cannot be read.
std::optional<std::string> FileSha256(const std::filesystem::path& path);

}  // namespace testbed::common
