#include "config/render_output_config.h"

#include "config/schema.h"
#include "config/view_region_config.h"

namespace testbed::config {
namespace {

constexpr Range kPixels{16, false, 8192, false};

}  // namespace

const MapSchema<RenderOutputConfig>& SchemaOf(Tag<RenderOutputConfig>) {
  using R = RenderOutputConfig;
  static const MapSchema<R> schema = MapSchema<R>()
      .Field("enabled", &R::enabled,
             {.doc = "render at all; `testbed run --render` / `compare --render` turn it on"})
      .Field("width", &R::width, {.unit = "pixels", .range = kPixels, .doc = "even (H.264 with yuv420p)"})
      .Field("height", &R::height, {.unit = "pixels", .range = kPixels, .doc = "even (H.264 with yuv420p)"})
      .Field("fps", &R::fps,
             {.unit = "1/s", .range = {0, true, 240, false}, .doc = "frames per simulated second"})
      .Field("frames", &R::frames, {.doc = "which frames are kept as `frames/frame_NNNNNN.png`"})
      .Field("every", &R::every, {.range = kAtLeastOne, .doc = "with `frames: every`, keep every n-th frame"})
      .Field("video", &R::video, {.doc = "write `video.mp4` (H.264, yuv420p, at `fps`) through ffmpeg"})
      .Field("camera", &R::camera,
             {.doc = "orthographic from above over the whole run (the paper's view); behind and "
                     "above the robot, following it; or a fixed perspective view"})
      .Field("overlay", &R::overlay,
             {.doc = "print t, v and the applied a, ω in the top-left corner (FreeType, DejaVu "
                     "Sans Mono)"})
      .Field("names", &R::names, {.doc = "print each obstacle's name beside it"})
      .Field("eye", &R::eye,
             {.unit = "m", .doc = "camera position; with `target`, both or neither (default: from the run's extent)",
              .shape = "[x, y, z]", .when_key = "camera", .when = {"perspective"}})
      .Field("target", &R::target,
             {.unit = "m", .doc = "the point looked at; with `eye`, both or neither, `eye ≠ target`",
              .shape = "[x, y, z]", .when_key = "camera", .when = {"perspective"}})
      .Field("region", &R::region,
             {.unit = "m",
              .doc = "the area the top-down camera shows, and the perspective camera's default view over "
                     "(default: `output.plots.region`, else the same default); each side 1 mm to 1e5 m",
              .shape = "[x_min, x_max, y_min, y_max]", .when_key = "camera", .when = {"top_down", "perspective"}});
  return schema;
}

MaybeIssue ValidateImageSize(int width, int height) {
  RenderOutputConfig size;
  size.width = width;
  size.height = height;
  for (const char* key : {"width", "height"}) {
    if (MaybeIssue issue = SchemaOf(Tag<RenderOutputConfig>{}).CheckKey(key, size)) return issue;
  }
  return std::nullopt;
}

MaybeIssue ValidateRenderOutput(const RenderOutputConfig& r) {
  if (MaybeIssue issue = SchemaOf(Tag<RenderOutputConfig>{}).Check(r)) return issue;
  for (const auto& [key, value] : {std::pair{"width", r.width}, {"height", r.height}}) {
    if (value % 2 != 0) {
      return Issue(key, "must be even (H.264 with yuv420p), found " + std::to_string(value));
    }
  }
  if (MaybeIssue issue = ValidateRegion(r.region, "region")) return issue;
  if (r.eye.has_value() != r.target.has_value()) {
    return Issue(r.eye ? "eye" : "target", "eye and target go together");
  }
  if (r.eye && (*r.eye - *r.target).norm() < 1e-6) return Issue("eye", "eye must differ from target");
  return std::nullopt;
}

}  // namespace testbed::config
