#pragma once
// Text in a picture: its style, measuring it with cairo's toy font API, and painting
// it (PNG) -- the SVG writer emits the same items as <text> elements instead.

#include "cohort/runtime/geometry.hpp"
#include "cohort/render/rgb.hpp"

#include <cairo/cairo.h>

#include <string>
#include <string_view>

namespace cohort::render {

using runtime::Vec2;

/// The font family every text is set in (and the SVG names).
inline constexpr const char* kFontFamily = "sans-serif";

struct TextStyle {
  double size_px = 13.0;
  Rgb colour{0, 0, 0};
  bool bold = false;
  bool halo = false;  ///< A white outline under the glyphs, so text stays legible over lines.
};

/// One text, placed: `x_px`, `y_px` is the left end of its baseline.
struct TextItem {
  std::string text;
  double x_px = 0.0;
  double y_px = 0.0;
  TextStyle style;
};

/// The size of a text set in a style, px.
struct TextExtent {
  double width_px = 0.0;    ///< Advance from the start to the end of the baseline.
  double ascent_px = 0.0;   ///< Above the baseline (the font's, not the glyphs').
  double descent_px = 0.0;  ///< Below the baseline.
};

/// Sets the font options every picture context uses (no hinted metrics, so text
/// measures the same on image and SVG surfaces).
void prepare_context(cairo_t* cr);

/// The size of `printable_utf8(text)` in `style`.
TextExtent measure_text(cairo_t* cr, std::string_view text, const TextStyle& style);

/// Paints `item` with cairo (the halo first when asked for).
void paint_text(cairo_t* cr, const TextItem& item);

/// `text` with every byte that is not part of valid UTF-8, and every control
/// character, replaced by '?': cairo refuses invalid UTF-8 and XML control characters.
std::string printable_utf8(std::string_view text);

/// The halo's width, px, for text of `size_px`.
double halo_width_px(double size_px);

}  // namespace cohort::render
