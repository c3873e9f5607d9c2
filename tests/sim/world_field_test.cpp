// The random obstacle field (CMDL OBSTACLE-COVERAGE, MIN-/MAX-OBSTACLE-RADIUS, SEED).
#include "cohort/sim/world/obstacle_field.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using cohort::runtime::kPi;
using cohort::runtime::Vec2;
using namespace cohort::sim;

namespace {

// example_formation: SET OBSTACLE-COVERAGE 2, radii 3..15, SEED 5052, MISSION-AREA 1000 675.
ObstacleFieldSpec example_formation_spec() {
  ObstacleFieldSpec spec;
  spec.area_min_m = Vec2(0.0, 0.0);
  spec.area_max_m = Vec2(1000.0, 675.0);
  spec.coverage_percent = 2.0;
  spec.min_radius_m = 3.0;
  spec.max_radius_m = 15.0;
  spec.seed = 5052;
  return spec;
}

bool same(const std::vector<CircleObstacle>& a, const std::vector<CircleObstacle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].centre_m != b[i].centre_m || a[i].radius_m != b[i].radius_m) return false;
  return true;
}

}  // namespace

TEST_CASE("obstacle field covers the requested percentage of the area within 5 percent") {
  const ObstacleFieldSpec spec = example_formation_spec();
  const auto field = make_obstacle_field(spec);
  const double coverage = obstacle_field_coverage_percent(field, spec);
  CHECK(coverage >= 2.0);
  CHECK(coverage <= 2.0 * 1.05);
  // Without the last obstacle it would be short: placement stops as soon as it is reached.
  const std::span<const CircleObstacle> all_but_last(field.data(), field.size() - 1);
  CHECK(obstacle_field_coverage_percent(all_but_last, spec) < 2.0);
  for (const CircleObstacle& o : field) {
    CHECK(o.radius_m >= 3.0);
    CHECK(o.radius_m <= 15.0);
    CHECK(o.centre_m.x() >= 0.0);
    CHECK(o.centre_m.x() < 1000.0);
    CHECK(o.centre_m.y() >= 0.0);
    CHECK(o.centre_m.y() < 675.0);
  }
}

TEST_CASE("obstacle field coverage holds at 10 percent on a 4 km square") {
  ObstacleFieldSpec spec;
  spec.area_max_m = Vec2(4000.0, 4000.0);
  spec.coverage_percent = 10.0;
  spec.min_radius_m = 1.0;
  spec.max_radius_m = 5.0;
  spec.seed = 99;
  const auto field = make_obstacle_field(spec);
  const double coverage = obstacle_field_coverage_percent(field, spec);
  CHECK(coverage >= 10.0);
  CHECK(coverage <= 10.5);
  // Mean of pi r^2 for r uniform in [1, 5] is pi * 31/3, so about 49,000 obstacles.
  CHECK(field.size() == Approx(0.10 * 4000.0 * 4000.0 / (kPi * 31.0 / 3.0)).epsilon(0.02));
}

TEST_CASE("the same seed gives the same obstacle field, a different seed a different one") {
  ObstacleFieldSpec spec = example_formation_spec();
  const auto a = make_obstacle_field(spec);
  const auto b = make_obstacle_field(spec);
  CHECK(same(a, b));
  spec.seed = 450;
  const auto c = make_obstacle_field(spec);
  CHECK_FALSE(same(a, c));
  REQUIRE_FALSE(c.empty());
  CHECK(a.front().centre_m != c.front().centre_m);
}

TEST_CASE("no obstacle overlaps a keep-clear circle") {
  ObstacleFieldSpec spec = example_formation_spec();
  spec.coverage_percent = 20.0;
  spec.keep_clear = {{Vec2(50.0, 400.0), 40.0}, {Vec2(800.0, 400.0), 25.0}, {Vec2(500.0, 300.0), 0.0}};
  const auto field = make_obstacle_field(spec);
  CHECK(obstacle_field_coverage_percent(field, spec) >= 20.0);
  for (const CircleObstacle& o : field)
    for (const KeepClear& k : spec.keep_clear) CHECK((o.centre_m - k.centre_m).norm() >= o.radius_m + k.radius_m);
  // The same spec without the keep-clear circles puts obstacles there.
  spec.keep_clear.clear();
  bool any_in_first = false;
  for (const CircleObstacle& o : make_obstacle_field(spec))
    any_in_first = any_in_first || (o.centre_m - Vec2(50.0, 400.0)).norm() < o.radius_m + 40.0;
  CHECK(any_in_first);
}

TEST_CASE("equal minimum and maximum radius gives every obstacle exactly that radius") {
  ObstacleFieldSpec spec = example_formation_spec();
  spec.min_radius_m = 5.0;
  spec.max_radius_m = 5.0;
  const auto field = make_obstacle_field(spec);
  for (const CircleObstacle& o : field) CHECK(o.radius_m == 5.0);
  // 2 % of 675,000 m^2 at 25 pi m^2 each: 171.9, so 172 obstacles.
  CHECK(field.size() == 172);
}

TEST_CASE("zero coverage gives no obstacles") {
  ObstacleFieldSpec spec = example_formation_spec();
  spec.coverage_percent = 0.0;
  CHECK(make_obstacle_field(spec).empty());
}

TEST_CASE("a field that cannot be placed stops after max_rejections draws in a row") {
  ObstacleFieldSpec spec = example_formation_spec();
  spec.keep_clear = {{Vec2(500.0, 337.5), 2000.0}};  // Covers the whole area.
  spec.max_rejections = 50;
  const auto field = make_obstacle_field(spec);
  CHECK(field.empty());
  CHECK(obstacle_field_coverage_percent(field, spec) == 0.0);
}

TEST_CASE("obstacle field specs refuse bad values with messages naming the parameter") {
  std::string error;
  ObstacleFieldSpec spec = example_formation_spec();
  CHECK(validate(spec, &error));
  spec.max_radius_m = 2.0;
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.max_radius_m = 2: must be >= min_radius_m (3)");
  CHECK(make_obstacle_field(spec).empty());
  spec = example_formation_spec();
  spec.coverage_percent = 100.0;
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.coverage_percent = 100: must be in [0, 100)");
  spec = example_formation_spec();
  spec.min_radius_m = 0.0;
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.min_radius_m = 0: must be > 0");
  spec = example_formation_spec();
  spec.area_max_m = Vec2(1000.0, -1.0);
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.area_max_m.y = -1: must be larger than area_min_m.y (0)");
  spec = example_formation_spec();
  spec.keep_clear = {{Vec2(1.0, 1.0), 1.0}, {Vec2(1.0, 1.0), -2.0}};
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.keep_clear[1].radius_m = -2: must be >= 0");
  spec = example_formation_spec();
  spec.max_rejections = 0;
  CHECK_FALSE(validate(spec, &error));
  CHECK(error == "obstacle_field.max_rejections = 0: must be >= 1");
}
