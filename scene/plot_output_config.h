// What `run` and `compare` draw into plots/ (the scene's `output.plots`): whether, at
// which size, with which font size, in which formats. `plots: false` / `true` stands for
// `{enabled: false}` / `{enabled: true}`.
#pragma once

#include <vector>

#include "config/config_issue.h"
#include "config/enum_names.h"
#include "config/schema_fwd.h"

namespace testbed::scene {

enum class PlotFormat { kPng, kSvg, kPdf };
inline constexpr config::EnumNames<PlotFormat, 3> kPlotFormatNames{
    "plot format", {{{PlotFormat::kPng, "png"}, {PlotFormat::kSvg, "svg"}, {PlotFormat::kPdf, "pdf"}}}};
constexpr const auto& NamesOf(config::Tag<PlotFormat>) { return kPlotFormatNames; }

struct PlotOutputConfig {
  bool enabled = true;   // draw plots/ at all
  int width = 1000;      // pixels (PDF: the same at 100 pixels per inch)
  int height = 800;      // pixels; the route figure fits its height to the map's aspect
  double font_size = 10; // points
  std::vector<PlotFormat> formats = {PlotFormat::kPng, PlotFormat::kSvg, PlotFormat::kPdf};
};

const config::MapSchema<PlotOutputConfig>& SchemaOf(config::Tag<PlotOutputConfig>);

// Declared bounds, and at least one format, none twice. Keys relative to output.plots.
config::MaybeIssue ValidatePlotOutput(const PlotOutputConfig& config);

}  // namespace testbed::scene
