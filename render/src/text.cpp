// Text measured and painted with cairo's toy font API.

#include "text.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

namespace cohort::render {
namespace {

void select_font(cairo_t* cr, const TextStyle& style) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, style.size_px);
}

}  // namespace

void prepare_context(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

TextExtent measure_text(cairo_t* cr, std::string_view text, const TextStyle& style) {
  select_font(cr, style);
  // Cairo wants a terminated string, and stops working on invalid UTF-8.
  const std::string owned = printable_utf8(text);
  cairo_text_extents_t glyphs;
  cairo_text_extents(cr, owned.c_str(), &glyphs);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  return {glyphs.x_advance, font.ascent, font.descent};
}

std::string printable_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (lead < 0x80) {
      length = 1;
      code = lead;
    } else if (lead >= 0xc2 && lead <= 0xdf) {
      length = 2;
      code = lead & 0x1fu;
    } else if (lead >= 0xe0 && lead <= 0xef) {
      length = 3;
      code = lead & 0x0fu;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      length = 4;
      code = lead & 0x07u;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xc0u) != 0x80u) valid = false;
      code = (code << 6) | (next & 0x3fu);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
    if (valid && ((length == 3 && code < 0x800) || (length == 4 && (code < 0x10000 || code > 0x10ffff)) ||
                  (code >= 0xd800 && code <= 0xdfff)))
      valid = false;
    if (valid && (code < 0x20 || code == 0x7f)) valid = false;
    if (valid) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  return out;
}

double halo_width_px(double size_px) { return std::max(2.0, size_px * 0.28); }

void paint_text(cairo_t* cr, const TextItem& item) {
  select_font(cr, item.style);
  cairo_new_path(cr);
  cairo_move_to(cr, item.x_px, item.y_px);
  cairo_text_path(cr, item.text.c_str());
  if (item.style.halo) {
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(cr, halo_width_px(item.style.size_px));
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
  }
  cairo_set_source_rgb(cr, item.style.colour.red(), item.style.colour.green(), item.style.colour.blue());
  cairo_fill(cr);
}

}  // namespace cohort::render
