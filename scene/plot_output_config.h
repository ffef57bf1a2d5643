// What `run` and `compare` draw into plots/ (the scene's `output.plots`): whether, at
// which size, with which font size, in which formats. `plots: false` / `true` stands for
// `{enabled: false}` / `{enabled: true}`.
// Units, bounds and meanings of the fields: the schema (scene/plot_output_config.cpp),
// printed by `testbed schema` and in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <optional>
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
  bool enabled = true;
  int width = 1000;
  int height = 800;
  double font_size = 10;
  std::vector<PlotFormat> formats = {PlotFormat::kPng, PlotFormat::kSvg, PlotFormat::kPdf};
  bool unwrap_heading = false;  // θ as simulated (continuous) instead of wrapped to (−π, π]
  std::optional<Eigen::Vector4d> region;  // the route's [x_min, x_max, y_min, y_max] (m); none: ViewRegion
};

const config::MapSchema<PlotOutputConfig>& SchemaOf(config::Tag<PlotOutputConfig>);

// Declared bounds, and at least one format, none twice. Keys relative to output.plots.
config::MaybeIssue ValidatePlotOutput(const PlotOutputConfig& config);

}  // namespace testbed::scene
