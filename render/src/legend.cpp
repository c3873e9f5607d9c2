// Layout of the scale-bar-and-legend band.

#include "legend.hpp"

#include "cohort/render/robot_palette.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::render {

TextStyle legend_text_style(double font_px) { return {font_px, Rgb{20, 20, 20}, false, false}; }

namespace {

std::string entry_text(const RobotTrack& track) {
  std::string text = track.name;
  if (!track.alive) text += " (lost)";
  const std::uint64_t collisions = track.obstacle_collisions + track.robot_collisions;
  if (collisions > 0) text += ", " + std::to_string(collisions) + (collisions == 1 ? " collision" : " collisions");
  return text;
}

}  // namespace

LegendLayout layout_legend(cairo_t* cr, const RunRecord& record, const RenderOptions& options, double font_px,
                           int width_px) {
  LegendLayout layout;
  const TextStyle style = legend_text_style(font_px);
  const double width = static_cast<double>(width_px);
  layout.padding_px = 0.6 * font_px;
  layout.row_height_px = 1.8 * font_px;
  layout.swatch_width_px = 2.2 * font_px;
  layout.scale_left_px = 1.2 * font_px;

  // The scale bar is at most a fifth of the map's width long; its label ("5000 km" is
  // as wide as it gets) follows it.
  const double scale_column =
      width / 5.0 + 0.6 * font_px + measure_text(cr, "5000 km", style).width_px + 2.0 * font_px;
  const double left = layout.scale_left_px + scale_column;
  const double right = width - 1.2 * font_px;
  const double gap = 0.5 * font_px;
  const double spacing = 1.6 * font_px;

  double x = left;
  int row = 0;
  auto place = [&](LegendEntry entry) {
    const double entry_width =
        (entry.swatch ? layout.swatch_width_px + gap : 0.0) + measure_text(cr, entry.text, style).width_px;
    if (x > left && x + entry_width > right) {
      ++row;
      x = left;
    }
    entry.x_px = x;
    entry.mid_y_px = layout.padding_px + (row + 0.5) * layout.row_height_px;
    x += entry_width + spacing;
    layout.entries.push_back(std::move(entry));
  };

  const std::vector<RobotTrack>& robots = record.robots();
  const std::size_t shown = std::min(robots.size(), options.legend_max_robots);
  for (std::size_t i = 0; i < shown; ++i)
    place({entry_text(robots[i]), robot_colour(i), true, robots[i].alive, 0.0, 0.0});
  if (shown < robots.size())
    place({"+ " + std::to_string(robots.size() - shown) + " more", Rgb{20, 20, 20}, false, true, 0.0, 0.0});

  layout.band_height_px = std::round(2.0 * layout.padding_px + (row + 1) * layout.row_height_px);
  return layout;
}

}  // namespace cohort::render
