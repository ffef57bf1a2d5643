// A directory of outputs that the testbed owns, replaced by each run. It is marked by a
// `.testbed-output` file listing every path the run wrote there (outputs/output_mark.h). A
// run writes into a fresh hidden sibling (`.NAME.testbed-staging`, common/output_names.h),
// locked against other runs for its whole life, and, once everything is written, swaps it
// with the old directory in one step (renameat2 RENAME_EXCHANGE), moves back what the old
// directory held that its mark does not list, and deletes the old listed paths: no stale
// file of an earlier run remains beside new ones, a failed or killed run leaves the old
// outputs as they were, and nothing the testbed did not write is moved from its place or
// deleted. The hidden directories carry a marker naming their directory, and are taken
// for leftovers of an interrupted run (and cleared or put back) only when it names this one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/directory_lock.h"
#include "outputs/output_mark.h"

namespace testbed::outputs {

// The checks every command's output directory passes before anything is written there
// (`run`'s and `sweep run`'s --out): not the root, not a symbolic link (dangling or not),
// not a file, not below a file, a name ReservedNameProblem accepts, and short enough for
// its hidden siblings. Returns `dir` made absolute and normal; throws config::InputError
// naming `dir` as given.
std::filesystem::path CheckOutputPath(const std::filesystem::path& dir);

class OutputDirectory {
 public:
  // Claims `dir` for a run whose outputs are the top-level names in `writes` (a directory
  // name stands for all below it), before anything is simulated. Throws config::InputError
  // (bad input: nothing was written or deleted) when `dir` is a symbolic link or not a
  // directory, lies under a file, has a name ReservedNameProblem refuses or too long for
  // its staging sibling; when it is a non-empty directory without the mark (the testbed
  // never writes into a directory it did not make) or its mark is invalid; when it holds
  // an entry the mark does not list at a name in `writes`; when another process is writing
  // it ("another run is writing DIR"); or when a hidden sibling in the way is not the
  // testbed's. The leftovers of an interrupted run are cleared first.
  static OutputDirectory Claim(const std::filesystem::path& dir, std::vector<std::string> writes);

  OutputDirectory(OutputDirectory&& other) noexcept;
  OutputDirectory& operator=(OutputDirectory&&) = delete;
  // Without Commit: removes the staging directory (the old outputs stay).
  ~OutputDirectory();

  // Where the run writes (exists, empty but for the testbed's marks).
  const std::filesystem::path& staging() const { return staging_; }
  // Where the outputs will be.
  const std::filesystem::path& final_dir() const { return final_; }
  // `path` inside staging() as it will be named once committed (for messages).
  std::filesystem::path Shown(const std::filesystem::path& path) const;
  // `message` with every mention of staging() replaced by final_dir() (for errors).
  std::string InFinalTerms(std::string message) const;

  // Lists every file and directory in staging() in the mark, puts staging() in place of
  // final_dir(), moves the old directory's unlisted entries to the same paths in the new
  // one and deletes the old listed paths. Returns a warning ("" if none), e.g. when an
  // unlisted entry could not be moved back (it is then kept, and named). Throws
  // config::InputError when the old directory changed meanwhile so that an unlisted entry
  // lies where the run wrote, std::logic_error when staging() holds a name the claim did
  // not declare (a bug), and std::runtime_error when the swap fails; the old outputs then
  // stay as they were.
  std::string Commit();

 private:
  OutputDirectory(std::filesystem::path final_dir, std::filesystem::path target, std::filesystem::path staging,
                  std::vector<std::string> writes, common::DirectoryLock lock);
  std::filesystem::path final_;   // as given (for messages)
  std::filesystem::path target_;  // final_ made absolute at Claim (the working directory may change)
  std::filesystem::path staging_;
  std::vector<std::string> writes_;
  common::DirectoryLock lock_;    // on staging_, from Claim to the end
  bool committed_ = false;
};

}  // namespace testbed::outputs
