#include "common/shared_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace testbed::common {

std::shared_ptr<const SharedLibrary> SharedLibrary::Open(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error(why ? why : ("cannot load " + path));
  }
  return std::shared_ptr<const SharedLibrary>(new SharedLibrary(handle, path));
}

SharedLibrary::~SharedLibrary() { dlclose(handle_); }

void* SharedLibrary::Symbol(const char* symbol) const {
  dlerror();
  return dlsym(handle_, symbol);
}

}  // namespace testbed::common
