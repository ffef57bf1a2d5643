// The limits of a scene, in one place: the bounds beyond which a run would overflow,
// allocate without limit or lose its precision, checked at load (the schema's ranges and
// the scene's rules read them; docs/scene-format.md lists them).
#pragma once

#include <cmath>
#include <cstddef>

#include "config/range.h"

namespace testbed::scene {

// "A whole multiple" (duration and control_period of dt, the sensing block's times of
// control_period) within this relative tolerance: ratio = time / period is a whole number
// when |ratio − round(ratio)| ≤ 1e-9 · ratio (so 0 is, and 1e-12 is not).
inline constexpr double kWholeMultipleTolerance = 1e-9;
inline bool IsWholeRatio(double ratio) {
  return !(std::abs(ratio - std::round(ratio)) > kWholeMultipleTolerance * ratio);
}

inline constexpr config::Range kPhysicsStepRange{1e-6, false, 0.1, false, "", "Bullet skips shorter steps"};  // s
inline constexpr config::Range kDurationRange{0.0, true, 1e7, false};                                         // s
inline constexpr config::Range kCoordinateRange{-1e5, false, 1e5, false, "",
                                                "positions are limited to |x|, |y| <= 1e5 m", ""};  // m
inline constexpr config::Range kSpeedRange{-1e3, false, 1e3, false, "", "speeds are limited to 1e3 m/s", ""};  // m/s
inline constexpr config::Range kPathSpeedRange{0.0, true, 1e3, false, "", "speeds are limited to 1e3 m/s", ""};  // m/s
inline constexpr config::Range kAccelerationRange{-1e3, false, 1e3, false, "",
                                                  "accelerations are limited to 1e3 m/s^2", ""};  // m/s²

inline constexpr double kMaxPhysicsSteps = 1e8;         // duration / dt
inline constexpr std::size_t kMaxNameBytes = 100;       // scene and obstacle names
// Obstacles in one scene: up to here load and step times grow about linearly
// (bench/scale_bench: 10,000 take about 13x the load and 13–15x the step time of 1,000).
inline constexpr std::size_t kMaxObstacles = 10000;
// The dynamic plant's chassis collision margin (m), inside the box's extents: edges and corners are rounded
// by it, so a corner contact comes at most (√2 − 1)·2 mm ≈ 0.8 mm late in plan. Bullet's
// GJK then resolves resting contact on the cores (a 0.1 mm margin made every step of a
// robot pushed by an obstacle run EPA). The body must be larger than twice the rounding.
inline constexpr double kChassisMargin = 2e-3;
// (A scene file's size and nesting: config::kMaxDocumentBytes, kMaxDocumentDepth.)

}  // namespace testbed::scene
