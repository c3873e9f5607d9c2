// The drawing context and the label placer.

#include "canvas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::render {

Canvas::Canvas(cairo_t* cr, const PictureFrame& frame) : cr_(cr), frame_(frame) {
  cells_x_ = static_cast<int>(std::ceil(frame.width_px / kCellPx));
  cells_y_ = static_cast<int>(std::ceil(frame.height_px / kCellPx));
  occupied_.assign(static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_), 0);
}

void Canvas::set_colour(const Rgb& colour, double alpha) {
  if (alpha >= 1.0)
    cairo_set_source_rgb(cr_, colour.red(), colour.green(), colour.blue());
  else
    cairo_set_source_rgba(cr_, colour.red(), colour.green(), colour.blue(), alpha);
}

void Canvas::circle(const Vec2& centre_px, double radius_px) {
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, centre_px.x(), centre_px.y(), radius_px, 0.0, 2.0 * runtime::kPi);
  cairo_close_path(cr_);
}

void Canvas::add_text(std::string raw, const Vec2& baseline_px, const TextStyle& style) {
  std::string text = printable_utf8(raw);
  const TextExtent extent = measure(text, style);
  placed_.push_back(rect_of(baseline_px, extent));
  texts_.push_back({std::move(text), baseline_px.x(), baseline_px.y(), style});
}

void Canvas::add_label_around(std::string raw, const Vec2& anchor_px, double clearance_px,
                              const TextStyle& style) {
  std::string text = printable_utf8(raw);
  const TextExtent e = measure(text, style);
  const double d = clearance_px * std::sqrt(0.5) + 1.0;  // Diagonal clearance.
  const double c = clearance_px + 2.0;
  const double ax = anchor_px.x(), ay = anchor_px.y();
  const double middle = ay + (e.ascent_px - e.descent_px) / 2.0;
  PendingLabel label{std::move(text), style, {}};
  label.candidates = {
      {ax + d, ay - d - e.descent_px},                        // north-east
      {ax + c, middle},                                       // east
      {ax + d, ay + d + e.ascent_px},                         // south-east
      {ax - e.width_px / 2.0, ay - c - e.descent_px},         // north
      {ax - d - e.width_px, ay - d - e.descent_px},           // north-west
      {ax - c - e.width_px, middle},                          // west
      {ax - d - e.width_px, ay + d + e.ascent_px},            // south-west
      {ax - e.width_px / 2.0, ay + c + e.ascent_px},          // south
  };
  pending_.push_back(std::move(label));
}

void Canvas::add_label_centred(std::string raw, const Vec2& centre_px, const TextStyle& style) {
  std::string text = printable_utf8(raw);
  const TextExtent e = measure(text, style);
  const double x = centre_px.x() - e.width_px / 2.0;
  const double y = centre_px.y() + (e.ascent_px - e.descent_px) / 2.0;
  const double step = 1.2 * (e.ascent_px + e.descent_px);
  PendingLabel label{std::move(text), style, {}};
  label.candidates = {{x, y}, {x, y - step}, {x, y + step}, {x, y - 2.0 * step}, {x, y + 2.0 * step}};
  pending_.push_back(std::move(label));
}

void Canvas::mark_cell(double x_px, double y_px) {
  const int cx = static_cast<int>(std::floor(x_px / kCellPx));
  const int cy = static_cast<int>(std::floor(y_px / kCellPx));
  if (cx < 0 || cy < 0 || cx >= cells_x_ || cy >= cells_y_) return;
  occupied_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells_x_) + static_cast<std::size_t>(cx)] = 1;
}

void Canvas::mark_segment(const Vec2& a_px, const Vec2& b_px) {
  const double length = (b_px - a_px).norm();
  if (!std::isfinite(length)) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (kCellPx / 2.0))));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a_px + (b_px - a_px) * (static_cast<double>(i) / steps);
    mark_cell(p.x(), p.y());
  }
}

void Canvas::mark_disc(const Vec2& centre_px, double radius_px) {
  const double reach = radius_px + kCellPx / 2.0;
  for (double y = centre_px.y() - radius_px; y <= centre_px.y() + radius_px + 1e-9; y += kCellPx / 2.0)
    for (double x = centre_px.x() - radius_px; x <= centre_px.x() + radius_px + 1e-9; x += kCellPx / 2.0)
      if ((Vec2(x, y) - centre_px).norm() <= reach) mark_cell(x, y);
  mark_cell(centre_px.x(), centre_px.y());
}

Canvas::Rect Canvas::rect_of(const Vec2& baseline, const TextExtent& extent) const {
  return {baseline.x(), baseline.y() - extent.ascent_px, baseline.x() + extent.width_px,
          baseline.y() + extent.descent_px};
}

double Canvas::cost(const Rect& r) const {
  // Leaving the map is worst, covering another label next, each trail cell a little.
  double total = 0.0;
  if (r.x0 < frame_.map_left_px || r.y0 < frame_.map_top_px || r.x1 > frame_.map_left_px + frame_.map_width_px ||
      r.y1 > frame_.map_top_px + frame_.map_height_px)
    total += 1e6;
  constexpr double kPadPx = 2.0;
  for (const Rect& other : placed_)
    if (r.x0 - kPadPx < other.x1 && other.x0 < r.x1 + kPadPx && r.y0 - kPadPx < other.y1 && other.y0 < r.y1 + kPadPx)
      total += 1e4;
  const int cx0 = std::max(0, static_cast<int>(std::floor(r.x0 / kCellPx)));
  const int cy0 = std::max(0, static_cast<int>(std::floor(r.y0 / kCellPx)));
  const int cx1 = std::min(cells_x_ - 1, static_cast<int>(std::floor(r.x1 / kCellPx)));
  const int cy1 = std::min(cells_y_ - 1, static_cast<int>(std::floor(r.y1 / kCellPx)));
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      total +=
          occupied_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells_x_) + static_cast<std::size_t>(cx)];
  return total;
}

void Canvas::place_labels() {
  for (PendingLabel& label : pending_) {
    const TextExtent extent = measure(label.text, label.style);
    std::size_t best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < label.candidates.size(); ++i) {
      const double c = cost(rect_of(label.candidates[i], extent));
      if (c < best_cost) {  // Ties keep the earlier, preferred position.
        best_cost = c;
        best = i;
      }
    }
    const Vec2 at = label.candidates[best];
    placed_.push_back(rect_of(at, extent));
    texts_.push_back({std::move(label.text), at.x(), at.y(), label.style});
  }
  pending_.clear();
}

}  // namespace cohort::render
