#include "cohort/mlab/advise/leg.hpp"

#include "cohort/mission/mission_command.hpp"
#include "cohort/odl/scene.hpp"
#include "cohort/support/text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cohort::mlab::advise {
namespace {

using runtime::Vec2;
using runtime::FormationShape;

// The largest value a NEW-ROBOT key has among the unit's robots, or `fallback`.
double unit_parameter(const Plan& plan, const Unit& unit, std::string_view key, double fallback) {
  double value = -1.0;
  for (const std::int32_t id : unit.members)
    for (const auto& [k, v] : plan.kinds[plan.robots[static_cast<std::size_t>(id)].kind].parameters)
      if (k == key) value = std::max(value, v);
  return value >= 0.0 ? value : fallback;
}

Architecture architecture_of(const Plan& plan, const Unit& unit) {
  for (const std::int32_t id : unit.members)
    for (const auto& [key, value] : plan.kinds[plan.robots[static_cast<std::size_t>(id)].kind].settings)
      if (key == "robot_type" && support::same_text_ignoring_case(value, "HUMMER")) return Architecture::ugv;
  return Architecture::aura;
}

Vec2 centre_of(const std::vector<Vec2>& positions, const Unit& unit) {
  Vec2 sum = Vec2::Zero();
  for (const std::int32_t id : unit.members) sum += positions[static_cast<std::size_t>(id)];
  return unit.members.empty() ? sum : sum / static_cast<double>(unit.members.size());
}

// The angle between two directions, degrees in [0, 180].
double turn_between(Vec2 a, Vec2 b) {
  if (a.norm() < 1e-9 || b.norm() < 1e-9) return 0.0;
  const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

// The static world `mlab run` would simulate: the overlay's circles and walls, and the
// random field.
struct Obstacles {
  std::vector<odl::CircleObstacle> circles;
  std::vector<odl::WallSegment> walls;
};

ExecutorConfig executor_config(const LegOptions& options) {
  ExecutorConfig config;
  config.defaults = options.defaults;
  return config;
}

bool world_of(const Plan& plan, const LegOptions& options, Obstacles* out, std::string* error) {
  MissionExecutor executor(plan, executor_config(options));
  const auto config = make_world_config(plan, executor.start_poses(), options.defaults, options.world, error);
  if (!config) return false;
  odl::OverlayScene scene;
  if (!odl::build_overlay_scene(plan.overlay, {config->world.opening_snap_m, config->world.solid_boundaries}, &scene,
                                error))
    return false;
  out->circles = std::move(scene.obstacles);
  out->walls = std::move(scene.walls);
  if (config->obstacle_field) {
    const auto field = sim::make_obstacle_field(*config->obstacle_field);
    out->circles.insert(out->circles.end(), field.begin(), field.end());
  }
  return true;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Whether segments p+s*d (|s| <= h) and [a, b] cross; the crossing's s in `*at`.
bool crosses(Vec2 p, Vec2 n, double h, Vec2 a, Vec2 b, double* at) {
  const Vec2 e = b - a;
  const double denom = n.x() * e.y() - n.y() * e.x();
  if (std::abs(denom) < 1e-12) return false;
  const Vec2 w = a - p;
  const double s = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * n.y() - w.y() * n.x()) / denom;
  if (u < 0.0 || u > 1.0 || std::abs(s) > h) return false;
  *at = s;
  return true;
}

// Sections across the leg's corridor: the widest free width and the covered share.
struct Corridor {
  double narrowest_m = 0.0;
  double covered = 0.0;  // sum over sections of the covered fraction
  std::size_t sections = 0;
};

void measure_segment(Vec2 a, Vec2 b, double h, const Obstacles& world, std::size_t sections, bool include_start,
                     Corridor* c) {
  const Vec2 ab = b - a;
  const double len = ab.norm();
  if (len < 1e-9) return;
  const Vec2 d = ab / len;
  const Vec2 n(-d.y(), d.x());
  std::vector<const odl::CircleObstacle*> near_circles;
  for (const auto& o : world.circles)
    if (distance_to_segment(o.centre_m, a, b) <= h + o.radius_m) near_circles.push_back(&o);
  std::vector<const odl::WallSegment*> near_walls;
  for (const auto& w : world.walls) {
    const double closest = std::min({distance_to_segment(w.a_m, a, b), distance_to_segment(w.b_m, a, b),
                                     distance_to_segment(a, w.a_m, w.b_m), distance_to_segment(b, w.a_m, w.b_m)});
    if (closest <= h) near_walls.push_back(&w);
  }
  std::vector<std::pair<double, double>> blocked;
  for (std::size_t k = include_start ? 0 : 1; k <= sections; ++k) {
    const Vec2 p = a + ab * (static_cast<double>(k) / static_cast<double>(sections));
    blocked.clear();
    for (const auto* o : near_circles) {
      const Vec2 w = o->centre_m - p;
      const double along = w.dot(d);
      if (std::abs(along) >= o->radius_m) continue;
      const double half = std::sqrt(o->radius_m * o->radius_m - along * along);
      const double across = w.dot(n);
      const double lo = std::max(-h, across - half), hi = std::min(h, across + half);
      if (lo < hi) blocked.emplace_back(lo, hi);
    }
    for (const auto* wall : near_walls) {
      double s = 0.0;
      if (crosses(p, n, h, wall->a_m, wall->b_m, &s)) blocked.emplace_back(s, s);
    }
    std::sort(blocked.begin(), blocked.end());
    double widest = 0.0, covered = 0.0, free_from = -h;
    for (const auto& [lo, hi] : blocked) {
      if (lo > free_from) widest = std::max(widest, lo - free_from);
      if (hi > free_from) {
        covered += hi - std::max(lo, free_from);
        free_from = hi;
      }
    }
    widest = std::max(widest, h - free_from);
    c->narrowest_m = c->sections == 0 ? widest : std::min(c->narrowest_m, widest);
    c->covered += covered / (2.0 * h);
    ++c->sections;
  }
}

// One section every half metre (every tenth of the half width when that is less), at
// most 4000 on a leg.
void measure(const std::vector<Vec2>& path, double h, const Obstacles& world, LegFacts* facts) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  facts->length_m = length;
  Corridor c;
  const double step = std::max(std::min(0.5, h / 10.0), length / 4000.0);
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double len = (path[k] - path[k - 1]).norm();
    const auto sections = static_cast<std::size_t>(std::max(1.0, std::ceil(len / step)));
    measure_segment(path[k - 1], path[k], h, world, sections, c.sections == 0, &c);
  }
  if (c.sections == 0) {
    // A leg that goes nowhere: the corridor around the point.
    measure_segment(path.front(), path.front() + Vec2(1e-3, 0.0), h, world, 1, true, &c);
  }
  facts->narrowest_m = c.narrowest_m;
  facts->density = c.sections > 0 ? 100.0 * c.covered / static_cast<double>(c.sections) : 0.0;
}

}  // namespace

