// A sweep file written into a scratch directory beside a copy of a paper scene, for the
// sweep tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_files.h"

namespace testbed::sweep::testing {

inline const std::string kBaseScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml";

// DIR/sweep.yaml with `text` after "name: NAME\nscene: <the paper scene>\n".
inline std::filesystem::path WriteSweep(const std::filesystem::path& dir, const std::string& text,
                                        const std::string& name = "t") {
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / "sweep.yaml";
  std::ofstream(p) << "name: " << name << "\nscene: " << kBaseScene << "\n" << text;
  return p;
}

}  // namespace testbed::sweep::testing
