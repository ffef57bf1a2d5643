#include "config/scene_error.h"

#include <utility>

namespace testbed::config {
namespace {

std::string FormatWhat(const std::string& file, bool option, int line, int column,
                       const std::string& key, const std::string& message) {
  const std::string place =
      option ? file + " (column " + std::to_string(column) + ")"
             : file + ":" + std::to_string(line) + ":" + std::to_string(column);
  return place + ": " + key + ": " + message;
}

}  // namespace

SceneError::SceneError(const Source& source, std::string key, std::string message)
    : InputError(FormatWhat(source.label ? *source.label : "", source.option, source.line,
                            source.column, key, message)),
      file_(source.label ? *source.label : ""),
      option_(source.option),
      line_(source.line),
      column_(source.column),
      key_(std::move(key)),
      message_(std::move(message)) {}

SceneError::SceneError(std::string file, int line, int column, std::string key,
                       std::string message)
    : SceneError(Source{std::make_shared<const std::string>(std::move(file)), false, line, column},
                 std::move(key), std::move(message)) {}

}  // namespace testbed::config
