// A directory of outputs that the testbed owns, replaced whole by each run. It is marked
// by a `.testbed-output` file listing every path the run wrote there. A run writes into a
// fresh hidden sibling (`.NAME.testbed-staging`) and, once everything is written, swaps it
// with the old directory in one step (renameat2 RENAME_EXCHANGE), then deletes the old
// directory's listed files: no stale file of an earlier run remains beside new ones, a
// failed or killed run leaves the old outputs as they were, and nothing the testbed did
// not write is ever deleted.
#pragma once

#include <filesystem>
#include <string>

namespace testbed::outputs {

inline constexpr const char* kOutputMark = ".testbed-output";

class OutputDirectory {
 public:
  // Claims `dir` for a run's outputs. Throws config::InputError (bad input: nothing was
  // written) when `dir` exists and is not a directory, or is a non-empty directory without
  // the mark (the testbed never writes into a directory it did not make), or when a
  // staging directory left there is not the testbed's. A marked staging directory left by
  // a killed run is removed.
  static OutputDirectory Claim(const std::filesystem::path& dir);

  OutputDirectory(OutputDirectory&& other) noexcept;
  OutputDirectory& operator=(OutputDirectory&&) = delete;
  // Without Commit: removes the staging directory (the old outputs stay).
  ~OutputDirectory();

  // Where the run writes (exists, empty but for the mark).
  const std::filesystem::path& staging() const { return staging_; }
  // Where the outputs will be.
  const std::filesystem::path& final_dir() const { return final_; }
  // `path` inside staging() as it will be named once committed (for messages).
  std::filesystem::path Shown(const std::filesystem::path& path) const;
  // `message` with every mention of staging() replaced by final_dir() (for errors).
  std::string InFinalTerms(std::string message) const;

  // Lists every file and directory in staging() in the mark, then puts staging() in
  // place of final_dir() and deletes the old outputs' listed paths. Returns a warning
  // ("" if none), e.g. when the old directory held files the testbed did not write (they
  // are kept in the staging path). Throws std::runtime_error when the swap fails (the
  // old outputs then stay).
  std::string Commit();

 private:
  OutputDirectory(std::filesystem::path final_dir, std::filesystem::path target, std::filesystem::path staging);
  std::filesystem::path final_;   // as given (for messages)
  std::filesystem::path target_;  // final_ made absolute at Claim (the working directory may change)
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace testbed::outputs
