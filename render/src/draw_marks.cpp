// The run's marks (the operator's actions) on the trails: a numbered diamond where
// each happened, and its time and words beside it; marks of the same time and place
// (actions given together) share one diamond, their words joined by "; ".

#include "draw.hpp"
#include "font_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace cohort::render {
namespace {

constexpr Rgb kMark{200, 60, 0};
constexpr Rgb kWhite{255, 255, 255};

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f s", t);
  return buf;
}

}  // namespace

void draw_marks(Canvas& canvas, const RunRecord& record, const RenderOptions& options) {
  const double font_px = picture_font_px(options);
  const double half = std::max(6.0, 0.75 * font_px);  // the diamond's half diagonal
  const TextStyle number{0.9 * font_px, kWhite, true, false};
  const TextStyle label{font_px, kMark, false, true};
  cairo_t* cr = canvas.cr();
  const auto& marks = record.marks();
  int n = 0;
  for (std::size_t i = 0; i < marks.size();) {
    const RunMark& m = marks[i];
    std::string text = m.text;
    for (++i; i < marks.size() && marks[i].time_s == m.time_s && marks[i].position_m == m.position_m; ++i)
      text += "; " + marks[i].text;
    ++n;
    const Vec2 c = canvas.px(m.position_m);
    cairo_new_path(cr);
    canvas.move_to(c + Vec2(0, -half));
    canvas.line_to(c + Vec2(half, 0));
    canvas.line_to(c + Vec2(0, half));
    canvas.line_to(c + Vec2(-half, 0));
    cairo_close_path(cr);
    canvas.set_colour(kMark);
    cairo_fill_preserve(cr);
    canvas.set_colour(kWhite);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    const std::string digits = std::to_string(n);
    const TextExtent e = canvas.measure(digits, number);
    canvas.add_text(digits, {c.x() - e.width_px / 2.0, c.y() + (e.ascent_px - e.descent_px) / 2.0}, number);
    canvas.mark_disc(c, half);
    canvas.add_label_around(std::to_string(n) + ": " + seconds(m.time_s) + "  " + text, c, half + 1.0, label);
  }
}

}  // namespace cohort::render
