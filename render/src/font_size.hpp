#pragma once
// The sizes text is set in, from the options.

#include "cohort/render/render_options.hpp"

#include <algorithm>

namespace cohort::render {

/// The label size, px: the option, or width / 90 clamped to [9, 28].
inline double picture_font_px(const RenderOptions& options) {
  if (options.font_size_px > 0.0) return options.font_size_px;
  return std::clamp(options.width_px / 90.0, 9.0, 28.0);
}

/// The title's size, px, and the height of the band that holds it.
inline double title_font_px(double font_px) { return 1.35 * font_px; }
inline double title_band_height_px(double font_px) { return 2.6 * font_px; }

}  // namespace cohort::render
