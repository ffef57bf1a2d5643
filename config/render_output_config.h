// How a run is rendered (`output.render` of a scene): image size, frame rate, which frames
// are kept, video, camera, overlay. Plain configuration read by the scene loader and by
// render/, which is why it sits below both; ValidateRenderOutput is its one set of rules.
// Units, bounds and meanings of the fields: the schema (config/render_output_config.cpp),
// printed by `testbed schema` and in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "config/config_issue.h"
#include "config/enum_names.h"
#include "config/schema_fwd.h"

namespace testbed::config {

// Which rendered frames are kept as PNG files.
enum class FrameOutput { kNone, kAll, kEvery, kLast };
inline constexpr EnumNames<FrameOutput, 4> kFrameOutputNames{
    "frames choice",
    {{{FrameOutput::kNone, "none"}, {FrameOutput::kAll, "all"}, {FrameOutput::kEvery, "every"},
      {FrameOutput::kLast, "last"}}}};
constexpr const auto& NamesOf(Tag<FrameOutput>) { return kFrameOutputNames; }
inline std::string_view ToString(FrameOutput f) { return kFrameOutputNames.Name(f); }

// Camera of the rendered frames.
enum class CameraMode { kTopDown, kChase, kPerspective };
inline constexpr EnumNames<CameraMode, 3> kCameraModeNames{
    "camera",
    {{{CameraMode::kTopDown, "top_down"}, {CameraMode::kChase, "chase"},
      {CameraMode::kPerspective, "perspective"}}}};
constexpr const auto& NamesOf(Tag<CameraMode>) { return kCameraModeNames; }
inline std::string_view ToString(CameraMode c) { return kCameraModeNames.Name(c); }

// Frames at t = k / fps, k = 0 … ⌊simulated time · fps⌋.
struct RenderOutputConfig {
  bool enabled = false;
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  FrameOutput frames = FrameOutput::kLast;
  int every = 10;
  bool video = true;
  CameraMode camera = CameraMode::kTopDown;
  bool overlay = true;
  bool names = false;
  std::optional<Eigen::Vector3d> eye, target;
  std::optional<Eigen::Vector4d> region;  // [x_min, x_max, y_min, y_max] (m); none: the run's
};

const MapSchema<RenderOutputConfig>& SchemaOf(Tag<RenderOutputConfig>);

// Bounds of every field, even width and height (H.264 with yuv420p), eye and target
// together and apart. Keys relative to output.render.
MaybeIssue ValidateRenderOutput(const RenderOutputConfig& config);

// The declared bounds of width and height alone (pixels), for a renderer of any size.
MaybeIssue ValidateImageSize(int width, int height);

}  // namespace testbed::config
