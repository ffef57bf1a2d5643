// Reads a scene from a YAML file (format: docs/scene-format.md) and validates it once.
// Every problem becomes a SceneError naming the file, line, column and key.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/scene.h"

namespace testbed::engine {

class SceneError : public std::runtime_error {
 public:
  // what() is "FILE:LINE:COLUMN: KEY: MESSAGE" (line and column 1-based).
  SceneError(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }  // dotted path, e.g. "controller.R"
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

// Loads and validates the scene at `path`. Throws SceneError on any problem.
Scene LoadScene(const std::string& path);

// Same, from YAML text; `file_label` names the source in errors and source_path.
Scene LoadSceneFromString(const std::string& yaml_text, const std::string& file_label);

}  // namespace testbed::engine
