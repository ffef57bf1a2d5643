// `testbed`: the command-line front end. `run` simulates one scene and writes its outputs;
// `check` runs scenes against their `expect:` blocks; `compare` runs one scene on both
// plants; `export` prints the effective scene; `overlay` draws several runs' figures
// together; `sweep` runs studies over many runs; `schema` prints the scene format. Each
// command is its own file (app/<command>_command.h); this one only wires them: it parses
// the command line, runs the command given, and maps an escaping exception to the exit
// code (0 success, 1 a run failed or an expectation did not hold, 2 bad input, 3 a bug).
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>

#include "app/check_command.h"
#include "app/compare_command.h"
#include "app/exit_code.h"
#include "app/export_command.h"
#include "app/overlay_command.h"
#include "app/run_command.h"
#include "app/schema_command.h"
#include "app/sweep_command.h"

#ifndef TESTBED_VERSION
#error "TESTBED_VERSION must be the project's version (app/CMakeLists.txt)"
#endif

namespace {

// For the exception being handled: its line on stderr, and its exit code.
int ReportFailure() {
  const testbed::app::ExitReport report = testbed::app::ReportCurrentException();
  std::fprintf(stderr, "%s\n", report.message.c_str());
  return report.code;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f, prlimit --fsize) then fails the write with EFBIG, which
  // is reported, instead of killing the process half-way; children inherit this.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"SDRE-APF obstacle-avoidance testbed for car-like robots.\n"
               "Exit codes: 0 success, 1 run failed or expectation not met, 2 bad input, 3 a bug "
               "in the testbed."};
  app.set_version_flag("--version", "testbed " TESTBED_VERSION);
  app.require_subcommand(1);
  testbed::app::RunArgs run_args;
  CLI::App* run = testbed::app::AddRunCommand(&app, &run_args);
  testbed::app::CheckArgs check_args;
  CLI::App* check = testbed::app::AddCheckCommand(&app, &check_args);
  testbed::app::CompareArgs compare_args;
  CLI::App* compare = testbed::app::AddCompareCommand(&app, &compare_args);
  testbed::app::ExportArgs export_args;
  CLI::App* exporter = testbed::app::AddExportCommand(&app, &export_args);
  testbed::app::OverlayArgs overlay_args;
  CLI::App* overlay = testbed::app::AddOverlayCommand(&app, &overlay_args);
  testbed::app::SweepArgs sweep_args;
  CLI::App* sweep = testbed::app::AddSweepCommand(&app, &sweep_args);
  CLI::App* schema = testbed::app::AddSchemaCommand(&app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? testbed::app::kExitOk : testbed::app::kExitBadInput;
  } catch (...) {  // an option's value the testbed refuses (--set without '=')
    return ReportFailure();
  }

  try {
    if (*run) return testbed::app::RunRunCommand(run_args);
    if (*check) return testbed::app::RunCheckCommand(check_args);
    if (*compare) return testbed::app::RunCompareCommand(compare_args);
    if (*exporter) return testbed::app::RunExportCommand(export_args);
    if (*overlay) return testbed::app::RunOverlayCommand(overlay_args);
    if (*sweep) return testbed::app::RunSweepCommand(*sweep, sweep_args);
    if (*schema) return testbed::app::RunSchemaCommand();
    std::fprintf(stderr, "testbed: bug: no command ran (require_subcommand(1) should have refused)\n");
    return testbed::app::kExitBug;
  } catch (...) {
    return ReportFailure();
  }
}
