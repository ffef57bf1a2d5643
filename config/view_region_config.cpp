#include "config/view_region_config.h"

#include <sstream>

namespace testbed::config {

MaybeIssue ValidateRegion(const std::optional<Eigen::Vector4d>& region, const char* key) {
  if (!region) return std::nullopt;
  const Eigen::Vector4d& r = *region;
  if (!r.allFinite()) return Issue(key, "every bound must be a finite number (m)");
  std::ostringstream found;
  found << ", found [" << r[0] << ", " << r[1] << ", " << r[2] << ", " << r[3] << "] m";
  if (!(r[0] < r[1] && r[2] < r[3])) {
    return Issue(key, "must be [x_min, x_max, y_min, y_max] with x_min < x_max and y_min < y_max" + found.str());
  }
  const double width = r[1] - r[0], height = r[3] - r[2];
  if (width < kMinViewSide || height < kMinViewSide || width > kMaxViewSide || height > kMaxViewSide) {
    std::ostringstream sides;
    sides << "each side must be between " << kMinViewSide << " and " << kMaxViewSide << " m" << found.str();
    return Issue(key, sides.str());
  }
  return std::nullopt;
}

}  // namespace testbed::config
