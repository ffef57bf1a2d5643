// The `.testbed-output` mark of an output directory: every path, relative to the
// directory, that the testbed wrote there, one per line ('#' lines are comments); the next
// run into the directory deletes exactly those. A results directory may come from someone
// else (a shared drive, an archive), so a mark is untrusted input: an entry is honoured
// only if it is relative, has no empty, '.' or '..' component, and every directory on its
// way is a real directory reached from a descriptor on the output directory without
// following a symbolic link (openat O_NOFOLLOW). Deletion is unlinkat on those
// descriptors, so nothing outside the directory is ever touched.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace testbed::outputs {

inline constexpr const char* kOutputMark = ".testbed-output";
inline constexpr std::size_t kMaxMarkBytes = std::size_t{64} << 20;  // 64 MiB: ~2.8 million frames

struct OutputMark {
  std::vector<std::string> entries;  // relative paths, as listed
};

// A mark's text: a header saying what it is, then `entries`, one per line.
std::string OutputMarkText(const std::vector<std::string>& entries);

// DIR's mark, or nothing when DIR has none. Throws config::InputError naming the mark
// file (under `shown`, DIR as the user wrote it) and its first bad line when the mark is
// not a regular file, is larger than kMaxMarkBytes, or lists an entry that is not
// honoured (above); nothing is then deleted.
std::optional<OutputMark> ReadOutputMark(const std::filesystem::path& dir, const std::filesystem::path& shown);

// What `dir` holds that its mark does not list, as sorted relative paths, top-most only
// (an unlisted directory stands for all it holds). A listed entry that is neither a
// regular file nor a directory (a symbolic link, a FIFO) was not the testbed's and counts
// as unlisted. Names in `own` (the testbed's markers) at the top are left out.
std::vector<std::string> UnlistedEntries(const std::filesystem::path& dir, const OutputMark& mark,
                                         const std::vector<std::string>& own);

// Deletes the listed regular files, then the listed directories left empty, through
// descriptors on `dir`; an entry not reached as above is left alone.
void RemoveListed(const std::filesystem::path& dir, const OutputMark& mark);

}  // namespace testbed::outputs
