// How an exception escaping a command maps to the exit code: bad input 2, a bug 3 (and
// says so), a failed run 1.
#include "app/exit_code.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "config/config_issue.h"
#include "config/scene_error.h"

namespace testbed::app {
namespace {

template <class E>
ExitReport ReportOf(const E& e) {
  try {
    throw e;
  } catch (...) {
    return ReportCurrentException();
  }
}

TEST(ExitCode, BadInputIsTwo) {
  const ExitReport scene = ReportOf(config::SceneError("s.yaml", 3, 4, "dt", "must be > 0 s"));
  EXPECT_EQ(scene.code, kExitBadInput);
  EXPECT_EQ(scene.message, "error: s.yaml:3:4: dt: must be > 0 s");
  EXPECT_EQ(ReportOf(config::InputError("mesh 'x.obj': no triangles")).code, kExitBadInput);
}

TEST(ExitCode, AViolatedContractIsABugThree) {
  const ExitReport bug = ReportOf(config::ConfigError("DynamicPlant", config::Issue("dt", "must be > 0 s")));
  EXPECT_EQ(bug.code, kExitBug);
  EXPECT_EQ(bug.message,
            "internal error (a bug in the testbed; please report it): DynamicPlant: dt: must be > 0 s");
  EXPECT_EQ(ReportOf(std::out_of_range("wheel 7")).code, kExitBug);
  EXPECT_EQ(ReportOf(42).code, kExitBug);
}

TEST(ExitCode, AFailedRunIsOne) {
  const ExitReport io = ReportOf(std::runtime_error("cannot write 'out/metrics.json'"));
  EXPECT_EQ(io.code, kExitFailed);
  EXPECT_EQ(io.message, "error: cannot write 'out/metrics.json'");
}

}  // namespace
}  // namespace testbed::app
