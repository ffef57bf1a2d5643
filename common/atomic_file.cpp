#include "common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::common {
namespace {

[[noreturn]] void Fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw std::runtime_error(what + " '" + path.string() + "': " + std::strerror(err));
}

// Every byte of `content` to `fd`, then (when `sync`) to the disk, then closed; the
// errno of the first failure, or 0.
int WriteAll(int fd, std::string_view content, bool sync) {
  int err = 0;
  size_t done = 0;
  while (done < content.size() && err == 0) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n > 0) done += static_cast<size_t>(n);
    else if (n < 0 && errno != EINTR) err = errno;
    else if (n == 0) err = EIO;  // no progress: never expected from a regular file
  }
  if (err == 0 && sync && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;  // NFS and quotas report here
  return err;
}

// Returns the errno of a failed write (the file then holds part of `content`), or 0.
int Write(const std::filesystem::path& path, std::string_view content, int flags, bool sync) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | flags, 0644);
  if (fd < 0) Fail("cannot create", path, errno);
  return WriteAll(fd, content, sync);
}

}  // namespace

void WriteFileChecked(const std::filesystem::path& path, std::string_view content) {
  if (const int err = Write(path, content, 0, /*sync=*/false)) Fail("cannot write", path, err);
}

std::filesystem::path PartialPath(const std::filesystem::path& path) { return path.string() + ".partial"; }

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = PartialPath(path);
  // Not through a symbolic link: the temporary file is ours alone.
  if (const int err = Write(tmp, content, O_NOFOLLOW, /*sync=*/true)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    Fail("cannot write", path, err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    Fail("cannot rename '" + tmp.string() + "' to", path, err);
  }
}

}  // namespace testbed::common
