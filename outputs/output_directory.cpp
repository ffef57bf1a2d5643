#include "outputs/output_directory.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "common/output_names.h"
#include "config/config_issue.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

// Each hidden sibling holds a marker with the name of its output directory: a staging
// directory (everything in it is the run's) or previous outputs being replaced (only
// what their mark lists is the testbed's; the rest goes back into the directory).
constexpr const char* kStagingMarker = ".testbed-staging";
constexpr const char* kPreviousMarker = ".testbed-previous";
constexpr size_t kMaxMarkerBytes = 4096;

// The testbed's own files at the top of an output directory, never listed in its mark.
const std::vector<std::string>& OwnNames() {
  static const std::vector<std::string> names = {kOutputMark, kStagingMarker, kPreviousMarker};
  return names;
}

[[noreturn]] void Refuse(const std::string& message) { throw config::InputError(message); }

// "out/" and "out" name the same directory; the root has no sibling to stage in.
fs::path Normalised(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.has_relative_path() && !p.has_filename()) p = p.parent_path();
  return p;
}

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

bool IsDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(p, ec));
}

bool IsEmptyDirectory(const fs::path& dir) {
  std::error_code ec;
  return fs::directory_iterator(dir, ec) == fs::directory_iterator();
}

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

// The directory name a hidden sibling's marker holds, or nothing (no marker, or not one
// the testbed wrote: a link, not a regular file, too large).
std::optional<std::string> MarkerTarget(const fs::path& dir, const char* marker) {
  const int fd = ::open((dir / marker).c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return std::nullopt;
  std::string text(kMaxMarkerBytes + 1, '\0');
  struct stat st {};
  const ssize_t n = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? ::read(fd, text.data(), text.size()) : -1;
  ::close(fd);
  if (n <= 0 || static_cast<size_t>(n) > kMaxMarkerBytes || text[static_cast<size_t>(n) - 1] != '\n') return std::nullopt;
  return text.substr(0, static_cast<size_t>(n) - 1);
}

void WriteMarker(const fs::path& dir, const char* marker, const std::string& name) {
  common::WriteFileAtomically(dir / marker, name + "\n");
}

// Removes `dir`'s markers that name `name` (left in an output directory by an interrupted swap).
void RemoveOwnMarkers(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  for (const char* marker : {kStagingMarker, kPreviousMarker}) {
    if (MarkerTarget(dir, marker) == name) fs::remove(dir / marker, ec);
  }
}

// Whether renameat2 failed for want of the flag on this file system (not for the paths).
bool FlagUnsupported(int err) { return err == EINVAL || err == ENOSYS || err == ENOTSUP; }

// Moves `from` to `to`, never over something there; creates `to`'s missing parents.
// Returns whether it moved.
bool MoveEntry(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  if (!FlagUnsupported(errno)) return false;
  return !Exists(to) && ::rename(from.c_str(), to.c_str()) == 0;  // no RENAME_NOREPLACE here
}

std::string Busy(const std::string& shown, const fs::path& sibling) {
  return "another run is writing " + shown + " (it holds " + Quote(sibling) +
         "); wait for it to finish, or choose another --out";
}

// Removes previous outputs whose listed paths are gone: their mark and markers, then the
// directory. While anything else is left (a user's file that could not go back), the
// previous marker stays, removed last, so that the next claim still knows to put it back.
// Returns whether the directory is gone.
bool RemovePrevious(const fs::path& previous) {
  std::error_code ec;
  fs::remove(previous / kOutputMark, ec);
  fs::remove(previous / kStagingMarker, ec);
  for (const fs::directory_entry& e : fs::directory_iterator(previous, ec)) {
    if (e.path().filename() != kPreviousMarker) return false;
  }
  fs::remove(previous / kPreviousMarker, ec);
  return ::rmdir(previous.c_str()) == 0;
}

// Ends previous outputs once the new ones are in `target`: moves `theirs` (their unlisted
// entries) back to the same paths in `target`, deletes what `mark` lists, and removes
// them. Returns the entries that could not go back; *gone says whether `previous` is.
std::vector<std::string> EndPrevious(const fs::path& previous, const fs::path& target,
                                     const std::optional<OutputMark>& mark, const std::vector<std::string>& theirs,
                                     bool* gone) {
  std::vector<std::string> kept;
  for (const std::string& entry : theirs) {
    if (!MoveEntry(previous / entry, target / entry)) kept.push_back(entry);
  }
  if (mark) RemoveListed(previous, *mark);
  *gone = RemovePrevious(previous);
  return kept;
}

// Swaps two directories' names atomically, or (on a file system without
// RENAME_EXCHANGE) moves `b` aside to `aside` and `a` in its place. Returns where `b`'s
// old contents are.
fs::path Exchange(const fs::path& a, const fs::path& b, const fs::path& aside) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return a;
  const int err = errno;
  if (!FlagUnsupported(err)) {
    throw std::runtime_error("cannot replace '" + b.string() + "' with the new outputs: " + std::strerror(err));
  }
  std::error_code ec;
  fs::rename(b, aside, ec);
  if (ec) throw std::runtime_error("cannot replace '" + b.string() + "' with the new outputs: " + ec.message());
  fs::rename(a, b, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, b, back);  // the old outputs where they were
    throw std::runtime_error("cannot replace '" + b.string() + "' with the new outputs: " + ec.message());
  }
  return aside;
}

