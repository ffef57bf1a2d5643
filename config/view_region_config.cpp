#include "config/view_region_config.h"

#include <sstream>

namespace testbed::config {

MaybeIssue ValidateRegion(const std::optional<Eigen::Vector4d>& region, const char* key) {
  if (!region) return std::nullopt;
  const Eigen::Vector4d& r = *region;
  if (!r.allFinite()) return Issue(key, "every bound must be a finite number (m)");
  if (r[0] < r[1] && r[2] < r[3]) return std::nullopt;
  std::ostringstream message;
  message << "must be [x_min, x_max, y_min, y_max] with x_min < x_max and y_min < y_max, found [" << r[0] << ", "
          << r[1] << ", " << r[2] << ", " << r[3] << "] m";
  return Issue(key, message.str());
}

}  // namespace testbed::config
