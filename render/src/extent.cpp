// What the picture's view covers.

#include "extent.hpp"

#include <algorithm>
#include <limits>

namespace cohort::render {
namespace {

class Bounds {
 public:
  void add(const Vec2& p, double radius_m = 0.0) {
    if (!runtime::is_finite(p) || !std::isfinite(radius_m)) return;
    const double r = std::max(0.0, radius_m);
    min_ = min_.cwiseMin(p - Vec2(r, r));
    max_ = max_.cwiseMax(p + Vec2(r, r));
    empty_ = false;
  }
  bool empty() const { return empty_; }
  WorldBox box() const { return {min_, max_}; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 min_{kInf, kInf};
  Vec2 max_{-kInf, -kInf};
  bool empty_ = true;
};

double measure_reach_m(const odl::Measure& m) {
  if (!m.size || !std::isfinite(*m.size)) return 0.0;
  switch (m.kind) {
    case odl::MeasureKind::axis:
    case odl::MeasureKind::gap:
    case odl::MeasureKind::hallway: return *m.size / 2.0;  // A width.
    default: return *m.size;                               // A radius.
  }
}

WorldBox widen_degenerate(WorldBox box) {
  Vec2 size = box.max_m - box.min_m;
  const double longer = std::max(size.x(), size.y());
  const double least = longer > 0.0 ? longer / 10.0 : 2.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (size[axis] < least) {
      const double grow = (least - size[axis]) / 2.0;
      box.min_m[axis] -= grow;
      box.max_m[axis] += grow;
    }
  }
  return box;
}

// The box grown to take in every mark of the run, each with some room around it (a
// twentieth of the box's longer side) for its diamond and the trail it is on.
WorldBox with_marks(WorldBox box, const RunRecord& record) {
  if (record.marks().empty()) return box;
  const Vec2 size = box.max_m - box.min_m;
  const double room = std::max(size.x(), size.y()) / 20.0;
  for (const RunMark& m : record.marks()) {
    box.min_m = box.min_m.cwiseMin(m.position_m - Vec2(room, room));
    box.max_m = box.max_m.cwiseMax(m.position_m + Vec2(room, room));
  }
  return box;
}

WorldBox base_extent(const RunRecord& record) {
  if (record.has_area()) return {record.area_min_m(), record.area_max_m()};
  const odl::Overlay* overlay = record.overlay();
  if (overlay && overlay->mission_area && overlay->mission_area->x() > 0.0 && overlay->mission_area->y() > 0.0)
    return {Vec2::Zero(), *overlay->mission_area};

  Bounds bounds;
  if (overlay && overlay->heightmap && overlay->heightmap->rows > 0) {
    bounds.add(Vec2::Zero());
    bounds.add(overlay->heightmap->size_m);
  }
  if (overlay)
    for (const odl::Measure& m : overlay->measures)
      for (const Vec2& p : m.points) bounds.add(p, measure_reach_m(m));
  for (const CircleObstacle& o : record.obstacles()) bounds.add(o.centre_m, o.radius_m);
  for (const WallSegment& w : record.walls()) {
    bounds.add(w.a_m);
    bounds.add(w.b_m);
  }
  for (const WorldObject& o : record.objects()) bounds.add(o.position_m, o.radius_m);
  for (const RobotTrack& track : record.robots())
    for (const TrailSample& s : track.trail) bounds.add(s.position_m, track.radius_m);
  if (bounds.empty()) return {Vec2::Zero(), Vec2(10.0, 10.0)};
  return widen_degenerate(bounds.box());
}

}  // namespace

WorldBox picture_extent(const RunRecord& record) { return with_marks(base_extent(record), record); }

}  // namespace cohort::render