// Puts back previous outputs an interrupted swap left in the hidden sibling `previous`:
// whole when `target` is gone, else their unlisted entries into `target` (which holds
// the new outputs) and their listed ones deleted.
void PutBack(const fs::path& previous, const fs::path& target, const std::string& name) {
  std::error_code ec;
  if (!Exists(target)) {
    if (::rename(previous.c_str(), target.c_str()) != 0) {
      Refuse("cannot move the previous outputs " + Quote(previous) + " back to " + Quote(target) + ": " +
             std::strerror(errno));
    }
    RemoveOwnMarkers(target, name);
    return;
  }
  const std::optional<OutputMark> mark = ReadOutputMark(previous, previous);
  bool gone = false;
  const std::vector<std::string> kept =
      EndPrevious(previous, target, mark, UnlistedEntries(previous, mark.value_or(OutputMark{}), OwnNames()), &gone);
  if (!kept.empty()) {
    Refuse(Quote(previous / kept.front()) + ", left by an interrupted run, is not the testbed's and cannot go back to " +
           Quote(target / kept.front()) + " (something is there); move it by hand");
  }
  if (!gone) Refuse(Quote(previous) + " holds what an interrupted run left and the testbed cannot place; move it by hand");
}

// Clears the hidden sibling `path` of an interrupted run: a staging directory is removed,
// previous outputs put back. Anything else there is not the testbed's: refused.
void ClearLeftover(const fs::path& path, const fs::path& target, const std::string& name, const std::string& shown) {
  const std::string not_ours = Quote(path) + " is in the way of the outputs and is not the testbed's; move it away";
  if (!IsDirectory(path)) Refuse(not_ours);
  std::optional<common::DirectoryLock> lock;
  try {
    lock = common::DirectoryLock::TryLock(path);
  } catch (const std::system_error& e) {
    Refuse(Quote(path) + " is in the way of the outputs: " + e.what());
  }
  if (!lock) Refuse(Busy(shown, path));
  if (MarkerTarget(path, kPreviousMarker) == name) {  // first: it may hold a user's files
    PutBack(path, target, name);
  } else if (MarkerTarget(path, kStagingMarker) == name) {
    std::error_code ec;
    fs::remove_all(path, ec);  // all written by the run that was killed
  } else if (::rmdir(path.c_str()) != 0) {  // an empty one (a kill before its marker) is no one's
    Refuse(not_ours);
  }
}

// Makes the staging directory, locked, or refuses when another run holds it.
common::DirectoryLock TakeStaging(const fs::path& staging, const fs::path& target, const std::string& name,
                                  const std::string& shown) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (::mkdir(staging.c_str(), 0777) == 0) {
      std::optional<common::DirectoryLock> lock;
      try {
        lock = common::DirectoryLock::TryLock(staging);
      } catch (const std::system_error&) {  // removed by another claim in between
      }
      if (!lock || !lock->Holds(staging)) Refuse(Busy(shown, staging));
      try {
        WriteMarker(staging, kStagingMarker, name);
        common::WriteFileAtomically(staging / kOutputMark, OutputMarkText({}));
      } catch (...) {
        std::error_code ec;
        fs::remove_all(staging, ec);  // made and locked here: no unmarked staging is left behind
        throw;
      }
      return std::move(*lock);
    }
    if (errno != EEXIST) Refuse("cannot create the output directory " + shown + " (" + std::strerror(errno) + ")");
    ClearLeftover(staging, target, name, shown);
  }
  Refuse(Busy(shown, staging));
}

