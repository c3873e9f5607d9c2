// The title band above the map and the scale-bar-and-legend band below it.

#include "cohort/render/scale_bar.hpp"
#include "cohort/support/format_number.hpp"
#include "draw.hpp"
#include "font_size.hpp"
#include "legend.hpp"

#include <cmath>
#include <cstdio>

namespace cohort::render {
namespace {

constexpr Rgb kText{20, 20, 20};
constexpr Rgb kQuiet{90, 90, 90};
constexpr Rgb kRule{215, 215, 215};

std::string length_text(double length_m) {
  if (length_m >= 1000.0) return support::rounded_number(length_m / 1000.0) + " km";
  if (length_m >= 1.0) return support::rounded_number(length_m) + " m";
  if (length_m >= 0.01) return support::rounded_number(length_m * 100.0) + " cm";
  return support::rounded_number(length_m * 1000.0) + " mm";
}

std::string title_of(const RunRecord& record, const RenderOptions& options) {
  if (!options.title.empty()) return options.title;
  const std::string& mission = record.mission_name();
  const std::string scenario = record.overlay() ? record.overlay()->scenario : std::string();
  if (!mission.empty() && !scenario.empty() && mission != scenario) return mission + " \u2014 " + scenario;
  if (!mission.empty()) return mission;
  if (!scenario.empty()) return scenario;
  if (record.overlay() && !record.overlay()->file.empty()) {
    const std::string& file = record.overlay()->file;
    const std::size_t slash = file.find_last_of('/');
    return slash == std::string::npos ? file : file.substr(slash + 1);
  }
  return "Cohort run";
}

std::string subtitle_of(const RunRecord& record) {
  std::string text;
  auto add = [&text](const std::string& part) {
    if (part.empty()) return;
    if (!text.empty()) text += "  \u00b7  ";
    text += part;
  };
  if (record.overlay()) add(record.overlay()->site);
  const std::size_t n = record.robots().size();
  if (n > 0) add(std::to_string(n) + (n == 1 ? " robot" : " robots"));
  if (record.end_time_s() > 0.0) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.1f s", record.end_time_s());
    add(buffer);
  }
  return text;
}

void rule(Canvas& canvas, double y_px) {
  cairo_t* cr = canvas.cr();
  cairo_new_path(cr);
  cairo_move_to(cr, 0.0, y_px + 0.5);
  cairo_line_to(cr, canvas.frame().width_px, y_px + 0.5);
  canvas.set_colour(kRule);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void draw_title(Canvas& canvas, const RunRecord& record, const RenderOptions& options) {
  const PictureFrame& f = canvas.frame();
  const double font = f.font_size_px;
  const TextStyle title_style{title_font_px(font), kText, true, false};
  const TextStyle sub_style{font, kQuiet, false, false};
  const double baseline = f.title_band_px * 0.64;
  const std::string title = title_of(record, options);
  const std::string subtitle = subtitle_of(record);
  const double left = 1.2 * font;
  const double right = f.width_px - 1.2 * font;
  const double title_width = canvas.measure(title, title_style).width_px;
  const double sub_width = canvas.measure(subtitle, sub_style).width_px;
  canvas.add_text(title, {left, baseline}, title_style);
  // The subtitle goes to the right; it is left out rather than run into a long title.
  if (left + title_width + 2.0 * font + sub_width <= right)
    canvas.add_text(subtitle, {right - sub_width, baseline}, sub_style);
  rule(canvas, f.title_band_px - 1.0);
}

void draw_scale_bar(Canvas& canvas, const LegendLayout& legend) {
  const PictureFrame& f = canvas.frame();
  cairo_t* cr = canvas.cr();
  const double length_m = scale_bar_length_m(f.view_width_m());
  const double length_px = canvas.px_length(length_m);
  const double x0 = legend.scale_left_px;
  const double mid = f.legend_top_px + legend.padding_px + legend.row_height_px / 2.0;
  const double h = 0.45 * f.font_size_px;
  // Two halves, black and white, as on printed maps.
  cairo_new_path(cr);
  cairo_rectangle(cr, x0, mid - h / 2.0, length_px / 2.0, h);
  canvas.set_colour(kText);
  cairo_fill(cr);
  cairo_rectangle(cr, x0, mid - h / 2.0, length_px, h);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  const TextStyle style = legend_text_style(f.font_size_px);
  const TextExtent e = canvas.measure("0", style);
  canvas.add_text(length_text(length_m),
                  {x0 + length_px + 0.6 * f.font_size_px, mid + (e.ascent_px - e.descent_px) / 2.0}, style);
}

void draw_legend(Canvas& canvas, const LegendLayout& legend, const RenderOptions& options) {
  const PictureFrame& f = canvas.frame();
  cairo_t* cr = canvas.cr();
  const TextStyle style = legend_text_style(f.font_size_px);
  const TextExtent e = canvas.measure("0", style);
  for (const LegendEntry& entry : legend.entries) {
    const double mid = f.legend_top_px + entry.mid_y_px;
    double x = entry.x_px;
    if (entry.swatch) {
      const double w = legend.swatch_width_px;
      cairo_new_path(cr);
      cairo_move_to(cr, x, mid);
      cairo_line_to(cr, x + w, mid);
      canvas.set_colour(entry.colour);
      cairo_set_line_width(cr, options.trail_width_px);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
      const double r = 0.3 * f.font_size_px;
      canvas.circle({x + w - r, mid}, r);
      cairo_fill_preserve(cr);
      canvas.set_colour(kText);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      x += w + 0.5 * f.font_size_px;
    }
    canvas.add_text(entry.text, {x, mid + (e.ascent_px - e.descent_px) / 2.0}, style);
  }
}

}  // namespace

void draw_bands(Canvas& canvas, const RunRecord& record, const RenderOptions& options) {
  const PictureFrame& f = canvas.frame();
  draw_title(canvas, record, options);
  rule(canvas, f.legend_top_px);
  const LegendLayout legend = layout_legend(canvas.cr(), record, options, f.font_size_px, f.width_px);
  draw_scale_bar(canvas, legend);
  draw_legend(canvas, legend, options);
}

}  // namespace cohort::render
