#include "cohort/sim/server/scenario.hpp"

#include "cohort/odl/find_point.hpp"
#include "cohort/runtime/formation/stations.hpp"

#include <cmath>

namespace cohort::sim {
std::optional<SimulationConfig> make_scenario(const odl::Overlay& overlay, const ScenarioOptions& o,
                                              std::string* error) {
  auto fail = [&](std::string message) -> std::optional<SimulationConfig> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  if (o.robots < 1 || o.robots > 100000) return fail("--robots = " + std::to_string(o.robots) + ": must be 1..100000");
  const auto start = odl::find_point(overlay, o.start);
  if (!start) return fail("no point '" + o.start + "' in " + overlay.file + " (write it as KIND-name, e.g. PP-Charlie)");
  const auto goal = odl::find_point(overlay, o.goal);
  if (!goal) return fail("no point '" + o.goal + "' in " + overlay.file + " (write it as KIND-name, e.g. PP-Delta)");

  SimulationConfig c;
  c.world.physics_rate_hz = o.physics_rate_hz;
  c.control_rate_hz = o.control_rate_hz;
  c.sensor.obstacle_range_m = o.sensor_range_m;
  c.sensor.object_range_m = o.sensor_range_m;
  c.sensor.teammate_delay_s = o.teammate_delay_s;
  c.sensor.teammate_drop_rate = o.teammate_drop_rate;
  c.sensor.seed = o.seed;
  c.formation.spacing_m = o.formation_spacing_m;
  c.mission_name = overlay.scenario;

  // The team starts abreast across the direction of travel, centred on the start.
  const Vec2 centre = *start + o.start_offset_m;
  const double heading = runtime::direction_of(*goal - centre);
  const Vec2 across = runtime::rotate(Vec2(0, 1), heading);
  for (int i = 0; i < o.robots; ++i) {
    RobotSpec r;
    r.id = i;
    r.vehicle = o.vehicle;
    r.radius_m = o.robot_radius_m;
    r.holonomic.max_speed_mps = o.max_speed_mps;
    r.holonomic.max_accel_mps2 = o.max_accel_mps2;
    const double slot = (0.5 * (o.robots - 1) - i) * o.start_spacing_m;
    r.start = {centre + across * slot, heading};
    c.robots.push_back(r);
  }

  if (o.obstacle_coverage_percent > 0.0) {
    ObstacleFieldSpec field;
    field.area_min_m = Vec2::Zero();
    field.area_max_m = overlay.mission_area.value_or(Vec2(1000, 1000));
    field.coverage_percent = o.obstacle_coverage_percent;
    field.min_radius_m = o.min_obstacle_radius_m;
    field.max_radius_m = o.max_obstacle_radius_m;
    field.seed = o.obstacle_seed;
    const double team_half_width = 0.5 * (o.robots - 1) * o.start_spacing_m;
    field.keep_clear.push_back({centre, team_half_width + o.keep_clear_m});
    field.keep_clear.push_back({*goal, o.keep_clear_m});
    c.obstacle_field = field;
  }

  runtime::MissionStep& m = c.mission;
  m.step_index = 0;
  m.step_label = "1";
  m.command = runtime::MissionCommand::moveto;
  m.has_goal = true;
  m.goal_m = *goal;
  m.formation = o.formation;
  m.reference = o.reference;
  m.success_radius_m = o.success_radius_m;
  m.speed_mps = o.speed_mps;
  for (int i = 0; i < o.robots && i < static_cast<int>(runtime::kMaxUnitMembers); ++i) m.unit_members.push_back(i);

  // Arrived: within the formation's extent (plus slop) of the goal.
  double extent = 0.0;
  const auto n = static_cast<std::size_t>(std::min<int>(o.robots, static_cast<int>(runtime::kMaxUnitMembers)));
  if (o.formation != runtime::FormationShape::none && n >= 2)
    for (std::size_t i = 0; i < n; ++i)
      extent = std::max(extent, runtime::station_offset(o.formation, n, i, o.formation_spacing_m).norm());
  c.arrival_radius_m = o.arrival_radius_m > 0.0 ? o.arrival_radius_m : extent + c.formation.slop_m + 5.0;
  return c;
}

}  // namespace cohort::sim
