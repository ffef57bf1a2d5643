// A problem with a scene, reported where the user wrote it. what() is
//   FILE:LINE:COLUMN: KEY: MESSAGE            for a scene file, or
//   OPTION (column C): KEY: MESSAGE           for a command-line option (`--set ...`).
// Bad input: the command line exits with code 2 and writes nothing.
#pragma once

#include <string>

#include "config/config_issue.h"
#include "config/node.h"

namespace testbed::config {

// "FILE:LINE:COLUMN", or "OPTION (column C)" for a command-line option.
std::string PlaceText(const Source& source);

class SceneError : public InputError {
 public:
  SceneError(const Source& source, std::string key, std::string message);
  SceneError(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const { return file_; }  // the file, or the option as typed
  bool from_option() const { return option_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }  // dotted path, e.g. "controller.R[1]"
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  bool option_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

}  // namespace testbed::config
