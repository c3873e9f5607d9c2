#include "cohort/mlab/run/world_setup.hpp"

#include "cohort/support/text.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::mlab {
namespace {

// NEW-ROBOT ... (robot_type = HUMMER): an Ackermann vehicle.
bool is_hummer(const RobotKind& kind) {
  for (const auto& [key, value] : kind.settings)
    if (key == "robot_type" && support::same_text_ignoring_case(value, "HUMMER")) return true;
  return false;
}

// Teammates hear each other's position reports across their top-level unit.
std::int32_t top_unit(const Plan& plan, std::int32_t robot_id) {
  std::int32_t unit = 0;
  for (std::size_t u = 0; u < plan.units.size(); ++u) {
    const auto& m = plan.units[u].members;
    if (!plan.units[u].parent && std::find(m.begin(), m.end(), robot_id) != m.end()) unit = static_cast<std::int32_t>(u);
  }
  return unit;
}

}  // namespace

std::optional<sim::SimulationConfig> make_world_config(const Plan& plan,
                                                       const std::vector<MissionExecutor::StartPose>& starts,
                                                       const RobotDefaults& defaults, const WorldOptions& options,
                                                       std::string* error) {
  auto fail = [&](std::string message) -> std::optional<sim::SimulationConfig> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  if (starts.size() != plan.robots.size()) return fail("internal: one start pose per robot expected");
  sim::SimulationConfig c;
  c.control_rate_hz = options.control_rate_hz;
  if (plan.world.cycle_duration_s) {
    if (!(*plan.world.cycle_duration_s > 0.0) || !std::isfinite(*plan.world.cycle_duration_s))
      return fail("CYCLE-DURATION must be a positive number of seconds");
    c.control_rate_hz = 1.0 / *plan.world.cycle_duration_s;
  }
  if (!(c.control_rate_hz > 0.0) || !std::isfinite(c.control_rate_hz)) return fail("the control rate must be positive");
  const double multiple = std::max(1.0, std::ceil(options.physics_rate_hz / c.control_rate_hz - 1e-9));
  c.world.physics_rate_hz = multiple * c.control_rate_hz;
  c.world.solid_boundaries = options.solid_boundaries;
  c.sensor.obstacle_range_m = options.sensor_range_m;
  c.sensor.object_range_m = options.sensor_range_m;
  c.sensor.position_noise_m = options.position_noise_m;
  c.sensor.teammate_delay_s = options.teammate_delay_s;
  // A report that arrives late is still taken: kept at least 3 s past its delay.
  c.sensor.teammate_max_age_s = std::max(c.sensor.teammate_max_age_s, options.teammate_delay_s + 3.0);
  c.sensor.teammate_drop_rate = options.teammate_drop_rate;
  c.sensor.seed = options.seed;
  c.formation.spacing_m = defaults.formation_spacing_m;
  c.formation.slop_m = defaults.formation_slop_m;
  c.mission_name = plan.mission_name.empty() ? plan.overlay.scenario : plan.mission_name;

  const Vec2 area = plan.overlay.mission_area.value_or(Vec2(1000, 1000));
  double radius = options.robot_radius_m.value_or(std::max(area.x(), area.y()) < 50.0 ? 0.4 : 1.0);
  if (plan.world.robot_length_m) radius = 0.5 * *plan.world.robot_length_m;
  if (!(radius > 0.0) || !std::isfinite(radius)) return fail("ROBOT-LENGTH must be a positive number");

  for (const auto& r : plan.robots) {
    sim::RobotSpec spec;
    spec.id = r.id;
    spec.start = starts[static_cast<std::size_t>(r.id)].pose;
    if (is_hummer(plan.kinds[r.kind])) {
      spec.vehicle = sim::VehicleKind::ackermann;  // the model's HMMWV defaults
      spec.radius_m = options.hummer_radius_m;
      c.robots.push_back(spec);
      c.robot_units.push_back(top_unit(plan, r.id));
      continue;
    }
    spec.vehicle = sim::VehicleKind::holonomic;
    spec.radius_m = radius;
    double top = options.max_speed_mps;
    for (const auto& [key, value] : plan.kinds[r.kind].parameters)
      if (key == "max_velocity" && value > top) top = value;
    spec.holonomic.max_speed_mps = top;
    spec.holonomic.max_accel_mps2 = options.max_accel_mps2;
    c.robots.push_back(spec);
    c.robot_units.push_back(top_unit(plan, r.id));
  }

  if (plan.world.create_obstacles && plan.world.obstacle_coverage_percent > 0.0) {
    sim::ObstacleFieldSpec field;
    field.area_min_m = Vec2::Zero();
    field.area_max_m = area;
    field.coverage_percent = plan.world.obstacle_coverage_percent;
    field.min_radius_m = plan.world.min_obstacle_radius_m;
    field.max_radius_m = plan.world.max_obstacle_radius_m;
    field.seed = plan.world.seed;
    // No obstacle on a robot's start, nor on a point the mission sends a unit to.
    for (const auto& s : starts) field.keep_clear.push_back({s.pose.position_m, radius + 5.0});
    const double goal_clear = defaults.success_radius_m + defaults.formation_slop_m + 5.0;
    for (const auto& step : plan.steps)
      for (const auto& cmd : step.commands)
        if (mission::semantics(cmd.command).point != mission::PointUse::place)
          for (const auto& p : cmd.waypoints) field.keep_clear.push_back({p, goal_clear});
    std::string why;
    if (!sim::validate(field, &why)) return fail("the obstacle field of the SET lines: " + why);
    c.obstacle_field = field;
  }
  // Before the first step every robot waits where it stands.
  c.mission = runtime::MissionStep{};
  c.arrival_radius_m = defaults.success_radius_m + defaults.formation_slop_m;
  return c;
}

}  // namespace cohort::mlab
