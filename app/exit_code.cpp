#include "app/exit_code.h"

#include <stdexcept>

#include "config/config_issue.h"

namespace testbed::app {

ExitReport ReportCurrentException() {
  constexpr const char* kBug = "internal error (a bug in the testbed; please report it): ";
  try {
    throw;
  } catch (const config::InputError& e) {
    return {kExitBadInput, std::string("error: ") + e.what()};
  } catch (const std::logic_error& e) {
    return {kExitBug, kBug + std::string(e.what())};
  } catch (const std::exception& e) {
    return {kExitFailed, std::string("error: ") + e.what()};
  } catch (...) {
    return {kExitBug, kBug + std::string("an exception of unknown type")};
  }
}

}  // namespace testbed::app
