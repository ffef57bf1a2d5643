#include "common/file_text.h"

#include <fstream>
#include <sstream>

namespace testbed::common {

std::optional<std::string> ReadFileText(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace testbed::common
