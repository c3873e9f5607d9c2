#pragma once
/// Where a run's picture puts things: the image size, the title band, the map
/// rectangle and the world-to-pixel mapping (world north up).

#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::render {

class RunRecord;
struct RenderOptions;

using runtime::Vec2;

/// The layout of one picture, in pixels from the image's top-left corner.
struct PictureFrame {
  int width_px = 0;             ///< The whole image.
  int height_px = 0;
  double title_band_px = 0.0;   ///< Height of the band holding the title, at the top.
  double map_left_px = 0.0;     ///< The map rectangle (everything drawn in world units).
  double map_top_px = 0.0;
  double map_width_px = 0.0;
  double map_height_px = 0.0;
  double legend_top_px = 0.0;   ///< Top of the band holding the scale bar and legend.
  double scale_px_per_m = 1.0;  ///< Same in x and y.
  Vec2 view_min_m = Vec2::Zero();  ///< The world point at the map's bottom-left corner.
  double font_size_px = 13.0;   ///< Label size.

  /// The pixel a world point falls on (x right, y down; world y up).
  Vec2 to_pixel(const Vec2& world_m) const {
    return {map_left_px + (world_m.x() - view_min_m.x()) * scale_px_per_m,
            map_top_px + map_height_px - (world_m.y() - view_min_m.y()) * scale_px_per_m};
  }
  /// The world width and height the map shows, m.
  double view_width_m() const { return map_width_px / scale_px_per_m; }
  double view_height_m() const { return map_height_px / scale_px_per_m; }
};

/// Lays out the picture of `record`: the view fits the world's mission area, else the
/// overlay's MISSION-AREA (from 0,0), else the extent of everything drawn, with
/// `margin_fraction` of white around it, centred in the map rectangle.
/// Returns false with `error` set when the options are invalid or a given
/// `height_px` leaves the map less than 50 px.
bool frame_picture(const RunRecord& record, const RenderOptions& options, PictureFrame* frame,
                   std::string* error);

}  // namespace cohort::render
