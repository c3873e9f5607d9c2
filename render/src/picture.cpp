// The layers of a picture, in order.

#include "picture.hpp"

#include "canvas.hpp"
#include "draw.hpp"

namespace cohort::render {

bool draw_picture(cairo_t* cr, const RunRecord& record, const RenderOptions& options, const PictureFrame& frame,
                  bool paint_texts, std::vector<TextItem>* texts, std::string* error) {
  prepare_context(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);

  Canvas canvas(cr, frame);
  cairo_save(cr);
  cairo_rectangle(cr, frame.map_left_px, frame.map_top_px, frame.map_width_px, frame.map_height_px);
  cairo_clip(cr);
  draw_overlay(canvas, record, options);
  draw_world(canvas, record);
  draw_trails(canvas, record, options);
  draw_marks(canvas, record, options);
  cairo_restore(cr);

  canvas.place_labels();
  draw_bands(canvas, record, options);
  if (paint_texts)
    for (const TextItem& item : canvas.texts()) paint_text(cr, item);
  if (texts) *texts = canvas.texts();

  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    if (error) *error = std::string("render: cairo failed while drawing: ") + cairo_status_to_string(status);
    return false;
  }
  return true;
}

}  // namespace cohort::render
