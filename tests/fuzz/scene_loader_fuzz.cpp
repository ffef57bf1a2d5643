// libFuzzer target on the scene loader: any bytes either load, or fail with a SceneError
// (bad input, with its place); anything else escaping is a bug, and so is a sanitizer
// report. A scene that loads must survive its canonical form: exporting and reloading it
// gives the same canonical text (what `testbed export` promises).
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/scene_error.h"
#include "scene/scene_loader.h"
#include "tests/fuzz/canonical_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  testbed::scene::Scene scene;
  try {
    scene = testbed::scene::LoadSceneFromString(text, "fuzz.yaml");
  } catch (const testbed::config::SceneError&) {
    return 0;  // rejected with a place: what bad input must get
  }
  testbed::fuzz::CheckCanonicalRoundTrip(scene, "a loaded scene");
  return 0;
}
