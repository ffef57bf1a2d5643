#include "scene/plot_output_config.h"

#include <algorithm>

#include "config/schema.h"
#include "config/view_region_config.h"

namespace testbed::scene {

using config::MapSchema;
using config::MaybeIssue;
using config::Range;
using config::Tag;

const MapSchema<PlotOutputConfig>& SchemaOf(Tag<PlotOutputConfig>) {
  using P = PlotOutputConfig;
  constexpr Range kPixels{200, false, 8000, false};
  static const MapSchema<P> schema = MapSchema<P>()
      .Field("enabled", &P::enabled, {.doc = "draw `plots/` (`--no-plots` turns it off; `check` never draws)"})
      .Field("width", &P::width, {.unit = "pixels", .range = kPixels, .doc = "every figure's width"})
      .Field("height", &P::height,
             {.unit = "pixels", .range = kPixels,
              .doc = "the time figures' height (the route's follows the map's aspect ratio)"})
      .Field("font_size", &P::font_size, {.unit = "pt", .range = {4, false, 72, false}})
      .Field("formats", &P::formats,
             {.doc = "at least one, none twice; PDF pages are width/100 × height/100 inches",
              .items = "plot formats"})
      .Field("unwrap_heading", &P::unwrap_heading,
             {.doc = "θ in the `state` figure as simulated (continuous across ±π) instead of wrapped to (−π, π]",
              .omit_default = true})
      .Field("region", &P::region,
             {.unit = "m",
              .doc = "the area the `route` figure shows (default: the robot's path, start and goal, and every "
                     "obstacle until the robot first reaches the goal, plus 10% all round); each side 1 mm to 1e5 m",
              .shape = "[x_min, x_max, y_min, y_max]"});
  return schema;
}

MaybeIssue ValidatePlotOutput(const PlotOutputConfig& p) {
  if (MaybeIssue issue = SchemaOf(Tag<PlotOutputConfig>{}).Check(p)) return issue;
  if (MaybeIssue issue = config::ValidateRegion(p.region, "region")) return issue;
  if (p.formats.empty()) return config::Issue("formats", "name at least one plot format (png, svg, pdf)");
  for (size_t i = 0; i < p.formats.size(); ++i) {
    if (std::find(p.formats.begin(), p.formats.begin() + static_cast<long>(i), p.formats[i]) !=
        p.formats.begin() + static_cast<long>(i)) {
      return config::Issue(config::IndexKey("formats", i),
                           "format '" + std::string(kPlotFormatNames.Name(p.formats[i])) + "' is named twice");
    }
  }
  return std::nullopt;
}

}  // namespace testbed::scene
