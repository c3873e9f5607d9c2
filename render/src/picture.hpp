#pragma once
// Draws a whole picture onto any cairo surface: the one drawing path behind both
// render_png and render_svg.

#include "cohort/render/picture_frame.hpp"
#include "cohort/render/render_options.hpp"
#include "cohort/render/run_record.hpp"
#include "text.hpp"

#include <cairo/cairo.h>

#include <string>
#include <vector>

namespace cohort::render {

/// Draws `record` on `cr` (a surface of frame.width_px x frame.height_px). Texts are
/// painted with cairo when `paint_texts`, and always returned in `texts` (for the SVG
/// writer, which emits them as <text>). False with `error` set on a cairo failure.
bool draw_picture(cairo_t* cr, const RunRecord& record, const RenderOptions& options, const PictureFrame& frame,
                  bool paint_texts, std::vector<TextItem>* texts, std::string* error);

}  // namespace cohort::render
