#include "cohort/odl/scene.hpp"

#include "cohort/runtime/config_check.hpp"
#include "walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::odl {

namespace {


class SceneBuilder {
 public:
  SceneBuilder(const odl::Overlay& overlay, std::string* error) : overlay_(overlay), error_(error) {}

  bool fail(const Measure& m, const std::string& what) {
    if (error_) {
      *error_ = (overlay_.file.empty() ? std::string("<overlay>") : overlay_.file) + ":" + std::to_string(m.line) +
                ":" + std::to_string(m.column) + ": error: " + std::string(odl::keyword(m.kind)) +
                (m.name.empty() ? std::string() : " " + m.name) + " " + what;
    }
    return false;
  }

  bool points_ok(const Measure& m, std::size_t at_least) {
    if (m.points.size() < at_least)
      return fail(m, "needs at least " + std::to_string(at_least) + (at_least == 1 ? " point" : " points") +
                         " (got " + std::to_string(m.points.size()) + ")");
    for (const Vec2& p : m.points)
      if (!runtime::is_finite(p)) return fail(m, "has a coordinate that is not finite");
    return true;
  }

  bool size_ok(const Measure& m, const char* what) {
    if (!m.size) return fail(m, std::string("needs a ") + what);
    if (!(*m.size > 0.0 && std::isfinite(*m.size)))
      return fail(m, std::string("needs a ") + what + " > 0 (got " + runtime::ConfigCheck::number(*m.size) + ")");
    return true;
  }

 private:
  const odl::Overlay& overlay_;
  std::string* error_;
};

WorldObject make_object(const Measure& m, std::int32_t id, const char* kind, bool movable, bool container) {
  WorldObject o;
  o.id = id;
  o.kind = kind;
  o.colour = std::string_view(m.colour);
  o.position_m = m.points.front();
  o.radius_m = *m.size;
  o.movable = movable;
  o.container = container;
  return o;
}

}  // namespace

bool build_overlay_scene(const Overlay& overlay, const SceneOptions& options, OverlayScene* scene,
                         std::string* error) {
  SceneBuilder b(overlay, error);
  std::vector<WallSegment> walls;
  std::vector<Opening> openings;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  auto extend = [&](const Vec2& p, double r) {
    lo = lo.cwiseMin(p - Vec2::Constant(r));
    hi = hi.cwiseMax(p + Vec2::Constant(r));
  };

  for (const Measure& m : overlay.measures) {
    if (!b.points_ok(m, 0)) return false;
    const double extent_r = (m.size && std::isfinite(*m.size) && *m.size > 0.0) ? *m.size : 0.0;
    for (const Vec2& p : m.points) extend(p, extent_r);
    const auto next_id = static_cast<std::int32_t>(scene->objects.size());
    switch (m.kind) {
      case MeasureKind::obstacle:
        if (!b.points_ok(m, 1) || !b.size_ok(m, "radius")) return false;
        scene->obstacles.push_back({m.points.front(), *m.size});
        break;
      case MeasureKind::object:
        if (!b.points_ok(m, 1) || !b.size_ok(m, "radius")) return false;
        switch (m.mobility) {
          case odl::Mobility::fixed:
            scene->obstacles.push_back({m.points.front(), *m.size});
            scene->objects.push_back(make_object(m, next_id, "object", false, false));
            break;
          case odl::Mobility::movable:
            scene->objects.push_back(make_object(m, next_id, "object", true, false));
            break;
          case odl::Mobility::container:
            scene->objects.push_back(make_object(m, next_id, "container", false, true));
            break;
        }
        break;
      case MeasureKind::basket:
        if (!b.points_ok(m, 1) || !b.size_ok(m, "radius")) return false;
        scene->objects.push_back(make_object(m, next_id, "basket", false, true));
        break;
      case MeasureKind::attractor:
        if (!b.points_ok(m, 1) || !b.size_ok(m, "radius")) return false;
        scene->objects.push_back(make_object(m, next_id, "attractor", true, false));
        break;
      case MeasureKind::boundary:
        if (!b.points_ok(m, 2)) return false;
        if (options.solid_boundaries) append_polyline(m.points, false, &walls);
        break;
      case MeasureKind::wall:
        if (!b.points_ok(m, 2)) return false;
        append_polyline(m.points, false, &walls);
        break;
      case MeasureKind::room:
        if (!b.points_ok(m, 3)) return false;
        append_polyline(m.points, true, &walls);
        break;
      case MeasureKind::hallway:
        if (!b.points_ok(m, 2) || !b.size_ok(m, "width")) return false;
        if (!append_hallway_sides(m.points, *m.size, &walls)) return b.fail(m, "needs two distinct points");
        break;
      case MeasureKind::gap:
      case MeasureKind::door: {
        if (!b.points_ok(m, 2)) return false;
        if (m.size && !b.size_ok(m, "width")) return false;
        const Vec2 a = m.points[0], c = m.points[1];
        const double width = m.size ? *m.size : (c - a).norm();
        if (!(width > 0.0)) return b.fail(m, "needs a width or two distinct points");
        openings.push_back({a, c, width});
        break;
      }
      default:
        break;  // Control measures for missions, not physics.
    }
  }

  if (overlay.mission_area) {
    const Vec2 size = *overlay.mission_area;
    if (!(size.x() > 0.0 && size.y() > 0.0 && runtime::is_finite(size))) {
      if (error)
        *error = (overlay.file.empty() ? std::string("<overlay>") : overlay.file) +
                 ": error: MISSION-AREA must be positive (got " + runtime::ConfigCheck::number(size.x()) + " " +
                 runtime::ConfigCheck::number(size.y()) + ")";
      return false;
    }
    scene->area_min_m = Vec2::Zero();
    scene->area_max_m = size;
  } else if (lo.x() <= hi.x()) {
    scene->area_min_m = lo;
    scene->area_max_m = hi;
  }
  scene->walls = cut_openings(walls, openings, options.opening_snap_m);
  return true;
}

}  // namespace cohort::odl
