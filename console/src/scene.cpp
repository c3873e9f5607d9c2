#include "cohort/console/scene.hpp"

#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/render/picture_colours.hpp"
#include "cohort/render/robot_palette.hpp"
#include "cohort/render/x11_colour.hpp"
#include "json_values.hpp"

#include <nlohmann/json.hpp>

namespace cohort::console {
namespace {

using nlohmann::json;

json point(const runtime::Vec2& p) { return json::array({thousandths(p.x()), thousandths(p.y())}); }

json measure_json(const odl::Measure& m) {
  json points = json::array();
  for (const auto& p : m.points) points.push_back(point(p));
  json j{{"kind", odl::keyword(m.kind)}, {"name", m.name}, {"hidden", m.hidden}, {"points", std::move(points)}};
  if (m.size && std::isfinite(*m.size)) j["size"] = thousandths(*m.size);
  if (m.kind == odl::MeasureKind::object || m.kind == odl::MeasureKind::attractor ||
      m.kind == odl::MeasureKind::basket) {
    j["colour"] = hex_colour(render::object_colour(m.colour));
    j["container"] = m.kind == odl::MeasureKind::basket || m.mobility == odl::Mobility::container;
  }
  return j;
}

json world_json(const render::WorldState& w) {
  json obstacles = json::array(), walls = json::array(), objects = json::array();
  for (const auto& o : w.obstacles)
    obstacles.push_back({thousandths(o.centre_m.x()), thousandths(o.centre_m.y()), thousandths(o.radius_m)});
  for (const auto& s : w.walls)
    walls.push_back({thousandths(s.a_m.x()), thousandths(s.a_m.y()), thousandths(s.b_m.x()), thousandths(s.b_m.y())});
  for (const auto& o : w.objects)
    objects.push_back({{"id", o.id},
                       {"kind", o.kind.view()},
                       {"at", point(o.position_m)},
                       {"radius", thousandths(o.radius_m)},
                       {"colour", hex_colour(render::object_colour(o.colour.view()))},
                       {"container", o.container}});
  return {{"area", {point(w.area_min_m), point(w.area_max_m)}},
          {"obstacles", std::move(obstacles)},
          {"walls", std::move(walls)},
          {"objects", std::move(objects)}};
}

// The picture's colours, by what they colour (the page draws with them).
json style_json() {
  using namespace render::colours;
  return {{"PP", hex_colour(kPassagePoint)},     {"AA", hex_colour(kAssemblyArea)},
          {"BP", hex_colour(kBattlePosition)},   {"OBJ", hex_colour(kObjective)},
          {"ATK", hex_colour(kAttackPosition)},  {"AXIS", hex_colour(kAxis)},
          {"BOUNDARY", hex_colour(kBoundary)},   {"LINE", hex_colour(kLine)},
          {"GAP", hex_colour(kGap)},             {"DOOR", hex_colour(kDoor)},
          {"HALLWAY", hex_colour(kHallway)},     {"ROOM", hex_colour(kRoomLabel)},
          {"AREA", hex_colour(kMissionArea)},    {"OBSTACLE", hex_colour(kObstacle)},
          {"WALL", hex_colour(kWall)},           {"OBJECT_OUTLINE", hex_colour(kObjectOutline)},
          {"MARK_OUTLINE", hex_colour(kMarkOutline)}};
}

std::string step_text(const mlab::Plan& plan, const mlab::PlanStep& step) {
  std::string text;
  for (const auto& command : step.commands) {
    if (!text.empty()) text += " AND ";
    text += mlab::describe_command(plan, command);
  }
  return text.empty() ? "(nothing mlab carries out)" : text;
}

}  // namespace

ConsoleScene scene_of(const mlab::Plan& plan, const render::WorldState& world) {
  ConsoleScene s;
  s.mission_name = plan.mission_name;
  s.script_path = plan.script_path;
  s.overlay = plan.overlay;
  s.world = world;
  s.world.robots.clear();
  // A robot's unit is the innermost that names it: units come before their sub-units.
  std::vector<std::string> unit_of(plan.robots.size());
  for (const auto& unit : plan.units)
    for (const auto member : unit.members)
      if (member >= 0 && static_cast<std::size_t>(member) < unit_of.size()) unit_of[static_cast<std::size_t>(member)] = unit.name;
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const auto& pr = plan.robots[i];
    SceneRobot r;
    r.id = pr.id;
    r.name = pr.name;
    r.unit = unit_of[i];
    for (const auto& body : world.robots)
      if (body.id == pr.id) r.radius_m = body.radius_m;
    r.colour = render::robot_colour(i);
    s.robots.push_back(std::move(r));
  }
  for (const auto& unit : plan.units) s.units.push_back(unit.name);
  for (const auto& step : plan.steps) s.steps.push_back({step.label, step_text(plan, step)});
  return s;
}

std::string scene_json(const ConsoleScene& s, bool may_control) {
  json measures = json::array();
  for (const auto& m : s.overlay.measures) measures.push_back(measure_json(m));
  json robots = json::array();
  for (const auto& r : s.robots)
    robots.push_back({{"id", r.id},
                      {"name", r.name},
                      {"unit", r.unit},
                      {"radius", thousandths(r.radius_m)},
                      {"colour", hex_colour(r.colour)}});
  json steps = json::array();
  for (const auto& step : s.steps) steps.push_back({{"label", step.label}, {"text", step.text}});
  json traits = json::array();
  for (const auto& t : s.traits) traits.push_back({{"title", t.title}, {"keys", t.keys}});
  json parameters = json::array();
  for (const auto& p : s.parameters)
    parameters.push_back(
        {{"key", p.key}, {"min", p.min}, {"max", p.max}, {"units", p.units}, {"description", p.description}});
  const json j{{"type", "scene"},
               {"source", s.source},
               {"control", may_control},
               {"pacing", s.pacing},
               {"mission", s.mission_name},
               {"script", s.script_path},
               {"scenario", s.overlay.scenario},
               {"measures", std::move(measures)},
               {"world", world_json(s.world)},
               {"robots", std::move(robots)},
               {"units", s.units},
               {"steps", std::move(steps)},
               {"traits", std::move(traits)},
               {"parameters", std::move(parameters)},
               {"style", style_json()}};
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace cohort::console
