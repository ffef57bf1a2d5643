#include "outputs/output_directory.h"

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/atomic_file.h"
#include "config/config_issue.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkHeader =
    "# testbed output directory: every path listed below was written by the testbed, which\n"
    "# replaces this directory whole on its next run here and deletes only these paths.\n";

[[noreturn]] void Refuse(const std::string& message) { throw config::InputError(message); }

// "out/" and "out" name the same directory; the root has no sibling to stage in.
fs::path Normalised(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.has_relative_path() && !p.has_filename()) p = p.parent_path();
  return p;
}

bool IsEmptyDirectory(const fs::path& dir) {
  std::error_code ec;
  return fs::directory_iterator(dir, ec) == fs::directory_iterator();
}

// The paths a marked directory lists (relative), or nothing without a mark.
std::vector<fs::path> ListedPaths(const fs::path& dir) {
  std::vector<fs::path> listed;
  std::ifstream in(dir / kOutputMark);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') listed.emplace_back(line);
  }
  return listed;
}

// Deletes what the mark of `dir` lists (files, then the listed directories once empty),
// the mark, and `dir` if nothing else is left; returns whether it is gone.
bool RemoveListed(const fs::path& dir) {
  std::vector<fs::path> listed = ListedPaths(dir);
  std::error_code ec;
  for (const fs::path& p : listed) {
    if (!fs::is_directory(fs::symlink_status(dir / p, ec))) fs::remove(dir / p, ec);
  }
  std::sort(listed.rbegin(), listed.rend());  // children before their parents
  for (const fs::path& p : listed) {
    if (fs::is_directory(fs::symlink_status(dir / p, ec)) && IsEmptyDirectory(dir / p)) fs::remove(dir / p, ec);
  }
  fs::remove(dir / kOutputMark, ec);
  return IsEmptyDirectory(dir) && fs::remove(dir, ec);
}

// Swaps two directories' names atomically, or (on a file system without
// RENAME_EXCHANGE) moves `b` aside to `aside` and `a` in its place. Returns where `b`'s
// old contents are.
fs::path Exchange(const fs::path& a, const fs::path& b, const fs::path& aside) {
  if (renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return a;
  const int err = errno;
  if (err != EINVAL && err != ENOSYS && err != ENOTSUP) {
    throw std::runtime_error("cannot replace '" + b.string() + "' with the new outputs: " + std::strerror(err));
  }
  std::error_code ec;
  fs::rename(b, aside, ec);
  if (!ec) fs::rename(a, b, ec);
  if (ec) throw std::runtime_error("cannot replace '" + b.string() + "' with the new outputs: " + ec.message());
  return aside;
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path final_dir, fs::path target, fs::path staging)
    : final_(std::move(final_dir)), target_(std::move(target)), staging_(std::move(staging)) {}

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : final_(std::move(other.final_)),
      target_(std::move(other.target_)),
      staging_(std::move(other.staging_)),
      committed_(other.committed_) {
  other.committed_ = true;
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // made by Claim, written by this run alone
}

OutputDirectory OutputDirectory::Claim(const fs::path& dir) {
  const fs::path final_dir = Normalised(dir);
  const fs::path absolute = Normalised(fs::absolute(final_dir));
  if (!absolute.has_relative_path()) Refuse("cannot write outputs to the root directory");
  const std::string shown = "'" + final_dir.string() + "'";
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(absolute, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    Refuse("the output directory " + shown + " exists and is not a directory");
  }
  if (fs::is_directory(status) && !IsEmptyDirectory(absolute) && !fs::exists(absolute / kOutputMark, ec)) {
    Refuse("the output directory " + shown + " is not empty and was not written by the testbed (it has no " +
           std::string(kOutputMark) + "); choose another --out, or empty it");
  }
  const fs::path staging = absolute.parent_path() / ("." + absolute.filename().string() + ".testbed-staging");
  if (fs::exists(fs::symlink_status(staging, ec))) {
    if (!fs::is_directory(fs::symlink_status(staging, ec)) || !fs::exists(staging / kOutputMark, ec)) {
      Refuse("'" + staging.string() + "' is in the way of the outputs and is not the testbed's; remove it");
    }
    fs::remove_all(staging, ec);  // left by a killed run
  }
  fs::create_directories(absolute.parent_path(), ec);
  if (ec || !fs::create_directory(staging, ec) || ec) {
    Refuse("cannot create the output directory " + shown + " (" + (ec ? ec.message() : "it exists") + ")");
  }
  OutputDirectory claimed(final_dir, absolute, staging);
  common::WriteFileAtomically(staging / kOutputMark, kMarkHeader);  // a staging dir is the testbed's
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
    const fs::path rel = e.path().lexically_relative(staging_);
    if (rel != kOutputMark) paths.push_back(rel.string());
  }
  std::sort(paths.begin(), paths.end());
  std::string mark = kMarkHeader;
  for (const std::string& p : paths) mark += p + "\n";
  common::WriteFileAtomically(staging_ / kOutputMark, mark);

  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(staging_, target_, ec);
    if (ec) throw std::runtime_error("cannot move the outputs to '" + final_.string() + "': " + ec.message());
    committed_ = true;
    return "";
  }
  const fs::path aside = target_.parent_path() / ("." + target_.filename().string() + ".testbed-old");
  const fs::path old = Exchange(staging_, target_, aside);
  committed_ = true;
  if (RemoveListed(old)) return "";
  return "kept '" + old.string() + "': the previous outputs in '" + final_.string() +
         "' held files the testbed did not write";
}

}  // namespace testbed::outputs