// Top-level name of a relative path.
std::string TopOf(const std::string& entry) { return entry.substr(0, entry.find('/')); }

bool Declared(const std::vector<std::string>& writes, const std::string& entry) {
  return std::find(writes.begin(), writes.end(), TopOf(entry)) != writes.end();
}

std::string InTheWay(const fs::path& shown, const std::string& entry) {
  return Quote(shown / entry) + " is not the testbed's (the directory's " + kOutputMark +
         " does not list it) and the run writes '" + TopOf(entry) + "' there; move it, or choose another --out";
}

}  // namespace

fs::path CheckOutputPath(const fs::path& dir) {
  const fs::path given = Normalised(dir);
  const std::string shown = Quote(given);
  const fs::path absolute = Normalised(fs::absolute(given));
  if (!absolute.has_relative_path()) Refuse("cannot write outputs to the root directory");
  const std::string name = absolute.filename().string();
  if (const std::string problem = common::ReservedNameProblem(name); !problem.empty()) {
    Refuse("the output directory " + shown + " cannot be used: its name " + problem);
  }
  const size_t sibling = common::StagingName(name).size();
  if (sibling > NAME_MAX) {
    Refuse("the output directory's name is " + std::to_string(name.size()) + " bytes long; at most " +
           std::to_string(NAME_MAX - (sibling - name.size())) + " (its hidden staging sibling adds " +
           std::to_string(sibling - name.size()) + ")");
  }
  if (absolute.string().size() + sibling >= PATH_MAX) {
    Refuse("the output directory " + shown + " has a path of " + std::to_string(absolute.string().size()) +
           " bytes; the system allows fewer than " + std::to_string(PATH_MAX) + " with its staging sibling");
  }
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(absolute, ec);
  if (fs::is_symlink(status)) {
    Refuse("the output directory " + shown + " is a symbolic link; give the directory it names, or another --out");
  }
  if (fs::exists(status) && !fs::is_directory(status)) {
    Refuse("the output directory " + shown + " exists and is not a directory");
  }
  for (fs::path p = absolute.parent_path(); p.has_relative_path(); p = p.parent_path()) {
    const fs::file_status s = fs::status(p, ec);  // a parent may be a link: the user's own choice
    if (fs::exists(s)) {
      if (!fs::is_directory(s)) Refuse("cannot create the output directory " + shown + ": " + Quote(p) + " is not a directory");
      break;
    }
    if (fs::is_symlink(fs::symlink_status(p, ec))) {
      Refuse("cannot create the output directory " + shown + ": " + Quote(p) + " is a symbolic link to nothing");
    }
  }
  return absolute;
}

OutputDirectory::OutputDirectory(fs::path final_dir, fs::path target, fs::path staging,
                                 std::vector<std::string> writes, common::DirectoryLock lock)
    : final_(std::move(final_dir)),
      target_(std::move(target)),
      staging_(std::move(staging)),
      writes_(std::move(writes)),
      lock_(std::move(lock)) {}

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : final_(std::move(other.final_)),
      target_(std::move(other.target_)),
      staging_(std::move(other.staging_)),
      writes_(std::move(other.writes_)),
      lock_(std::move(other.lock_)),
      committed_(other.committed_) {
  other.committed_ = true;
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // made by Claim, locked, written by this run alone
}

OutputDirectory OutputDirectory::Claim(const fs::path& dir, std::vector<std::string> writes) {
  const fs::path final_dir = Normalised(dir);
  const fs::path target = CheckOutputPath(dir);
  const std::string shown = Quote(final_dir);
  const std::string name = target.filename().string();
  const fs::path staging = target.parent_path() / common::StagingName(name);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) Refuse("cannot create the output directory " + shown + " (" + ec.message() + ")");
  common::DirectoryLock lock = TakeStaging(staging, target, name, shown);
  OutputDirectory claimed(final_dir, target, staging, std::move(writes), std::move(lock));  // removes staging on a throw
  const fs::path aside = target.parent_path() / common::PreviousName(name);
  if (Exists(aside)) ClearLeftover(aside, target, name, shown);
  if (!IsDirectory(target)) return claimed;
  const std::optional<OutputMark> mark = ReadOutputMark(target, final_dir);
  RemoveOwnMarkers(target, name);  // an interrupted swap's, even in a directory without a mark
  if (!mark) {
    if (IsEmptyDirectory(target)) return claimed;
    Refuse("the output directory " + shown + " is not empty and was not written by the testbed (it has no " +
           std::string(kOutputMark) + "); choose another --out, or empty it");
  }
  for (const std::string& entry : UnlistedEntries(target, *mark, OwnNames())) {
    if (Declared(claimed.writes_, entry)) Refuse(InTheWay(final_dir, entry));
  }
  return claimed;
}

