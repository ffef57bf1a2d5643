#include "config/scene_error.h"

#include <utility>

namespace testbed::config {

std::string PlaceText(const Source& source) {
  const std::string file = source.label ? *source.label : "";
  return source.option ? file + " (column " + std::to_string(source.column) + ")"
                       : file + ":" + std::to_string(source.line) + ":" + std::to_string(source.column);
}

namespace {

std::string FormatWhat(const Source& source, const std::string& key, const std::string& message) {
  return PlaceText(source) + ": " + key + ": " + message;
}

}  // namespace

SceneError::SceneError(const Source& source, std::string key, std::string message)
    : InputError(FormatWhat(source, key, message)),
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
