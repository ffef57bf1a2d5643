// A fixed area for a figure or a camera: output.plots.region and output.render.region,
// [x_min, x_max, y_min, y_max] in m. Absent, each follows the run (scene::ViewRegion).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "config/config_issue.h"

namespace testbed::config {

// The sides an area may have (m): the renderer draws at most kMaxViewSide across (its
// depth and grid are sized for it), and a side below kMinViewSide is no view at all.
inline constexpr double kMinViewSide = 1e-3;
inline constexpr double kMaxViewSide = 1e5;

// Finite, x_min < x_max and y_min < y_max, each side within [kMinViewSide, kMaxViewSide];
// `key` names it in the issue.
MaybeIssue ValidateRegion(const std::optional<Eigen::Vector4d>& region, const char* key);

}  // namespace testbed::config
