#include "experiment_plots.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cohort::mlab {
namespace {

constexpr double kWidth = 800.0, kHeight = 460.0;
constexpr double kLeft = 150.0, kRight = 20.0, kTop = 40.0, kBottom = 150.0;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  const double f = at - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

// A round step for about five ticks over `span`.
double tick_step(double span) {
  const double raw = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align, double angle = 0.0) {
  cairo_save(cr);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -align * e.width, 0.0);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void draw(cairo_t* cr, const Chart& chart) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  // The value range: every value, mean and interval, and 0 for bars.
  double lo = chart.kind == Chart::Kind::bars ? 0.0 : INFINITY, hi = chart.kind == Chart::Kind::bars ? 0.0 : -INFINITY;
  for (const auto& c : chart.columns) {
    for (double v : c.values) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double v : {c.mean, c.ci95_low, c.ci95_high})
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-12) hi = lo + 1.0;
  const double step = tick_step(hi - lo);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto y_of = [&](double v) { return kTop + plot_h * (1.0 - (v - lo) / (hi - lo)); };
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, chart.title, kWidth / 2, 24, 15, 0.5);
  text(cr, chart.y_label, kLeft - 50, kTop + plot_h / 2, 12, 0.5, -M_PI / 2);
  cairo_set_line_width(cr, 1.0);
  for (double v = lo; v <= hi + step * 1e-6; v += step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, kLeft, y_of(v));
    cairo_line_to(cr, kLeft + plot_w, y_of(v));
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::abs(v) < step * 1e-6 ? 0.0 : v);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, label, kLeft - 6, y_of(v) + 4, 11, 1.0);
  }
  cairo_rectangle(cr, kLeft, kTop, plot_w, plot_h);
  cairo_stroke(cr);
  const double slot = plot_w / static_cast<double>(std::max<std::size_t>(1, chart.columns.size()));
  for (std::size_t i = 0; i < chart.columns.size(); ++i) {
    const ChartColumn& c = chart.columns[i];
    const double cx = kLeft + slot * (static_cast<double>(i) + 0.5), half = std::min(30.0, slot * 0.3);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, c.label, cx + 4, kTop + plot_h + 12, 11, 1.0, -M_PI / 4);
    if (chart.kind == Chart::Kind::bars) {
      if (!std::isfinite(c.mean)) continue;
      cairo_set_source_rgb(cr, 0.36, 0.55, 0.80);
      cairo_rectangle(cr, cx - half, y_of(std::max(c.mean, 0.0)), 2 * half, std::abs(y_of(c.mean) - y_of(0.0)));
      cairo_fill(cr);
      if (std::isfinite(c.ci95_low) && std::isfinite(c.ci95_high)) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 1.5);
        cairo_move_to(cr, cx, y_of(c.ci95_low));
        cairo_line_to(cr, cx, y_of(c.ci95_high));
        for (double v : {c.ci95_low, c.ci95_high}) {
          cairo_move_to(cr, cx - half / 3, y_of(v));
          cairo_line_to(cr, cx + half / 3, y_of(v));
        }
        cairo_stroke(cr);
      }
      continue;
    }
    if (c.values.empty()) continue;
    const double q1 = quantile(c.values, 0.25), q2 = quantile(c.values, 0.5), q3 = quantile(c.values, 0.75);
    const double reach = 1.5 * (q3 - q1);
    double w_lo = q1, w_hi = q3;
    for (double v : c.values) {
      if (v >= q1 - reach) w_lo = std::min(w_lo, v);
      if (v <= q3 + reach) w_hi = std::max(w_hi, v);
    }
    cairo_set_source_rgb(cr, 0.80, 0.87, 0.95);
    cairo_rectangle(cr, cx - half, y_of(q3), 2 * half, y_of(q1) - y_of(q3));
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    cairo_move_to(cr, cx - half, y_of(q2));
    cairo_line_to(cr, cx + half, y_of(q2));
    cairo_move_to(cr, cx, y_of(q3));
    cairo_line_to(cr, cx, y_of(w_hi));
    cairo_move_to(cr, cx, y_of(q1));
    cairo_line_to(cr, cx, y_of(w_lo));
    for (double v : {w_lo, w_hi}) {
      cairo_move_to(cr, cx - half / 2, y_of(v));
      cairo_line_to(cr, cx + half / 2, y_of(v));
    }
    cairo_stroke(cr);
    for (double v : c.values)
      if (v < w_lo || v > w_hi) {
        cairo_arc(cr, cx, y_of(v), 2.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
  }
}

}  // namespace

bool draw_chart(const Chart& chart, const std::string& png, const std::string& svg, std::string* error) {
  if (!png.empty()) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(kWidth), static_cast<int>(kHeight));
    cairo_t* cr = cairo_create(s);
    draw(cr, chart);
    cairo_destroy(cr);
    const cairo_status_t written = cairo_surface_write_to_png(s, png.c_str());
    cairo_surface_destroy(s);
    if (written != CAIRO_STATUS_SUCCESS) {
      *error = "cannot write " + png;
      return false;
    }
  }
  if (!svg.empty()) {
    cairo_surface_t* s = cairo_svg_surface_create(svg.c_str(), kWidth, kHeight);
    cairo_t* cr = cairo_create(s);
    draw(cr, chart);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    const cairo_status_t status = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (status != CAIRO_STATUS_SUCCESS) {
      *error = "cannot write " + svg;
      return false;
    }
  }
  return true;
}

}  // namespace cohort::mlab
