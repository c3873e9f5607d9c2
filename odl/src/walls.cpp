#include "walls.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cohort::odl {

using runtime::cross;

void append_polyline(std::span<const Vec2> points, bool closed, std::vector<WallSegment>* out) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - points[i - 1]).norm() < kMinWallLength_m) continue;
    out->push_back({points[i - 1], points[i]});
  }
  if (closed && points.size() >= 3 && (points.back() - points.front()).norm() >= kMinWallLength_m)
    out->push_back({points.back(), points.front()});
}

bool append_hallway_sides(std::span<const Vec2> centre, double width_m, std::vector<WallSegment>* out) {
  std::vector<Vec2> p;
  for (const Vec2& q : centre)
    if (p.empty() || (q - p.back()).norm() >= kMinWallLength_m) p.push_back(q);
  if (p.size() < 2) return false;

  const double half = width_m / 2.0;
  std::vector<Vec2> normals;  // Left normal of each segment.
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec2 d = (p[i] - p[i - 1]).normalized();
    normals.emplace_back(-d.y(), d.x());
  }
  std::vector<Vec2> left, right;
  for (std::size_t k = 0; k < p.size(); ++k) {
    Vec2 offset;
    if (k == 0) {
      offset = normals.front() * half;
    } else if (k == p.size() - 1) {
      offset = normals.back() * half;
    } else {
      const Vec2& n0 = normals[k - 1];
      const Vec2& n1 = normals[k];
      Vec2 m = n0 + n1;
      if (m.norm() < 1e-9) m = n0;  // The centre line doubles back.
      m.normalize();
      offset = m * (half / std::max(m.dot(n1), 0.25));
    }
    left.push_back(p[k] + offset);
    right.push_back(p[k] - offset);
  }
  append_polyline(left, false, out);
  append_polyline(right, false, out);
  return true;
}

namespace {

// The cut an opening makes in segment a..b, as an interval of distance from a, or
// nothing.
bool cut_interval(const WallSegment& wall, const Opening& opening, double snap_m, std::pair<double, double>* cut) {
  const Vec2 along = wall.b_m - wall.a_m;
  const double length = along.norm();
  const Vec2 u = along / length;
  const double half = opening.width_m / 2.0;

  const Vec2 pa = opening.a_m - wall.a_m;
  const Vec2 pb = opening.b_m - wall.a_m;
  if (std::abs(cross(u, pa)) <= snap_m && std::abs(cross(u, pb)) <= snap_m) {
    const double mid = (u.dot(pa) + u.dot(pb)) / 2.0;
    *cut = {mid - half, mid + half};
    return cut->second > 0.0 && cut->first < length;
  }

  const Vec2 r = opening.b_m - opening.a_m;
  const double denom = cross(r, along);
  if (denom == 0.0) return false;  // Parallel and not on the wall's line.
  // opening.a + t r = wall.a + s along.
  const Vec2 ap = -pa;
  const double t = cross(ap, along) / denom;  // Along the opening, 0..1.
  const double s = cross(ap, r) / denom;      // Along the wall, 0..1.
  if (t < 0.0 || t > 1.0 || s < 0.0 || s > 1.0) return false;
  const double at = s * length;
  *cut = {at - half, at + half};
  return true;
}

}  // namespace

std::vector<WallSegment> cut_openings(std::span<const WallSegment> walls, std::span<const Opening> openings,
                                      double snap_m) {
  std::vector<WallSegment> result;
  std::vector<std::pair<double, double>> cuts;
  for (const WallSegment& wall : walls) {
    const double length = (wall.b_m - wall.a_m).norm();
    if (length < kMinWallLength_m) continue;
    cuts.clear();
    for (const Opening& opening : openings) {
      std::pair<double, double> cut;
      if (cut_interval(wall, opening, snap_m, &cut)) cuts.push_back(cut);
    }
    std::sort(cuts.begin(), cuts.end());
    const Vec2 u = (wall.b_m - wall.a_m) / length;
    double from = 0.0;  // Start of the wall still standing.
    for (const auto& [c0, c1] : cuts) {
      if (c0 > from && c0 - from >= kMinWallLength_m)
        result.push_back({wall.a_m + u * from, wall.a_m + u * std::min(c0, length)});
      from = std::max(from, c1);
      if (from >= length) break;
    }
    if (from <= 0.0) {
      result.push_back(wall);  // Untouched: keep the exact end points.
    } else if (length - from >= kMinWallLength_m) {
      result.push_back({wall.a_m + u * from, wall.b_m});
    }
  }
  return result;
}

}  // namespace cohort::odl
