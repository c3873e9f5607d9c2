#include "cohort/hw/emulator/world_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::emulator {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance along the ray (origin o, unit direction d) to the circle, or infinity.
double ray_circle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 oc = o - c;
  const double c2 = oc.squaredNorm() - r * r;
  if (c2 <= 0.0) return 0.0;  // starts inside
  const double b = oc.dot(d);
  if (b > 0.0) return kInfinity;  // pointing away
  const double disc = b * b - c2;
  if (disc < 0.0) return kInfinity;
  return -b - std::sqrt(disc);
}

// Distance along the ray to the segment a..b, or infinity.
double ray_segment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = runtime::cross(d, e);
  if (std::abs(denom) < 1e-12) return kInfinity;  // parallel
  const Vec2 ao = a - o;
  const double t = runtime::cross(ao, e) / denom;
  const double u = runtime::cross(ao, d) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInfinity;
  return t;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 == 0.0 ? 0.0 : std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
  return (a + t * d - p).norm();
}

bool seen_object(const odl::WorldObject& o) { return o.inside < 0 && o.carried_by < 0; }

}  // namespace

double ray_distance(const SceneView& view, const Vec2& origin, double direction_rad, double max_range_m) {
  const Vec2 d = runtime::unit_vector(direction_rad);
  double best = kInfinity;
  if (view.scene != nullptr) {
    for (const auto& w : view.scene->walls) best = std::min(best, ray_segment(origin, d, w.a_m, w.b_m));
    for (const auto& c : view.scene->obstacles) best = std::min(best, ray_circle(origin, d, c.centre_m, c.radius_m));
    for (const auto& o : view.scene->objects)
      if (seen_object(o) && o.radius_m > 0.0) best = std::min(best, ray_circle(origin, d, o.position_m, o.radius_m));
  }
  for (const auto& r : view.robots)
    if (r.id != view.self_id) best = std::min(best, ray_circle(origin, d, r.centre_m, r.radius_m));
  return best <= max_range_m ? best : kInfinity;
}

bool overlaps(const SceneView& view, const Vec2& centre_m, double radius_m) {
  if (view.scene != nullptr) {
    for (const auto& w : view.scene->walls)
      if (point_segment_distance(centre_m, w.a_m, w.b_m) < radius_m) return true;
    for (const auto& c : view.scene->obstacles)
      if ((c.centre_m - centre_m).norm() < c.radius_m + radius_m) return true;
    for (const auto& o : view.scene->objects)
      if (seen_object(o) && !o.movable && (o.position_m - centre_m).norm() < o.radius_m + radius_m) return true;
  }
  for (const auto& r : view.robots)
    if (r.id != view.self_id && (r.centre_m - centre_m).norm() < r.radius_m + radius_m) return true;
  return false;
}

}  // namespace cohort::hw::emulator
