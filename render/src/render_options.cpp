// Validation of the picture options.

#include "cohort/render/render_options.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

namespace cohort::render {
namespace {

template <typename T>
bool fail(std::string* error, std::string_view name, T value, std::string_view why) {
  if (error) {
    std::ostringstream s;
    s << "render." << name << " = " << value << ": " << why;
    *error = s.str();
  }
  return false;
}

}  // namespace

bool validate(const RenderOptions& options, std::string* error) {
  // Cairo's image surfaces stop at 32767 px; half that is already a 1 GB image.
  constexpr int kMinSidePx = 200;
  constexpr int kMaxSidePx = 16384;
  if (options.width_px < kMinSidePx || options.width_px > kMaxSidePx)
    return fail(error, "width_px", options.width_px, "must be in [200, 16384]");
  if (options.height_px != 0 && (options.height_px < kMinSidePx || options.height_px > kMaxSidePx))
    return fail(error, "height_px", options.height_px, "must be 0 (from the aspect) or in [200, 16384]");
  if (!(options.margin_fraction >= 0.0 && options.margin_fraction <= 0.4))
    return fail(error, "margin_fraction", options.margin_fraction, "must be in [0, 0.4]");
  if (!(options.trail_width_px >= 0.5 && options.trail_width_px <= 20.0))
    return fail(error, "trail_width_px", options.trail_width_px, "must be in [0.5, 20]");
  if (options.font_size_px != 0.0 && !(options.font_size_px >= 4.0 && options.font_size_px <= 100.0))
    return fail(error, "font_size_px", options.font_size_px, "must be 0 (automatic) or in [4, 100]");
  if (options.legend_max_robots > 1000)
    return fail(error, "legend_max_robots", options.legend_max_robots, "must be at most 1000");
  return true;
}

}  // namespace cohort::render
