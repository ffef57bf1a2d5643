#include "app/render_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/install_layout.h"

#ifndef TESTBED_RENDER_LIBRARY
#error "TESTBED_RENDER_LIBRARY must name the render module's file (its soname)"
#endif

namespace testbed::app {
namespace {

using OpenFn = decltype(&testbed_render_open_session);

// The module beside this library (both are in <build>/lib, or <prefix>/lib), by its full
// path: a bare name would be looked up in the RUNPATH of dlopen's caller, which under
// AddressSanitizer is the sanitizer's interceptor, not this library.
std::string ModulePath() {
  Dl_info self{};
  if (dladdr(reinterpret_cast<const void*>(&OpenRenderSession), &self) != 0 && self.dli_fname != nullptr) {
    return (std::filesystem::path(self.dli_fname).parent_path() / TESTBED_RENDER_LIBRARY).string();
  }
  return TESTBED_RENDER_LIBRARY;
}

OpenFn LoadEntryPoint() {
  // RTLD_GLOBAL is not needed: the module finds the engine through its own dependencies.
  const std::string path = ModulePath();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("rendering needs the render module " TESTBED_RENDER_LIBRARY
                                         ", which cannot be loaded: ") +
                             (why != nullptr ? why : "unknown reason") +
                             " (a broken installation, or run without --render)");
  }
  void* entry = dlsym(handle, render::kRenderEntryPoint);
  if (entry == nullptr) {
    throw std::runtime_error(std::string("the render module " TESTBED_RENDER_LIBRARY " has no ") +
                             render::kRenderEntryPoint + " (a mismatched installation)");
  }
  return reinterpret_cast<OpenFn>(entry);
}

}  // namespace

std::unique_ptr<render::RenderSession> OpenRenderSession(const scene::Scene& scene,
                                                         const std::filesystem::path& assets) {
  static const OpenFn open = LoadEntryPoint();
  return std::unique_ptr<render::RenderSession>(open(scene, AssetSearchPath(assets)));
}

}  // namespace testbed::app
