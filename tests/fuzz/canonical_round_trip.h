// The fuzz targets' shared check on a scene that loaded: its canonical form must load and
// reproduce itself (what `testbed export` and `sweep export` promise); aborts otherwise.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/scene_error.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"

namespace testbed::fuzz {

inline void CheckCanonicalRoundTrip(const scene::Scene& scene, const char* what) {
  const std::string canonical = scene::CanonicalSceneYaml(scene);
  try {
    const scene::Scene again = scene::LoadSceneFromString(canonical, "canonical.yaml");
    if (scene::CanonicalSceneYaml(again) != canonical) {
      std::fprintf(stderr, "%s: the canonical scene does not reproduce itself:\n%s\n", what, canonical.c_str());
      std::abort();
    }
  } catch (const config::SceneError& e) {
    std::fprintf(stderr, "%s: the canonical form does not load: %s\n%s\n", what, e.what(), canonical.c_str());
    std::abort();
  }
}

}  // namespace testbed::fuzz
