// A shared library opened with dlopen, closed when the last holder lets go: how plug-ins
// are loaded. Opening the same path twice gives the same library (the loader's own
// reference count).
#pragma once

#include <memory>
#include <string>

namespace testbed::common {

class SharedLibrary {
 public:
  // Opens `path` (RTLD_NOW | RTLD_LOCAL: every symbol resolved now, none shared with other
  // plug-ins); throws std::runtime_error with dlerror()'s text.
  static std::shared_ptr<const SharedLibrary> Open(const std::string& path);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The address of `symbol`, or nullptr when the library does not export it.
  void* Symbol(const char* symbol) const;
  const std::string& path() const { return path_; }

 private:
  SharedLibrary(void* handle, std::string path) : handle_(handle), path_(std::move(path)) {}
  void* handle_;
  std::string path_;
};

}  // namespace testbed::common
