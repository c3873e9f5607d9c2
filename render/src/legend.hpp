#pragma once
// The band under the map: the scale bar on the left, then one legend entry per robot
// (its colour and name), flowing in rows.

#include "cohort/render/render_options.hpp"
#include "cohort/render/rgb.hpp"
#include "cohort/render/run_record.hpp"
#include "text.hpp"

#include <cairo/cairo.h>

#include <string>
#include <vector>

namespace cohort::render {

struct LegendEntry {
  std::string text;         ///< Name, and "(lost)" / collision counts.
  Rgb colour{0, 0, 0};
  bool swatch = true;       ///< False for the "+ N more" entry.
  bool alive = true;
  double x_px = 0.0;        ///< Left end of the swatch.
  double mid_y_px = 0.0;    ///< Middle of the row, from the band's top.
};

struct LegendLayout {
  double band_height_px = 0.0;
  double padding_px = 0.0;
  double row_height_px = 0.0;
  double swatch_width_px = 0.0;
  double scale_left_px = 0.0;     ///< Where the scale bar starts.
  std::vector<LegendEntry> entries;
};

/// The style legend and scale texts are set in.
TextStyle legend_text_style(double font_px);

/// Lays out the band for a picture `width_px` wide; measures text with `cr`.
LegendLayout layout_legend(cairo_t* cr, const RunRecord& record, const RenderOptions& options, double font_px,
                           int width_px);

}  // namespace cohort::render
