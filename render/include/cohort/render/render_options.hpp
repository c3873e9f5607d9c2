#pragma once
/// How a run's picture is drawn: its size, margins, line widths and what it shows.

#include <cstddef>
#include <string>

namespace cohort::render {

/// Picture options; the defaults draw a 1200 px wide picture.
struct RenderOptions {
  int width_px = 1200;             ///< Image width, px.
  /// Image height, px; 0 takes it from the view's aspect (the map between a quarter of
  /// and twice the width tall, plus the title and legend bands).
  int height_px = 0;
  /// White space around the mission area, as a fraction of its larger side, each side.
  double margin_fraction = 0.04;
  double trail_width_px = 2.5;     ///< Width of the robots' trails, px.
  /// Label size, px; 0 picks width_px / 90 clamped to [9, 28] (13.3 px at 1200 px).
  double font_size_px = 0.0;
  /// The title; empty: the mission name and the overlay's scenario (else the overlay's
  /// file name).
  std::string title;
  bool show_labels = true;         ///< Names of control measures.
  /// At most this many robots are named in the legend; the rest are counted as
  /// "+ N more".
  std::size_t legend_max_robots = 40;
};

/// Checks `options`; on failure fills `error` with "render.<param> = <value>: must be
/// ..." and returns false.
bool validate(const RenderOptions& options, std::string* error);

}  // namespace cohort::render