fs::path OutputDirectory::Shown(const fs::path& path) const {
  const fs::path rel = path.lexically_relative(staging_);
  return rel.empty() || rel == "." ? final_ : final_ / rel;
}

std::string OutputDirectory::InFinalTerms(std::string message) const {
  const std::string from = staging_.string(), to = final_.string();
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
    message.replace(at, from.size(), to);
  }
  return message;
}

std::string OutputDirectory::Commit() {
  if (committed_) throw std::logic_error("OutputDirectory::Commit: already committed");
  std::vector<std::string> paths;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(staging_)) {
    const std::string rel = e.path().lexically_relative(staging_).string();
    if (std::find(OwnNames().begin(), OwnNames().end(), rel) != OwnNames().end()) continue;
    if (!Declared(writes_, rel)) {
      throw std::logic_error("OutputDirectory::Commit: the run wrote '" + rel + "', which its claim did not declare");
    }
    paths.push_back(rel);
  }
  const std::string name = target_.filename().string();
  const bool replacing = IsDirectory(target_);
  std::error_code ec;
  std::optional<OutputMark> old;
  std::vector<std::string> theirs;  // the old directory's unlisted entries
  if (replacing) {
    old = ReadOutputMark(target_, final_);
    if (!old && !IsEmptyDirectory(target_)) {
      Refuse("the output directory " + Quote(final_) + " was filled by something else during the run; nothing was changed");
    }
    if (old) theirs = UnlistedEntries(target_, *old, OwnNames());
    for (const std::string& entry : theirs) {
      if (Declared(writes_, entry) || Exists(staging_ / entry)) Refuse(InTheWay(final_, entry));
      const fs::path parent = fs::path(entry).parent_path();
      if (parent.empty()) continue;
      fs::create_directories(staging_ / parent, ec);  // the testbed's, so that the entry has its place
      if (ec) throw std::runtime_error("cannot create '" + (final_ / parent).string() + "': " + ec.message());
      for (fs::path p = parent; !p.empty(); p = p.parent_path()) paths.push_back(p.string());
    }
  }
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  const std::string mark = OutputMarkText(paths);
  if (mark.size() > kMaxMarkBytes) {  // the next run would refuse it
    throw std::runtime_error("the run wrote " + std::to_string(paths.size()) + " files into '" + final_.string() +
                             "', more than its mark may list (" + std::to_string(kMaxMarkBytes >> 20) +
                             " MiB); keep fewer frames (output.render.frames)");
  }
  common::WriteFileAtomically(staging_ / kOutputMark, mark);

  if (!replacing) {
    fs::rename(staging_, target_, ec);
    if (ec) throw std::runtime_error("cannot move the outputs to '" + final_.string() + "': " + ec.message());
    committed_ = true;
    fs::remove(target_ / kStagingMarker, ec);
    return "";
  }
  RemoveOwnMarkers(target_, name);
  WriteMarker(target_, kPreviousMarker, name);  // a kill from here on leaves it to be put back
  const std::optional<common::DirectoryLock> old_lock = common::DirectoryLock::TryLock(target_);
  if (!old_lock) throw std::runtime_error("cannot lock '" + final_.string() + "' to replace it");
  const fs::path previous = Exchange(staging_, target_, target_.parent_path() / common::PreviousName(name));
  committed_ = true;
  fs::remove(target_ / kStagingMarker, ec);
  bool gone = false;
  const std::vector<std::string> kept = EndPrevious(previous, target_, old, theirs, &gone);
  if (gone) return "";
  std::string names;
  for (const std::string& k : kept) names += (names.empty() ? "" : ", ") + k;
  return "kept " + Quote(previous) + ": it holds what the testbed did not write and could not put back in " +
         Quote(final_) + (names.empty() ? "" : " (" + names + ")") + "; the next run there tries again";
}

}  // namespace testbed::outputs
