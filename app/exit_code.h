// The command line's exit codes and how an escaping exception maps to one: 2 for bad
// input (a scene, an option, a file it names), 3 for a bug (a violated contract: the
// loader lets no bad input through, so nothing else should throw a logic_error), 1 for a
// run that failed (I/O, a tool, resources).
#pragma once

#include <exception>
#include <string>

namespace testbed::app {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;    // a run failed, or an expectation did not hold
constexpr int kExitBadInput = 2;  // bad input: scene file or command line; nothing written
constexpr int kExitBug = 3;       // an internal error: a bug in the testbed

struct ExitReport {
  int code;
  std::string message;  // the line for stderr
};

// For the exception being handled (call inside a catch block).
ExitReport ReportCurrentException();

}  // namespace testbed::app
