// Robots' trails in their palette colours, hollow start marks, filled end marks with
// the heading as a tick, a cross on robots that were lost.

#include "cohort/render/picture_colours.hpp"
#include "cohort/render/robot_palette.hpp"
#include "draw.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::render {
namespace {

using namespace colours;

double mark_radius_px(const Canvas& canvas, const RobotTrack& track) {
  return std::max(5.0, canvas.px_length(track.radius_m));
}

// Samples with a non-finite position (a world that went wrong) are left out.
bool drawable(const TrailSample& s) { return runtime::is_finite(s.position_m) && std::isfinite(s.heading_rad); }

const TrailSample* first_drawable(const RobotTrack& track) {
  for (const TrailSample& s : track.trail)
    if (drawable(s)) return &s;
  return nullptr;
}

const TrailSample* last_drawable(const RobotTrack& track) {
  for (auto it = track.trail.rbegin(); it != track.trail.rend(); ++it)
    if (drawable(*it)) return &*it;
  return nullptr;
}

void stroke_trail(Canvas& canvas, const RobotTrack& track, const Rgb& colour, double width_px) {
  const TrailSample* first = first_drawable(track);
  const TrailSample* last_sample = last_drawable(track);
  if (!first || first == last_sample) return;
  cairo_t* cr = canvas.cr();
  cairo_new_path(cr);
  Vec2 last = canvas.px(first->position_m);
  canvas.move_to(last);
  for (const TrailSample* s = first + 1; s <= last_sample; ++s) {
    if (!drawable(*s)) continue;
    const Vec2 p = canvas.px(s->position_m);
    // Samples closer than half a pixel add nothing to the line but size.
    if ((p - last).squaredNorm() < 0.25 && s != last_sample) continue;
    canvas.line_to(p);
    canvas.mark_segment(last, p);
    last = p;
  }
  canvas.set_colour(colour);
  cairo_set_line_width(cr, width_px);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_stroke(cr);
}

void start_mark(Canvas& canvas, const RobotTrack& track, const Rgb& colour) {
  const TrailSample* start = first_drawable(track);
  if (!start) return;
  const Vec2 c = canvas.px(start->position_m);
  const double r = mark_radius_px(canvas, track);
  canvas.circle(c, r);
  canvas.set_colour(kWhite);
  cairo_fill_preserve(canvas.cr());
  canvas.set_colour(colour);
  cairo_set_line_width(canvas.cr(), 2.0);
  cairo_stroke(canvas.cr());
  canvas.mark_disc(c, r);
}

void end_mark(Canvas& canvas, const RobotTrack& track, const Rgb& colour) {
  const TrailSample* last = last_drawable(track);
  if (!last) return;
  const TrailSample& end = *last;
  cairo_t* cr = canvas.cr();
  const Vec2 c = canvas.px(end.position_m);
  const double r = mark_radius_px(canvas, track);
  canvas.circle(c, r);
  canvas.set_colour(colour);
  cairo_fill_preserve(cr);
  canvas.set_colour(kMarkOutline);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  // The heading, world y up: the image's y runs the other way.
  const Vec2 heading(std::cos(end.heading_rad), -std::sin(end.heading_rad));
  const double reach = r + std::max(6.0, 0.8 * r);
  cairo_new_path(cr);
  canvas.move_to(c);
  canvas.line_to(c + heading * reach);
  cairo_set_line_width(cr, 2.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
  if (!track.alive) {
    const double x = 1.3 * r;
    cairo_new_path(cr);
    cairo_move_to(cr, c.x() - x, c.y() - x);
    cairo_line_to(cr, c.x() + x, c.y() + x);
    cairo_move_to(cr, c.x() - x, c.y() + x);
    cairo_line_to(cr, c.x() + x, c.y() - x);
    cairo_set_line_width(cr, 2.5);
    cairo_stroke(cr);
  }
  canvas.mark_disc(c, reach);
}

}  // namespace

void draw_trails(Canvas& canvas, const RunRecord& record, const RenderOptions& options) {
  const std::vector<RobotTrack>& robots = record.robots();
  for (std::size_t i = 0; i < robots.size(); ++i)
    stroke_trail(canvas, robots[i], robot_colour(i), options.trail_width_px);
  for (std::size_t i = 0; i < robots.size(); ++i)
    start_mark(canvas, robots[i], robot_colour(i));
  for (std::size_t i = 0; i < robots.size(); ++i)
    end_mark(canvas, robots[i], robot_colour(i));
}

}  // namespace cohort::render
