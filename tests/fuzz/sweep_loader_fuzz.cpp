// libFuzzer target on the sweep loader: any bytes either give a sweep, or fail with a
// SceneError (bad input, with its place); anything else escaping is a bug, and so is a
// sanitizer report. The base scene is always scenes/paper/constant-velocity-ppf.yaml,
// whatever `scene:` names. A sweep of at most 20 runs is also checked run by run (the
// loader's own pass), and its first run exported and reloaded must keep its canonical text.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "config/scene_error.h"
#include "scene/scene_loader.h"
#include "sweep/sweep_loader.h"
#include "tests/fuzz/canonical_round_trip.h"

namespace {

const std::string& BaseScene() {
  static const std::string text = [] {
    std::ifstream in(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  testbed::sweep::SweepDefinition sweep;
  try {
    sweep = testbed::sweep::ParseSweep(text, "fuzz-sweep.yaml", [](const std::string&) { return BaseScene(); });
    if (sweep.RunCount() > 20) return 0;  // a bounded cost per input
    testbed::sweep::CheckRuns(&sweep);
  } catch (const testbed::config::SceneError&) {
    return 0;  // rejected with a place: what bad input must get
  }
  const testbed::sweep::MaterializedRun run = testbed::sweep::Materialize(sweep, 0);
  testbed::fuzz::CheckCanonicalRoundTrip(run.scene, "run 0 of a sweep");
  return 0;
}
