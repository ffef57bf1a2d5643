// A command's output directory (outputs/output_directory.h) as the commands use it: the
// names a run writes into it, writing into its staging with errors that name the final
// paths, and putting it in place with a warning for what could not be put back.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "config/config_issue.h"
#include "outputs/output_directory.h"

namespace testbed::app {

// What a run writes into its directory: its files, and with `drawn` its plots, frames and video.
std::vector<std::string> RunNames(bool drawn);

// Runs `write` (what writes into dir's staging); its errors name the final paths.
template <class Write>
auto Writing(const outputs::OutputDirectory& dir, Write&& write) {
  try {
    return write();
  } catch (const config::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(dir.InFinalTerms(e.what()));
  }
}

// Puts a run's outputs in place; says so on stderr when something of the user's in the old
// directory could not be put back at its path (it is kept, and named).
void Commit(outputs::OutputDirectory& dir);

}  // namespace testbed::app
