#include "cohort/mlab/describe_plan.hpp"

#include "cohort/support/format_number.hpp"

#include <sstream>

namespace cohort::mlab {
namespace {

using support::shortest_number;

std::string point(const Vec2& p) { return "(" + shortest_number(p.x()) + ", " + shortest_number(p.y()) + ")"; }

std::string or_dash(const std::string& text) { return text.empty() ? "-" : "\"" + text + "\""; }

void overlay(std::ostringstream& out, const Plan& plan) {
  out << "overlay: " << (plan.overlay_path.empty() ? "-" : plan.overlay_path);
  const auto& o = plan.overlay;
  out << " (" << o.measures.size() << (o.measures.size() == 1 ? " measure" : " measures");
  std::string sep = ": ";
  using odl::MeasureKind;
  for (int k = 0; k <= static_cast<int>(MeasureKind::hallway); ++k) {
    const auto kind = static_cast<MeasureKind>(k);
    if (const auto n = o.count(kind); n > 0) {
      out << sep << n << " " << odl::keyword(kind);
      sep = ", ";
    }
  }
  out << ")\n";
  if (plan.mission_area_from_script)
    out << "mission area: " << shortest_number(o.mission_area->x()) << " x " << shortest_number(o.mission_area->y())
        << " (the script's MISSION-AREA)\n";
}

void world(std::ostringstream& out, const WorldSettings& w) {
  out << "world:\n  obstacles: ";
  if (w.create_obstacles) {
    out << shortest_number(w.obstacle_coverage_percent) << "% coverage, radius "
        << shortest_number(w.min_obstacle_radius_m) << " to " << shortest_number(w.max_obstacle_radius_m) << ", seed "
        << w.seed << (w.seed_set ? "" : " (default)");
  } else {
    out << "none created";
  }
  out << "\n  trails: " << (w.show_trails ? "on" : "off")
      << "\n  cycle duration: " << (w.cycle_duration_s ? shortest_number(*w.cycle_duration_s) + " s" : "-")
      << "\n  robot length: " << (w.robot_length_m ? shortest_number(*w.robot_length_m) : "-") << "\n";
}

void kinds(std::ostringstream& out, const Plan& plan) {
  out << "robot kinds:\n";
  for (const auto& k : plan.kinds) {
    out << "  " << k.name << ": executable " << or_dash(k.executable) << ", colour " << or_dash(k.colour)
        << ", host " << or_dash(k.host) << "\n";
    if (!k.parameters.empty()) {
      out << "    parameters:";
      std::string sep = " ";
      for (const auto& [key, value] : k.parameters) {
        out << sep << key << " = " << shortest_number(value);
        sep = ", ";
      }
      out << "\n";
    }
    if (!k.settings.empty()) {
      out << "    settings:";
      std::string sep = " ";
      for (const auto& [key, value] : k.settings) {
        out << sep << key << " = \"" << value << "\"";
        sep = ", ";
      }
      out << "\n";
    }
  }
}

void units(std::ostringstream& out, const Plan& plan, std::size_t index, int depth) {
  const Unit& u = plan.units[index];
  out << std::string(static_cast<std::size_t>(2 * depth), ' ') << u.name << ": robots";
  for (const auto id : u.members) out << " " << id;
  out << "\n";
  for (const auto sub : u.subunits) units(out, plan, sub, depth + 1);
}

void command(std::ostringstream& out, const Plan& plan, const PlanCommand& c) {
  if (c.unit) out << plan.units[*c.unit].name << " ";
  out << runtime::to_string(c.command);
  if (!c.point.empty()) out << " " << c.point;
  if (mission::semantics(c.command).point == mission::PointUse::path && !c.waypoints.empty()) {
    out << " along";
    for (const auto& p : c.waypoints) out << " " << point(p);
  } else if (!c.waypoints.empty()) {
    out << " at " << point(c.waypoints.front());
  }
  if (c.point_radius_m > 0.0) out << " radius " << shortest_number(c.point_radius_m);
  if (mission::semantics(c.command).point == mission::PointUse::place) out << ", spacing " << point(c.start_spacing);
  if (c.formation) out << ", formation " << runtime::to_string(*c.formation);
  if (c.speed_mps > 0.0) out << ", speed " << shortest_number(c.speed_mps);
  if (c.timeout_s > 0.0) out << ", until timeout " << shortest_number(c.timeout_s) << " s";
  if (!c.technique.empty()) out << ", technique " << c.technique << " (not carried out)";
  if (!c.phase_line.empty()) out << ", phase line " << c.phase_line << " (not carried out)";
  if (!c.on_completion.empty()) out << ", on completion " << c.on_completion << " (not carried out)";
}

}  // namespace

std::string describe_plan(const Plan& plan) {
  std::ostringstream out;
  out << "mission: " << or_dash(plan.mission_name) << "\n";
  out << "scenario: " << or_dash(plan.scenario) << "\n";
  overlay(out, plan);
  world(out, plan.world);
  kinds(out, plan);
  out << "robots: " << plan.robots.size() << "\n";
  for (const auto& r : plan.robots) out << "  " << r.id << " " << r.name << " (" << plan.kinds[r.kind].name << ")\n";
  out << "units:\n";
  for (std::size_t i = 0; i < plan.units.size(); ++i)
    if (!plan.units[i].parent) units(out, plan, i, 1);
  out << "steps: " << plan.steps.size() << "\n";
  for (const auto& s : plan.steps) {
    out << "  " << s.label << ".";
    if (s.commands.empty()) out << " (nothing carried out)";
    const std::string indent(s.label.size() + 3, ' ');
    for (std::size_t i = 0; i < s.commands.size(); ++i) {
      out << (i == 0 ? " " : "\n" + indent + "AND ");
      command(out, plan, s.commands[i]);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace cohort::mlab
