#include "outputs/output_mark.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <set>
#include <string_view>
#include <system_error>
#include <unordered_set>
#include <utility>

#include "config/config_issue.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkHeader =
    "# testbed output directory: every path listed below was written by the testbed, which\n"
    "# replaces this directory whole on its next run here and deletes only these paths.\n";

// A file descriptor, closed with its owner.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  bool ok() const { return fd_ >= 0; }

 private:
  int fd_;
};

Fd OpenDirectoryAt(int at, const char* name) {
  return Fd(::openat(at, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

std::vector<std::string> Components(std::string_view entry) {
  std::vector<std::string> parts;
  size_t at = 0;
  for (size_t slash; (slash = entry.find('/', at)) != std::string_view::npos; at = slash + 1) {
    parts.emplace_back(entry.substr(at, slash - at));
  }
  parts.emplace_back(entry.substr(at));
  return parts;
}

// Why an entry's text is not a path inside the directory, or "".
std::string SyntaxProblem(std::string_view entry) {
  if (entry.empty()) return "an empty line (a mark lists one path per line)";
  if (entry.find('\0') != std::string_view::npos) return "a NUL byte";
  if (entry.front() == '/') return "an absolute path";
  for (const std::string& part : Components(entry)) {
    if (part.empty()) return "an empty component";
    if (part == "." || part == "..") return "a '" + part + "' component";
  }
  return "";
}

// The directory holding the entry's last component, reached from `root` without
// following a link: its descriptor, or an invalid one with *problem set (a component that
// is a link or no directory) or clear (a component that does not exist: nothing to do).
Fd ParentOf(int root, const std::vector<std::string>& parts, std::string* problem) {
  Fd at(::dup(root));
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    Fd next = OpenDirectoryAt(at.get(), parts[k].c_str());
    const int err = errno;
    if (!next.ok()) {
      const std::string shown = "'" + parts[k] + "'";
      struct stat st {};
      const bool link = ::fstatat(at.get(), parts[k].c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
      if (link) *problem = "its component " + shown + " is a symbolic link";
      else if (err == ENOTDIR) *problem = "its component " + shown + " is not a directory";
      else if (err != ENOENT) *problem = "its component " + shown + " cannot be opened: " + std::strerror(err);
      return Fd();
    }
    at = std::move(next);
  }
  return at;
}

// `line` fit for a message: at most 80 bytes, control characters shown as '?'.
std::string Printable(std::string_view line) {
  std::string out(line.substr(0, 80));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return out.size() < line.size() ? out + "..." : out;
}

std::string ReadAll(int fd, const std::string& shown_file) {
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw config::InputError("cannot read " + shown_file + ": " + std::strerror(errno));
    if (n == 0) return bytes;
    bytes.append(buffer, static_cast<size_t>(n));
    if (bytes.size() > kMaxMarkBytes) {
      throw config::InputError(shown_file + " holds more than " + std::to_string(kMaxMarkBytes >> 20) +
                               " MiB: not a mark the testbed wrote; nothing was deleted");
    }
  }
}

void Walk(int fd, const std::string& prefix, const std::unordered_set<std::string>& listed,
          const std::vector<std::string>& own, std::vector<std::string>* unlisted) {
  const int copy = ::dup(fd);
  DIR* opened = copy >= 0 ? ::fdopendir(copy) : nullptr;
  if (!opened) {
    const int err = errno;
    if (copy >= 0) ::close(copy);
    throw std::system_error(err, std::generic_category(), "cannot list '" + prefix + "'");
  }
  const std::unique_ptr<DIR, int (*)(DIR*)> d(opened, ::closedir);  // owns `copy` now
  std::vector<std::string> enter;  // listed directories
  while (const dirent* e = ::readdir(d.get())) {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    if (prefix.empty() && std::find(own.begin(), own.end(), name) != own.end()) continue;
    struct stat st {};
    const bool known = ::fstatat(::dirfd(d.get()), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
    const bool ours = known && listed.count(prefix + name) && (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode));
    if (!ours) unlisted->push_back(prefix + name);
    if (ours && S_ISDIR(st.st_mode)) enter.push_back(name);
  }
  for (const std::string& name : enter) {
    const Fd sub = OpenDirectoryAt(::dirfd(d.get()), name.c_str());
    if (sub.ok()) Walk(sub.get(), prefix + name + "/", listed, own, unlisted);
  }
}

}  // namespace

std::string OutputMarkText(const std::vector<std::string>& entries) {
  std::string text = kMarkHeader;
  for (const std::string& e : entries) text += e + "\n";
  return text;
}

std::optional<OutputMark> ReadOutputMark(const fs::path& dir, const fs::path& shown) {
  const std::string file = "'" + (shown / kOutputMark).string() + "'";
  const Fd root = OpenDirectoryAt(AT_FDCWD, dir.c_str());
  if (!root.ok()) throw config::InputError("cannot open '" + shown.string() + "': " + std::strerror(errno));
  const Fd fd(::openat(root.get(), kOutputMark, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (!fd.ok() && errno == ENOENT) return std::nullopt;
  const std::string refused = ": not a mark the testbed wrote; nothing was deleted (remove it if '" +
                              shown.string() + "' is not a testbed output directory)";
  if (!fd.ok()) throw config::InputError(file + " cannot be read (" + std::strerror(errno) + ")" + refused);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) throw config::InputError(file + " is not a regular file" + refused);
  const std::string text = ReadAll(fd.get(), file);

  OutputMark mark;
  std::set<std::vector<std::string>> reached;  // parents already walked to
  size_t at = 0;
  for (long line = 1; at < text.size(); ++line) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view entry(text.data() + at, end - at);
    at = end + 1;
    if (!entry.empty() && entry.front() == '#') continue;
    std::string problem = SyntaxProblem(entry);
    const std::vector<std::string> parts = Components(entry);
    if (problem.empty() && parts.size() > 1) {
      const std::vector<std::string> parent(parts.begin(), parts.end() - 1);
      if (!reached.count(parent)) {
        ParentOf(root.get(), parts, &problem);
        if (problem.empty()) reached.insert(parent);
      }
    }
    if (!problem.empty()) {
      throw config::InputError((shown / kOutputMark).string() + ":" + std::to_string(line) + ": '" + Printable(entry) +
                               "' is not a path inside '" + shown.string() + "' (" + problem + ")" + refused);
    }
    mark.entries.emplace_back(entry);
  }
  return mark;
}

std::vector<std::string> UnlistedEntries(const fs::path& dir, const OutputMark& mark,
                                         const std::vector<std::string>& own) {
  const Fd root = OpenDirectoryAt(AT_FDCWD, dir.c_str());
  if (!root.ok()) throw std::system_error(errno, std::generic_category(), "cannot open '" + dir.string() + "'");
  const std::unordered_set<std::string> listed(mark.entries.begin(), mark.entries.end());
  std::vector<std::string> unlisted;
  Walk(root.get(), "", listed, own, &unlisted);
  std::sort(unlisted.begin(), unlisted.end());
  return unlisted;
}

void RemoveListed(const fs::path& dir, const OutputMark& mark) {
  const Fd root = OpenDirectoryAt(AT_FDCWD, dir.c_str());
  if (!root.ok()) return;
  std::vector<std::string> entries = mark.entries;
  std::sort(entries.rbegin(), entries.rend());  // "a/b" after "a" in order, so before it here
  for (const std::string& entry : entries) {
    if (!SyntaxProblem(entry).empty()) continue;
    const std::vector<std::string> parts = Components(entry);
    std::string problem;
    const Fd parent = ParentOf(root.get(), parts, &problem);
    if (!parent.ok()) continue;
    struct stat st {};
    if (::fstatat(parent.get(), parts.back().c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISREG(st.st_mode)) ::unlinkat(parent.get(), parts.back().c_str(), 0);
    if (S_ISDIR(st.st_mode)) ::unlinkat(parent.get(), parts.back().c_str(), AT_REMOVEDIR);  // only if empty
  }
}

}  // namespace testbed::outputs
