#include "cohort/sim/world/obstacle_field.hpp"

#include "cohort/runtime/rng.hpp"
#include "cohort/runtime/config_check.hpp"

#include <cmath>

namespace cohort::sim {

bool validate(const ObstacleFieldSpec& spec, std::string* error) {
  runtime::ConfigCheck check("obstacle_field", error);
  check.finite("area_min_m.x", spec.area_min_m.x());
  check.finite("area_min_m.y", spec.area_min_m.y());
  check.finite("area_max_m.x", spec.area_max_m.x());
  check.finite("area_max_m.y", spec.area_max_m.y());
  if (check.ok() && !(spec.area_max_m.x() > spec.area_min_m.x()))
    check.fail("area_max_m.x", spec.area_max_m.x(),
               "must be larger than area_min_m.x (" + runtime::ConfigCheck::number(spec.area_min_m.x()) + ")");
  if (check.ok() && !(spec.area_max_m.y() > spec.area_min_m.y()))
    check.fail("area_max_m.y", spec.area_max_m.y(),
               "must be larger than area_min_m.y (" + runtime::ConfigCheck::number(spec.area_min_m.y()) + ")");
  if (check.ok() && !(spec.coverage_percent >= 0.0 && spec.coverage_percent < 100.0))
    check.fail("coverage_percent", spec.coverage_percent, "must be in [0, 100)");
  check.positive("min_radius_m", spec.min_radius_m);
  check.not_below("max_radius_m", spec.max_radius_m, "min_radius_m", spec.min_radius_m);
  for (std::size_t i = 0; i < spec.keep_clear.size() && check.ok(); ++i) {
    const KeepClear& k = spec.keep_clear[i];
    const std::string name = "keep_clear[" + std::to_string(i) + "]";
    check.finite(name + ".centre_m.x", k.centre_m.x());
    check.finite(name + ".centre_m.y", k.centre_m.y());
    check.non_negative(name + ".radius_m", k.radius_m);
  }
  if (check.ok() && spec.max_rejections == 0) check.fail("max_rejections", 0.0, "must be >= 1");
  return check.ok();
}

namespace {

double area_m2(const ObstacleFieldSpec& spec) {
  return (spec.area_max_m.x() - spec.area_min_m.x()) * (spec.area_max_m.y() - spec.area_min_m.y());
}

bool clear_of_keep_outs(const CircleObstacle& o, const ObstacleFieldSpec& spec) {
  for (const KeepClear& k : spec.keep_clear) {
    const double reach = o.radius_m + k.radius_m;
    if ((o.centre_m - k.centre_m).squaredNorm() < reach * reach) return false;
  }
  return true;
}

}  // namespace

std::vector<CircleObstacle> make_obstacle_field(const ObstacleFieldSpec& spec) {
  std::vector<CircleObstacle> field;
  if (!validate(spec, nullptr)) return field;
  const double target_m2 = area_m2(spec) * spec.coverage_percent / 100.0;
  runtime::Rng rng(spec.seed);
  double covered_m2 = 0.0;
  std::size_t rejections_in_a_row = 0;
  while (covered_m2 < target_m2 && rejections_in_a_row < spec.max_rejections) {
    CircleObstacle o;
    o.radius_m = rng.uniform(spec.min_radius_m, spec.max_radius_m);
    const double x = rng.uniform(spec.area_min_m.x(), spec.area_max_m.x());
    const double y = rng.uniform(spec.area_min_m.y(), spec.area_max_m.y());
    o.centre_m = Vec2(x, y);
    if (!clear_of_keep_outs(o, spec)) {
      ++rejections_in_a_row;
      continue;
    }
    rejections_in_a_row = 0;
    covered_m2 += runtime::kPi * o.radius_m * o.radius_m;
    field.push_back(o);
  }
  return field;
}

double obstacle_field_coverage_percent(std::span<const CircleObstacle> obstacles, const ObstacleFieldSpec& spec) {
  double covered_m2 = 0.0;
  for (const CircleObstacle& o : obstacles) covered_m2 += runtime::kPi * o.radius_m * o.radius_m;
  const double area = area_m2(spec);
  return area > 0.0 ? 100.0 * covered_m2 / area : 0.0;
}

}  // namespace cohort::sim
