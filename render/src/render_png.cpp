// The picture as a PNG file.

#include "cohort/render/picture_frame.hpp"
#include "cohort/render/render.hpp"
#include "file_output.hpp"
#include "picture.hpp"

#include <cairo/cairo.h>

namespace cohort::render {
namespace {

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  return static_cast<OutputFile*>(closure)->write(data, length) ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

bool render_png(const RunRecord& record, const RenderOptions& options, const std::string& path,
                std::string* error) {
  PictureFrame frame;
  if (!frame_picture(record, options, &frame, error)) return false;

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.width_px, frame.height_px);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    if (error)
      *error = std::string("render_png: cannot make a ") + std::to_string(frame.width_px) + " x " +
               std::to_string(frame.height_px) + " image: " + cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    return false;
  }
  cairo_t* cr = cairo_create(surface);
  const bool drawn = draw_picture(cr, record, options, frame, true, nullptr, error);
  cairo_destroy(cr);
  if (!drawn) {
    cairo_surface_destroy(surface);
    return false;
  }

  // The file is opened only once the picture exists, so a failed drawing leaves none.
  OutputFile file("render_png", path);
  if (!file.ok()) {
    if (error) *error = file.error();
    cairo_surface_destroy(surface);
    return false;
  }
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, write_to_file, &file);
  cairo_surface_destroy(surface);
  const bool closed = file.close();
  if (!file.error().empty()) {
    if (error) *error = file.error();
    return false;
  }
  if (status != CAIRO_STATUS_SUCCESS || !closed) {
    if (error) *error = "render_png: cannot encode '" + path + "': " + cairo_status_to_string(status);
    return false;
  }
  return true;
}

}  // namespace cohort::render
