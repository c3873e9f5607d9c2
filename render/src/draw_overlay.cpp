// The overlay's control measures: passage points as circles of their radius, areas
// (AA, BP, OBJ, ATK) as tinted polygons, axes as arrowed lines, phase lines and
// LD/LCs, gaps, doors, hallways, boundaries; each with its label unless hidden. Under
// them, the HEIGHTMAP's terrain as shaded cells, where its file was read.

#include "cohort/render/picture_colours.hpp"
#include "cohort/render/x11_colour.hpp"
#include "draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace cohort::render {
namespace {

using odl::Measure;
using odl::MeasureKind;

using namespace colours;

// The smallest a point-like measure is drawn, px.
constexpr double kMarkerPx = 4.0;

struct Drawing {
  Canvas& canvas;
  const RenderOptions& options;
  double font_px;
};

TextStyle label_style(const Drawing& d, const Rgb& colour) { return {d.font_px, colour, false, true}; }

bool wants_label(const Drawing& d, const Measure& m) { return d.options.show_labels && !m.hidden && !m.name.empty(); }

std::string titled(std::string_view prefix, const Measure& m) { return std::string(prefix) + " " + m.name; }

void path_through(Canvas& canvas, const std::vector<Vec2>& points_m, bool closed) {
  cairo_new_path(canvas.cr());
  canvas.move_to(canvas.px(points_m.front()));
  for (std::size_t i = 1; i < points_m.size(); ++i) canvas.line_to(canvas.px(points_m[i]));
  if (closed) cairo_close_path(canvas.cr());
}

void stroke(Canvas& canvas, const Rgb& colour, double width_px, std::initializer_list<double> dashes = {}) {
  cairo_t* cr = canvas.cr();
  canvas.set_colour(colour);
  cairo_set_line_width(cr, width_px);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_dash(cr, dashes.size() ? std::data(dashes) : nullptr, static_cast<int>(dashes.size()), 0.0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

// The area centroid of a polygon (the vertex mean when it has no area).
Vec2 centroid(const std::vector<Vec2>& points) {
  double twice_area = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[(i + 1) % points.size()];
    const double w = runtime::cross(a, b);
    twice_area += w;
    weighted += (a + b) * w;
  }
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  if (std::abs(twice_area) < 1e-12 * std::max(1.0, mean.squaredNorm())) return mean;
  return weighted / (3.0 * twice_area);
}

Vec2 midpoint_of_first_segment(const std::vector<Vec2>& points) {
  return points.size() >= 2 ? (points[0] + points[1]) / 2.0 : points.front();
}

// A point with a size drawn as a circle of that radius, or as a small ringed cross.
// Returns the radius drawn, px.
double point_mark(Canvas& canvas, const Vec2& at_m, const std::optional<double>& radius_m, const Rgb& colour) {
  cairo_t* cr = canvas.cr();
  const Vec2 c = canvas.px(at_m);
  const double r = radius_m && std::isfinite(*radius_m) ? canvas.px_length(*radius_m) : 0.0;
  if (r >= kMarkerPx) {
    canvas.circle(c, r);
    canvas.set_colour(colour, 0.07);
    cairo_fill_preserve(cr);
    stroke(canvas, colour, 1.5);
    return r;
  }
  canvas.circle(c, kMarkerPx);
  stroke(canvas, colour, 1.5);
  cairo_move_to(cr, c.x() - kMarkerPx - 2.0, c.y());
  cairo_line_to(cr, c.x() + kMarkerPx + 2.0, c.y());
  cairo_move_to(cr, c.x(), c.y() - kMarkerPx - 2.0);
  cairo_line_to(cr, c.x(), c.y() + kMarkerPx + 2.0);
  stroke(canvas, colour, 1.0);
  return kMarkerPx + 2.0;
}

void draw_pp(const Drawing& d, const Measure& m) {
  if (m.points.empty()) return;
  const double r = point_mark(d.canvas, m.points.front(), m.size, kPassagePoint);
  if (wants_label(d, m))
    d.canvas.add_label_around(m.name, d.canvas.px(m.points.front()), r, label_style(d, kPassagePoint));
}

// AA, BP, OBJ, ATK: a polygon of three or more points, a line of two, a point of one.
void draw_area(const Drawing& d, const Measure& m, const Rgb& colour, std::string_view prefix) {
  if (m.points.empty()) return;
  Canvas& canvas = d.canvas;
  const std::string label = titled(prefix, m);
  if (m.points.size() >= 3) {
    path_through(canvas, m.points, true);
    canvas.set_colour(colour, 0.10);
    cairo_fill_preserve(canvas.cr());
    stroke(canvas, colour, 1.5);
    if (wants_label(d, m)) canvas.add_label_centred(label, canvas.px(centroid(m.points)), label_style(d, colour));
  } else if (m.points.size() == 2) {
    path_through(canvas, m.points, false);
    stroke(canvas, colour, 2.0);
    if (wants_label(d, m))
      canvas.add_label_around(label, canvas.px(midpoint_of_first_segment(m.points)), 3.0, label_style(d, colour));
  } else {
    const double r = point_mark(canvas, m.points.front(), m.size, colour);
    if (wants_label(d, m)) canvas.add_label_around(label, canvas.px(m.points.front()), r, label_style(d, colour));
  }
}

void draw_axis(const Drawing& d, const Measure& m) {
  if (m.points.size() < 2) return;
  Canvas& canvas = d.canvas;
  cairo_t* cr = canvas.cr();
  if (m.size && std::isfinite(*m.size) && *m.size > 0.0) {
    // The axis's width as a pale band under the arrow.
    path_through(canvas, m.points, false);
    canvas.set_colour(kAxis, 0.08);
    cairo_set_line_width(cr, canvas.px_length(*m.size));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  // The shaft stops where the arrowhead begins.
  const Vec2 tip = canvas.px(m.points.back());
  const Vec2 before = canvas.px(m.points[m.points.size() - 2]);
  const Vec2 along = (tip - before).norm() > 0.0 ? Vec2((tip - before).normalized()) : Vec2(1.0, 0.0);
  const Vec2 across(-along.y(), along.x());
  const double head = std::max(10.0, 1.1 * d.font_px);
  std::vector<Vec2> shaft;
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i) shaft.push_back(canvas.px(m.points[i]));
  shaft.push_back(tip - along * head * 0.8);
  cairo_new_path(cr);
  canvas.move_to(shaft.front());
  for (std::size_t i = 1; i < shaft.size(); ++i) canvas.line_to(shaft[i]);
  stroke(canvas, kAxis, 2.5);
  cairo_new_path(cr);
  canvas.move_to(tip);
  canvas.line_to(tip - along * head + across * head * 0.45);
  canvas.line_to(tip - along * head - across * head * 0.45);
  cairo_close_path(cr);
  canvas.set_colour(kAxis);
  cairo_fill(cr);
  if (wants_label(d, m))
    canvas.add_label_around(titled("AXIS", m), canvas.px(m.points.front()), 4.0, label_style(d, kAxis));
}

void draw_line(const Drawing& d, const Measure& m, const Rgb& colour, std::string_view prefix,
               std::initializer_list<double> dashes, bool label_at_end) {
  if (m.points.empty()) return;
  Canvas& canvas = d.canvas;
  if (m.points.size() >= 2) {
    path_through(canvas, m.points, false);
    stroke(canvas, colour, 2.0, dashes);
  } else {
    point_mark(canvas, m.points.front(), std::nullopt, colour);
  }
  if (!wants_label(d, m)) return;
  const std::string label = prefix.empty() ? m.name : titled(prefix, m);
  const Vec2 anchor = label_at_end ? m.points.back() : midpoint_of_first_segment(m.points);
  canvas.add_label_around(label, canvas.px(anchor), 4.0, label_style(d, colour));
}

// GAP and DOOR: an opening between two points.
void draw_opening(const Drawing& d, const Measure& m, bool door) {
  if (m.points.size() < 2) return;
  Canvas& canvas = d.canvas;
  cairo_t* cr = canvas.cr();
  const Vec2 a = canvas.px(m.points[0]);
  const Vec2 b = canvas.px(m.points[1]);
  const Rgb colour = door ? kDoor : kGap;
  cairo_new_path(cr);
  canvas.move_to(a);
  canvas.line_to(b);
  if (door) {
    stroke(canvas, colour, 4.0);
  } else {
    stroke(canvas, colour, 2.0, {6.0, 4.0});
    // Bars across both ends show the opening's edges (half the width, if given).
    const Vec2 along = (b - a).norm() > 0.0 ? Vec2((b - a).normalized()) : Vec2(1.0, 0.0);
    const Vec2 across(-along.y(), along.x());
    const double half =
        std::max(6.0, m.size && std::isfinite(*m.size) ? canvas.px_length(*m.size) / 2.0 : 0.0);
    cairo_new_path(cr);
    for (const Vec2& end : {a, b}) {
      canvas.move_to(end - across * half);
      canvas.line_to(end + across * half);
    }
    stroke(canvas, colour, 2.5);
  }
  if (wants_label(d, m))
    canvas.add_label_around(door ? m.name : titled("GAP", m), (a + b) / 2.0, 5.0, label_style(d, colour));
}

void draw_hallway(const Drawing& d, const Measure& m) {
  if (m.points.empty()) return;
  Canvas& canvas = d.canvas;
  if (m.points.size() >= 2 && m.size && std::isfinite(*m.size) && *m.size > 0.0) {
    path_through(canvas, m.points, false);
    canvas.set_colour(kHallway, 0.15);
    cairo_set_line_width(canvas.cr(), canvas.px_length(*m.size));
    cairo_set_line_cap(canvas.cr(), CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(canvas.cr(), CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(canvas.cr());
  }
  if (m.points.size() >= 2) {
    path_through(canvas, m.points, false);
    stroke(canvas, kHallway, 1.0, {3.0, 3.0});
  }
  if (wants_label(d, m))
    canvas.add_label_centred(m.name, canvas.px(midpoint_of_first_segment(m.points)), label_style(d, kRoomLabel));
}

void draw_room(const Drawing& d, const Measure& m, bool has_world) {
  if (m.points.empty()) return;
  if (!has_world) stroke_wall(d.canvas, m.points, true);
  if (wants_label(d, m))
    d.canvas.add_label_centred(m.name, d.canvas.px(centroid(m.points)), label_style(d, kRoomLabel));
}

void draw_start_point(const Drawing& d, const Measure& m) {
  if (m.points.empty()) return;
  Canvas& canvas = d.canvas;
  cairo_t* cr = canvas.cr();
  if (m.points.size() >= 2) {
    path_through(canvas, m.points, false);
    stroke(canvas, kLine, 1.5);
  }
  const double s = 6.0;
  for (const Vec2& p_m : m.points) {
    const Vec2 p = canvas.px(p_m);
    cairo_new_path(cr);
    cairo_move_to(cr, p.x(), p.y() - s);
    cairo_line_to(cr, p.x() + s * 0.87, p.y() + s * 0.5);
    cairo_line_to(cr, p.x() - s * 0.87, p.y() + s * 0.5);
    cairo_close_path(cr);
    canvas.set_colour(kLine);
    cairo_fill(cr);
  }
  if (wants_label(d, m))
    canvas.add_label_around(titled("SP", m), canvas.px(m.points.front()), s, label_style(d, kLine));
}

// The overlay's own statics, drawn only when no world was recorded.
void draw_static(const Drawing& d, const Measure& m) {
  if (m.points.empty()) return;
  switch (m.kind) {
    case MeasureKind::obstacle:
      fill_obstacle(d.canvas, m.points.front(), m.size.value_or(0.0));
      break;
    case MeasureKind::wall: stroke_wall(d.canvas, m.points, false); break;
    case MeasureKind::object:
    case MeasureKind::attractor:
    case MeasureKind::basket:
      draw_object(d.canvas, m.points.front(), m.size.value_or(0.0), object_colour(m.colour),
                  m.kind == MeasureKind::basket || m.mobility == odl::Mobility::container);
      break;
    default: break;
  }
}

// The terrain: one rectangle a height, shaded from kTerrainLow (0) to kTerrainHigh
// (size_z); row 0 is the top of the terrain (largest y).
void draw_terrain(Canvas& canvas, const odl::Heightmap& h) {
  if (h.rows == 0 || h.columns == 0) return;
  const double cell_w = h.size_m.x() / h.columns;
  const double cell_h = h.size_m.y() / h.rows;
  cairo_t* cr = canvas.cr();
  for (int row = 0; row < h.rows; ++row) {
    for (int col = 0; col < h.columns; ++col) {
      const double height = h.heights_m[static_cast<std::size_t>(row * h.columns + col)];
      const double t = std::clamp(height / h.size_z_m, 0.0, 1.0);
      auto mix = [t](std::uint8_t lo, std::uint8_t hi) {
        return static_cast<std::uint8_t>(std::lround(lo + t * (hi - lo)));
      };
      canvas.set_colour({mix(kTerrainLow.r, kTerrainHigh.r), mix(kTerrainLow.g, kTerrainHigh.g),
                         mix(kTerrainLow.b, kTerrainHigh.b)});
      const double top_m = h.size_m.y() - row * cell_h;
      const Vec2 a = canvas.px(Vec2(col * cell_w, top_m));
      const Vec2 b = canvas.px(Vec2((col + 1) * cell_w, top_m - cell_h));
      cairo_new_path(cr);
      cairo_rectangle(cr, std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::abs(b.x() - a.x()),
                      std::abs(b.y() - a.y()));
      cairo_fill(cr);
    }
  }
}

void draw_mission_area(Canvas& canvas, const RunRecord& record) {
  Vec2 lo, hi;
  const odl::Overlay* overlay = record.overlay();
  if (record.has_area()) {
    lo = record.area_min_m();
    hi = record.area_max_m();
  } else if (overlay && overlay->mission_area && overlay->mission_area->x() > 0.0 && overlay->mission_area->y() > 0.0) {
    lo = Vec2::Zero();
    hi = *overlay->mission_area;
  } else {
    return;
  }
  const Vec2 a = canvas.px(lo);
  const Vec2 b = canvas.px(hi);
  cairo_new_path(canvas.cr());
  cairo_rectangle(canvas.cr(), std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::abs(b.x() - a.x()),
                  std::abs(b.y() - a.y()));
  stroke(canvas, kMissionArea, 1.0);
}

}  // namespace

void draw_overlay(Canvas& canvas, const RunRecord& record, const RenderOptions& options) {
  if (const odl::Overlay* o = record.overlay(); o && o->heightmap) draw_terrain(canvas, *o->heightmap);
  draw_mission_area(canvas, record);
  const odl::Overlay* overlay = record.overlay();
  if (!overlay) return;
  const Drawing d{canvas, options, canvas.frame().font_size_px};
  // Tinted areas first, so that lines and marks stay on top of them.
  for (const Measure& m : overlay->measures) {
    switch (m.kind) {
      case MeasureKind::hallway: draw_hallway(d, m); break;
      case MeasureKind::aa: draw_area(d, m, kAssemblyArea, "AA"); break;
      case MeasureKind::bp: draw_area(d, m, kBattlePosition, "BP"); break;
      case MeasureKind::obj: draw_area(d, m, kObjective, "OBJ"); break;
      case MeasureKind::atk: draw_area(d, m, kAttackPosition, "ATK"); break;
      case MeasureKind::room: draw_room(d, m, record.has_world()); break;
      default: break;
    }
  }
  for (const Measure& m : overlay->measures) {
    switch (m.kind) {
      case MeasureKind::pp: draw_pp(d, m); break;
      case MeasureKind::boundary: draw_line(d, m, kBoundary, "", {10.0, 4.0, 2.0, 4.0}, false); break;
      case MeasureKind::pl: draw_line(d, m, kLine, "PL", {}, true); break;
      case MeasureKind::ldlc: draw_line(d, m, kLine, "LD/LC", {12.0, 5.0}, true); break;
      case MeasureKind::axis: draw_axis(d, m); break;
      case MeasureKind::gap: draw_opening(d, m, false); break;
      case MeasureKind::door: draw_opening(d, m, true); break;
      case MeasureKind::sp: draw_start_point(d, m); break;
      default: break;
    }
  }
  if (!record.has_world())
    for (const Measure& m : overlay->measures) draw_static(d, m);
}

}  // namespace cohort::render
