// The world's walls, obstacles and objects.

#include "cohort/render/picture_colours.hpp"
#include "cohort/render/x11_colour.hpp"
#include "draw.hpp"

#include <algorithm>

namespace cohort::render {

using namespace colours;

void fill_obstacle(Canvas& canvas, const Vec2& centre_m, double radius_m) {
  // Never smaller than a visible dot, however far the view is zoomed out.
  const double r = std::max(1.5, canvas.px_length(radius_m));
  canvas.circle(canvas.px(centre_m), r);
  canvas.mark_disc(canvas.px(centre_m), r);
  canvas.set_colour(kObstacle);
  cairo_fill(canvas.cr());
}

void stroke_wall(Canvas& canvas, const std::vector<Vec2>& points_m, bool closed) {
  if (points_m.size() < 2) return;
  cairo_t* cr = canvas.cr();
  cairo_new_path(cr);
  canvas.move_to(canvas.px(points_m.front()));
  for (std::size_t i = 1; i < points_m.size(); ++i) canvas.line_to(canvas.px(points_m[i]));
  if (closed) cairo_close_path(cr);
  canvas.set_colour(kWall);
  cairo_set_line_width(cr, 3.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_stroke(cr);
}

void draw_object(Canvas& canvas, const Vec2& centre_m, double radius_m, const Rgb& colour, bool container) {
  cairo_t* cr = canvas.cr();
  const double r = std::max(3.0, canvas.px_length(radius_m));
  canvas.circle(canvas.px(centre_m), r);
  canvas.mark_disc(canvas.px(centre_m), r);
  canvas.set_colour(colour);
  cairo_fill_preserve(cr);
  canvas.set_colour(kObjectOutline);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_width(cr, container ? 2.0 : 1.0);
  cairo_stroke(cr);
}

void draw_world(Canvas& canvas, const RunRecord& record) {
  if (!record.has_world()) return;
  for (const CircleObstacle& o : record.obstacles()) fill_obstacle(canvas, o.centre_m, o.radius_m);
  std::vector<Vec2> segment(2);
  for (const WallSegment& w : record.walls()) {
    segment[0] = w.a_m;
    segment[1] = w.b_m;
    stroke_wall(canvas, segment, false);
  }
  for (const WorldObject& o : record.objects())
    draw_object(canvas, o.position_m, o.radius_m, object_colour(o.colour.view()), o.container);
}

}  // namespace cohort::render
