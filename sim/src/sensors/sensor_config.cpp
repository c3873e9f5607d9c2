#include "cohort/sim/sensors/sensor_config.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::sim {
namespace {

constexpr std::size_t kMaxGridCells = std::size_t{1} << 31;

bool check_sensor(const SensorConfig& c, std::string_view owner, std::string* error) {
  runtime::ConfigCheck check(owner, error);
  check.positive("obstacle_range_m", c.obstacle_range_m);
  check.non_negative("teammate_range_m", c.teammate_range_m);
  check.positive("object_range_m", c.object_range_m);
  check.non_negative("position_noise_m", c.position_noise_m);
  check.non_negative("localization_noise_m", c.localization_noise_m);
  check.non_negative("localization_heading_noise_rad", c.localization_heading_noise_rad);
  check.non_negative("teammate_delay_s", c.teammate_delay_s);
  check.in_range("teammate_drop_rate", c.teammate_drop_rate, 0.0, 1.0);
  check.positive("teammate_max_age_s", c.teammate_max_age_s);
  check.not_below("teammate_max_age_s", c.teammate_max_age_s, "teammate_delay_s", c.teammate_delay_s);
  return check.ok();
}

}  // namespace

bool validate(const SensorConfig& config, std::string* error) { return check_sensor(config, "sensor", error); }

bool validate(const SensorsConfig& config, std::span<const RobotSensorSetup> robots, std::string* error) {
  runtime::ConfigCheck check("sensors", error);
  check.positive("update_rate_hz", config.update_rate_hz);
  check.non_negative("grid_cell_m", config.grid_cell_m);
  if (check.ok() && !(config.max_grid_cells >= 1 && config.max_grid_cells <= kMaxGridCells))
    check.fail("max_grid_cells", static_cast<double>(config.max_grid_cells),
               "must be in [1, " + runtime::ConfigCheck::number(static_cast<double>(kMaxGridCells)) + "]");
  if (!check.ok()) return false;

  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotSensorSetup& r = robots[i];
    const std::string where = "robots[" + std::to_string(i) + "]";
    if (r.robot_id < 0) {
      check.fail(where + ".robot_id", r.robot_id, "must be >= 0");
      return false;
    }
    if (r.unit_id < -1) {
      check.fail(where + ".unit_id", r.unit_id, "must be >= -1 (-1: no unit)");
      return false;
    }
    const std::string owner = "sensors.robot[" + std::to_string(r.robot_id) + "]";
    if (!check_sensor(r.sensor, owner, error)) return false;
  }

  // Duplicates by sorting (id, index): the set-up may hold thousands of robots.
  std::vector<std::pair<std::int32_t, std::size_t>> ids;
  ids.reserve(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) ids.emplace_back(robots[i].robot_id, i);
  std::sort(ids.begin(), ids.end());
  std::size_t later = robots.size(), earlier = 0;
  for (std::size_t k = 1; k < ids.size(); ++k) {
    if (ids[k].first == ids[k - 1].first && ids[k].second < later) {
      later = ids[k].second;
      // The first index holding this id: the run of equal ids starts at or before k - 1.
      std::size_t first = k - 1;
      while (first > 0 && ids[first - 1].first == ids[k].first) --first;
      earlier = ids[first].second;
    }
  }
  if (later < robots.size()) {
    check.fail("robots[" + std::to_string(later) + "].robot_id", robots[later].robot_id,
               "must be unique (robots[" + std::to_string(earlier) + "] has it too)");
    return false;
  }
  return true;
}

}  // namespace cohort::sim
