// libFuzzer target on the scene loader: any bytes either load, or fail with a SceneError
// (bad input, with its place); anything else escaping is a bug, and so is a sanitizer
// report. A scene that loads must survive its canonical form: exporting and reloading it
// gives the same canonical text (what `testbed export` promises).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/scene_error.h"
#include "engine/canonical_scene.h"
#include "engine/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  testbed::engine::Scene scene;
  try {
    scene = testbed::engine::LoadSceneFromString(text, "fuzz.yaml");
  } catch (const testbed::config::SceneError&) {
    return 0;  // rejected with a place: what bad input must get
  }
  const std::string canonical = testbed::engine::CanonicalSceneYaml(scene);
  try {
    const testbed::engine::Scene again = testbed::engine::LoadSceneFromString(canonical, "canonical.yaml");
    if (testbed::engine::CanonicalSceneYaml(again) != canonical) {
      std::fprintf(stderr, "the canonical scene does not reproduce itself:\n%s\n", canonical.c_str());
      std::abort();
    }
  } catch (const testbed::config::SceneError& e) {
    std::fprintf(stderr, "the canonical form of a loaded scene does not load: %s\n%s\n", e.what(), canonical.c_str());
    std::abort();
  }
  return 0;
}
