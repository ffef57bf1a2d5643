#include "config/codec.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace testbed::config {

std::string ReadPathString(const Node& n, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string text = ReadString(n, path);
  if (text.empty()) Fail(n, path, "expected a file name, found an empty string");
  fs::path p(text);
  if (p.is_relative() && !n.source.option && n.source.label) {
    p = fs::path(*n.source.label).parent_path() / p;
  }
  std::error_code ec;
  p = fs::absolute(p, ec).lexically_normal();
  const fs::file_status status = fs::status(p, ec);
  if (!fs::exists(status)) Fail(n, path, "file '" + p.string() + "' does not exist");
  if (fs::is_directory(status)) Fail(n, path, "'" + p.string() + "' is a directory, expected a file");
  if (!fs::is_regular_file(status)) {
    Fail(n, path, "'" + p.string() + "' is not a regular file (a device, FIFO or socket)");
  }
  std::ifstream in(p, std::ios::binary);
  if (!in || in.peek() == std::ifstream::traits_type::eof()) {
    Fail(n, path, "file '" + p.string() + "' cannot be read or is empty");
  }
  return p.string();
}

}  // namespace testbed::config
