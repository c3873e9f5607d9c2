// The picture as an SVG file: cairo draws the shapes, the texts are SVG <text>.

#include <cairo/cairo-svg.h>
#include <cairo/cairo.h>

#include "cohort/render/picture_frame.hpp"
#include "cohort/render/render.hpp"
#include "file_output.hpp"
#include "picture.hpp"
#include "svg_text.hpp"

namespace cohort::render {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

bool render_svg(const RunRecord& record, const RenderOptions& options, const std::string& path,
                std::string* error) {
  PictureFrame frame;
  if (!frame_picture(record, options, &frame, error)) return false;

  std::string document;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(append_to_string, &document, frame.width_px, frame.height_px);
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(surface);
  std::vector<TextItem> texts;
  const bool drawn = draw_picture(cr, record, options, frame, false, &texts, error);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (!drawn) return false;
  if (status != CAIRO_STATUS_SUCCESS) {
    if (error) *error = std::string("render_svg: cairo failed: ") + cairo_status_to_string(status);
    return false;
  }
  if (!insert_before_svg_end(&document, svg_text_elements(texts))) {
    if (error) *error = "render_svg: cairo's SVG output has no closing </svg>";
    return false;
  }

  OutputFile file("render_svg", path);
  file.write(document.data(), document.size());
  file.close();
  if (!file.error().empty()) {
    if (error) *error = file.error();
    return false;
  }
  return true;
}

}  // namespace cohort::render
