#pragma once
// A cairo context with the picture's frame: world-to-pixel mapping, colours, the
// texts placed so far, and the labels still to be placed. Labels are placed after
// everything else is drawn, at the candidate position that overlaps the fewest other
// labels and trail pixels, and painted (PNG) or written as SVG text last.

#include "cohort/render/picture_frame.hpp"
#include "cohort/render/rgb.hpp"
#include "text.hpp"

#include <cairo/cairo.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::render {

class Canvas {
 public:
  Canvas(cairo_t* cr, const PictureFrame& frame);

  cairo_t* cr() const { return cr_; }
  const PictureFrame& frame() const { return frame_; }
  Vec2 px(const Vec2& world_m) const { return frame_.to_pixel(world_m); }
  double px_length(double length_m) const { return length_m * frame_.scale_px_per_m; }

  void set_colour(const Rgb& colour, double alpha = 1.0);
  void move_to(const Vec2& p_px) { cairo_move_to(cr_, p_px.x(), p_px.y()); }
  void line_to(const Vec2& p_px) { cairo_line_to(cr_, p_px.x(), p_px.y()); }
  void circle(const Vec2& centre_px, double radius_px);

  /// A text at a fixed place (the left end of its baseline). Every text added is made
  /// printable first (`printable_utf8`).
  void add_text(std::string text, const Vec2& baseline_px, const TextStyle& style);
  /// A label to be placed next to `anchor_px`, at least `clearance_px` from it.
  void add_label_around(std::string text, const Vec2& anchor_px, double clearance_px, const TextStyle& style);
  /// A label to be placed centred on `centre_px` (or just above or below it).
  void add_label_centred(std::string text, const Vec2& centre_px, const TextStyle& style);
  TextExtent measure(std::string_view text, const TextStyle& style) const { return measure_text(cr_, text, style); }

  /// Marks the pixels along a segment as covered by a trail (labels avoid them).
  void mark_segment(const Vec2& a_px, const Vec2& b_px);
  /// Marks a disc (a robot's mark, an obstacle, an object): labels avoid it too.
  void mark_disc(const Vec2& centre_px, double radius_px);

  /// Places every pending label (in the order they were added).
  void place_labels();
  /// Every text placed, in drawing order.
  const std::vector<TextItem>& texts() const { return texts_; }

 private:
  struct Rect {
    double x0, y0, x1, y1;
  };
  struct PendingLabel {
    std::string text;
    TextStyle style;
    std::vector<Vec2> candidates;  // Baseline starts, best first.
  };
  Rect rect_of(const Vec2& baseline, const TextExtent& extent) const;
  double cost(const Rect& rect) const;
  void mark_cell(double x_px, double y_px);

  cairo_t* cr_;
  PictureFrame frame_;
  std::vector<TextItem> texts_;
  std::vector<PendingLabel> pending_;
  std::vector<Rect> placed_;
  // Which cells of a coarse grid over the image a trail or robot mark passes through.
  static constexpr double kCellPx = 6.0;
  int cells_x_ = 0;
  int cells_y_ = 0;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace cohort::render
