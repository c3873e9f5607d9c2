// The picture's layout: title band, map, legend band; the world-to-pixel mapping.

#include "cohort/render/picture_frame.hpp"

#include "cohort/render/render_options.hpp"
#include "cohort/render/run_record.hpp"
#include "extent.hpp"
#include "font_size.hpp"
#include "legend.hpp"
#include "text.hpp"

#include <cairo/cairo.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cohort::render {

bool frame_picture(const RunRecord& record, const RenderOptions& options, PictureFrame* frame,
                   std::string* error) {
  if (!validate(options, error)) return false;
  PictureFrame f;
  f.width_px = options.width_px;
  f.font_size_px = picture_font_px(options);
  f.title_band_px = std::round(title_band_height_px(f.font_size_px));

  // Text is measured on a scratch surface with the same font options as the picture's.
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  prepare_context(cr);
  const LegendLayout legend = layout_legend(cr, record, options, f.font_size_px, f.width_px);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_destroy(scratch);
  if (status != CAIRO_STATUS_SUCCESS) {
    if (error)
      *error = std::string("render: cairo failed while laying out the legend: ") + cairo_status_to_string(status);
    return false;
  }

  WorldBox box = picture_extent(record);
  const Vec2 size = box.max_m - box.min_m;
  const double margin_m = options.margin_fraction * std::max(size.x(), size.y());
  box.min_m -= Vec2(margin_m, margin_m);
  box.max_m += Vec2(margin_m, margin_m);
  const Vec2 view = box.max_m - box.min_m;

  f.map_left_px = 0.0;
  f.map_top_px = f.title_band_px;
  f.map_width_px = f.width_px;
  if (options.height_px == 0) {
    const double width = f.map_width_px;
    f.map_height_px = std::round(std::clamp(width * view.y() / view.x(), width / 4.0, 2.0 * width));
    f.height_px = static_cast<int>(f.title_band_px + f.map_height_px + legend.band_height_px);
  } else {
    f.height_px = options.height_px;
    f.map_height_px = f.height_px - f.title_band_px - legend.band_height_px;
    constexpr double kMinMapPx = 50.0;
    if (f.map_height_px < kMinMapPx) {
      if (error) {
        std::ostringstream s;
        s << "render.height_px = " << options.height_px << ": must be at least "
          << f.title_band_px + legend.band_height_px + kMinMapPx
          << " here (the title and legend take " << f.title_band_px + legend.band_height_px << " px)";
        *error = s.str();
      }
      return false;
    }
  }
  f.legend_top_px = f.map_top_px + f.map_height_px;

  // One scale for both axes; the view is centred where the map's aspect differs.
  f.scale_px_per_m = std::min(f.map_width_px / view.x(), f.map_height_px / view.y());
  const Vec2 centre = (box.min_m + box.max_m) / 2.0;
  f.view_min_m = centre - Vec2(f.map_width_px, f.map_height_px) / (2.0 * f.scale_px_per_m);
  *frame = f;
  return true;
}

}  // namespace cohort::render