ZoneKeys zone_keys(Architecture architecture) {
  if (architecture == Architecture::ugv) return {"formation_dead_zone", "formation_controlled_zone", false, 2.0, 10.0};
  return {"formation_dead_zone_radius", "formation_saturation_length", true, 5.0, 25.0};
}

void LegFacts::key_values(double (&out)[6]) const {
  out[static_cast<int>(Key::length_m)] = length_m;
  out[static_cast<int>(Key::turn_deg)] = turn_deg;
  out[static_cast<int>(Key::density)] = density;
  out[static_cast<int>(Key::narrowest_m)] = narrowest_m;
  out[static_cast<int>(Key::team_size)] = team_size;
  out[static_cast<int>(Key::spacing_m)] = spacing_m;
}

bool analyse_legs(const Plan& plan, const LegOptions& options, std::vector<Leg>* out, std::string* error) {
  out->clear();
  Obstacles world;
  if (!world_of(plan, options, &world, error)) return false;

  MissionExecutor executor(plan, executor_config(options));
  std::vector<Vec2> position;
  for (const auto& s : executor.start_poses()) position.push_back(s.pose.position_m);
  std::vector<FormationShape> formation(plan.robots.size(), FormationShape::none);

  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const auto& step = plan.steps[s];
    std::vector<std::pair<std::size_t, Vec2>> arrivals;  // members move after the whole step is read
    for (std::size_t c = 0; c < step.commands.size(); ++c) {
      const auto& cmd = step.commands[c];
      if (!cmd.unit) continue;
      const Unit& unit = plan.units[*cmd.unit];
      if (unit.members.empty()) continue;
      // The formation, as the executor gives it.
      FormationShape shape = formation[static_cast<std::size_t>(unit.members.front())];
      if (cmd.formation) shape = *cmd.formation;
      else if (const auto fallback = runtime::parse_formation_shape(mission::semantics(cmd.command).default_formation))
        shape = *fallback;
      for (const std::int32_t id : unit.members) formation[static_cast<std::size_t>(id)] = shape;
      if (cmd.waypoints.empty() || mission::semantics(cmd.command).point == mission::PointUse::place) continue;
      for (const std::int32_t id : unit.members) arrivals.emplace_back(static_cast<std::size_t>(id), cmd.waypoints.back());
      if (!mission::travels(cmd.command)) continue;

      Leg leg;
      leg.step = s;
      leg.command = c;
      leg.unit = *cmd.unit;
      leg.path.push_back(centre_of(position, unit));
      leg.path.insert(leg.path.end(), cmd.waypoints.begin(), cmd.waypoints.end());
      LegFacts& f = leg.facts;
      f.team_size = static_cast<int>(unit.members.size());
      f.spacing_m = unit_parameter(plan, unit, "formation_spacing", options.defaults.formation_spacing_m);
      f.architecture = architecture_of(plan, unit);
      f.formation = shape;
      const ZoneKeys zones = zone_keys(f.architecture);
      f.dead_zone_m = unit_parameter(plan, unit, zones.dead_zone_key, zones.dead_zone_m);
      const double controlled = unit_parameter(plan, unit, zones.controlled_zone_key, -1.0);
      f.controlled_zone_m = controlled < 0.0 ? zones.controlled_zone_m
                            : zones.controlled_is_length ? f.dead_zone_m + controlled
                                                         : controlled;
      f.corridor_half_width_m = std::max(1.0, 0.5 * f.team_size * f.spacing_m);
      measure(leg.path, f.corridor_half_width_m, world, &f);
      for (std::size_t k = 2; k < leg.path.size(); ++k)
        f.turn_deg = std::max(f.turn_deg, turn_between(leg.path[k - 1] - leg.path[k - 2], leg.path[k] - leg.path[k - 1]));
      out->push_back(std::move(leg));
    }
    for (const auto& [id, p] : arrivals) position[id] = p;
  }

  // The turn into the next leg of the unit's first robot.
  for (std::size_t k = 0; k < out->size(); ++k) {
    Leg& leg = (*out)[k];
    const std::int32_t first = plan.units[leg.unit].members.front();
    for (std::size_t j = k + 1; j < out->size(); ++j) {
      const auto& next = plan.units[(*out)[j].unit].members;
      if (std::find(next.begin(), next.end(), first) == next.end()) continue;
      const auto& p = (*out)[j].path;
      Vec2 last = Vec2::Zero();
      for (std::size_t i = leg.path.size(); i-- > 1;)
        if ((leg.path[i] - leg.path[i - 1]).norm() > 1e-9) {
          last = leg.path[i] - leg.path[i - 1];
          break;
        }
      Vec2 onward = Vec2::Zero();
      for (std::size_t i = 1; i < p.size(); ++i)
        if ((p[i] - leg.path.back()).norm() > 1e-9) {
          onward = p[i] - leg.path.back();
          break;
        }
      leg.facts.turn_deg = std::max(leg.facts.turn_deg, turn_between(last, onward));
      break;
    }
  }
  return true;
}

}  // namespace cohort::mlab::advise
