#include "common/output_names.h"

namespace testbed::common {

std::string StagingName(std::string_view dir_name) {
  return "." + std::string(dir_name) + std::string(kStagingSuffix);
}

std::string PreviousName(std::string_view dir_name) {
  return "." + std::string(dir_name) + std::string(kPreviousSuffix);
}

std::string ReservedNameProblem(std::string_view name) {
  if (name.starts_with('.')) return "starts with '.' (the testbed's hidden directories do)";
  for (const std::string_view suffix : {kStagingSuffix, kPreviousSuffix}) {
    if (name.ends_with(suffix)) {
      return "ends in '" + std::string(suffix) + "' (the testbed names its own hidden directories so)";
    }
  }
  return "";
}

}  // namespace testbed::common
