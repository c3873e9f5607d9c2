#include "cohort/runtime/schemas/avoid_robot.hpp"
#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"
#include "cohort/runtime/schemas/maintain_formation.hpp"
#include "cohort/runtime/schemas/move_to_goal.hpp"
#include "cohort/runtime/schemas/noise.hpp"
#include "cohort/runtime/schemas/stop.hpp"
#include "cohort/runtime/schemas/teleautonomy.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <limits>

using namespace cohort::runtime;

namespace {

void check_vec(const Vec2& got, const Vec2& want, double margin = 1e-12) {
  CHECK(got.x() == Approx(want.x()).margin(margin));
  CHECK(got.y() == Approx(want.y()).margin(margin));
}

ObstacleReading obstacle(Vec2 offset, double radius) { return {offset, radius}; }

TeammateReading mate(Vec2 offset) {
  TeammateReading t;
  t.id = 1;
  t.offset_m = offset;
  return t;
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("move-to-goal is a unit vector toward the goal until the success radius") {
  MoveToGoalConfig c;  // success radius 5
  check_vec(move_to_goal(c, Vec2(30, 40)), Vec2(0.6, 0.8));
  check_vec(move_to_goal(c, Vec2(0, 5.000001)), Vec2(0, 1));
  check_vec(move_to_goal(c, Vec2(0, 5)), Vec2(0, 0));
  check_vec(move_to_goal(c, Vec2(3, 0)), Vec2(0, 0));
  check_vec(move_to_goal(c, Vec2(0, 0)), Vec2(0, 0));
  check_vec(move_to_goal(c, Vec2(kNan, 1)), Vec2(0, 0));
}

TEST_CASE("move-to-goal's linear profile ramps from the success radius to the controlled zone") {
  MoveToGoalConfig c;
  c.profile = GoalProfile::linear;
  c.success_radius_m = 2;
  c.controlled_zone_m = 6;
  check_vec(move_to_goal(c, Vec2(2, 0)), Vec2(0, 0));
  check_vec(move_to_goal(c, Vec2(4, 0)), Vec2(0.5, 0));
  check_vec(move_to_goal(c, Vec2(0, -5)), Vec2(0, -0.75));
  check_vec(move_to_goal(c, Vec2(6, 0)), Vec2(1, 0));
  check_vec(move_to_goal(c, Vec2(60, 0)), Vec2(1, 0));
  std::string error;
  c.controlled_zone_m = 2;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "move_to_goal.controlled_zone_m = 2: must be larger than success_radius_m (2)");
  c = MoveToGoalConfig{};
  c.success_radius_m = -1;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "move_to_goal.success_radius_m = -1: must be >= 0");
}

TEST_CASE("avoid-static-obstacle magnitude: infinite inside the safety margin, linear across the sphere") {
  AvoidStaticObstacleConfig c;
  c.sphere_m = 30;
  c.safety_margin_m = 5;
  // Obstacle radius 10: R = 15, linear zone 15..45.
  CHECK(obstacle_repulsion(c, 10, 10) == kInfiniteRepulsion);
  CHECK(obstacle_repulsion(c, 15, 10) == kInfiniteRepulsion);
  CHECK(obstacle_repulsion(c, 15.0001, 10) == Approx(1.0).epsilon(1e-5));
  CHECK(obstacle_repulsion(c, 30, 10) == Approx(0.5));
  CHECK(obstacle_repulsion(c, 45, 10) == Approx(0.0).margin(1e-12));
  CHECK(obstacle_repulsion(c, 45.0001, 10) == 0.0);
}

TEST_CASE("avoid-static-obstacle sums repulsions pointing away from each obstacle") {
  AvoidStaticObstacleConfig c;
  c.sphere_m = 30;
  c.safety_margin_m = 5;
  const std::array obstacles{obstacle(Vec2(30, 0), 10), obstacle(Vec2(0, -25), 5), obstacle(Vec2(-100, 0), 5)};
  // 0.5 away from +x, (30 - (25-10))/30 = 0.5 away from -y, the far one nothing.
  check_vec(avoid_static_obstacle(c, obstacles), Vec2(-0.5, 0.5));
  c.cap_at_strongest = true;
  check_vec(avoid_static_obstacle(c, obstacles), Vec2(-0.5, 0.5) * (0.5 / std::sqrt(0.5)));
}

TEST_CASE("avoid-static-obstacle stays finite on top of an obstacle and for bad readings") {
  AvoidStaticObstacleConfig c;
  const std::array obstacles{obstacle(Vec2(0, 0), 1), obstacle(Vec2(kNan, 0), 1), obstacle(Vec2(1, 0), kInf),
                             obstacle(Vec2(0.1, 0), 1)};
  const Vec2 v = avoid_static_obstacle(c, obstacles);
  CHECK(is_finite(v));
  check_vec(v, Vec2(-kInfiniteRepulsion, 0));
  CHECK(avoid_static_obstacle(c, {}) == Vec2::Zero());
}

TEST_CASE("avoid-robot: infinite within min range, linear to the sphere, summed") {
  AvoidRobotConfig c;  // sphere 30, min range 15
  CHECK(robot_repulsion(c, 15) == kInfiniteRepulsion);
  CHECK(robot_repulsion(c, 15.5) == Approx(14.5 / 15));
  CHECK(robot_repulsion(c, 22.5) == Approx(0.5));
  CHECK(robot_repulsion(c, 30) == 0.0);
  const std::array mates{mate(Vec2(0, 22.5)), mate(Vec2(-22.5, 0)), mate(Vec2(0, 0)), mate(Vec2(kNan, kNan))};
  check_vec(avoid_robot(c, mates), Vec2(0.5, -0.5));
  std::string error;
  c.sphere_m = 15;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_robot.sphere_m = 15: must be larger than min_range_m (15)");
}

TEST_CASE("maintain-formation has a dead, a controlled and a ballistic zone") {
  MaintainFormationConfig c;  // dead 5, saturation 20: controlled 5..25
  CHECK(formation_magnitude(c, 0) == 0.0);
  CHECK(formation_magnitude(c, 5) == 0.0);
  CHECK(formation_magnitude(c, 5.2) == Approx(0.01));
  CHECK(formation_magnitude(c, 15) == Approx(0.5));
  CHECK(formation_magnitude(c, 24.8) == Approx(0.99));
  CHECK(formation_magnitude(c, 25) == 1.0);
  CHECK(formation_magnitude(c, 1000) == 1.0);
  FormationPosition f;
  f.has_station = true;
  f.station_m = Vec2(100, 100);
  check_vec(maintain_formation(c, f, Vec2(100, 85)), Vec2(0, 0.5));
  check_vec(maintain_formation(c, f, Vec2(0, 100)), Vec2(1, 0));
  check_vec(maintain_formation(c, f, Vec2(100, 97)), Vec2(0, 0));
  check_vec(maintain_formation(c, f, Vec2(100, 100)), Vec2(0, 0));
  f.has_station = false;
  check_vec(maintain_formation(c, f, Vec2(0, 100)), Vec2(0, 0));
}

TEST_CASE("maintain-formation refuses a dead zone not smaller than the controlled zone") {
  MaintainFormationConfig c;
  std::string error;
  CHECK(validate(c, &error));
  c.saturation_length_m = 0;
  CHECK_FALSE(validate(c, &error));
  CHECK(error ==
        "maintain_formation.saturation_length_m = 0: the controlled zone (dead zone + saturation length) must be "
        "larger than the dead zone");
  c = MaintainFormationConfig{};
  c.dead_zone_radius_m = -2;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "maintain_formation.dead_zone_radius_m = -2: must be >= 0");
}

TEST_CASE("noise holds a unit vector for its persistence, then redraws, repeatably from its seed") {
  NoiseConfig c;
  c.persistence_cycles = 6;
  c.seed = 42;
  Noise a(c), b(c);
  Vec2 first = a.step();
  CHECK(first.norm() == Approx(1.0));
  CHECK(b.step() == first);
  for (int i = 1; i < 6; ++i) {
    CHECK(a.step() == first);
    b.step();
  }
  const Vec2 second = a.step();
  CHECK(second != first);
  CHECK(b.step() == second);
  c.seed = 43;
  Noise other(c);
  CHECK(other.step() != first);
  a.reseed(42);
  CHECK(a.step() == first);
  std::string error;
  c.persistence_cycles = 0.5;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "noise.persistence_cycles = 0.5: must be >= 1");
}

TEST_CASE("noise directions cover the circle evenly") {
  NoiseConfig c;
  c.persistence_cycles = 1;
  c.seed = 7;
  Noise n(c);
  std::array<int, 4> quadrant{};
  Vec2 mean = Vec2::Zero();
  for (int i = 0; i < 4000; ++i) {
    const Vec2 v = n.step();
    mean += v;
    ++quadrant[(v.x() >= 0 ? 0 : 1) + (v.y() >= 0 ? 0 : 2)];
  }
  for (int q : quadrant) CHECK(std::abs(q - 1000) < 120);
  CHECK((mean / 4000).norm() < 0.05);
}

TEST_CASE("teleautonomy passes the operator's vector while held, clipped to length 1") {
  Teleautonomy t;
  t.vector = Vec2(0.3, 0.4);
  check_vec(teleautonomy(t), Vec2(0, 0));
  t.active = true;
  check_vec(teleautonomy(t), Vec2(0.3, 0.4));
  t.vector = Vec2(3, 4);
  check_vec(teleautonomy(t), Vec2(0.6, 0.8));
  t.vector = Vec2(kInf, 0);
  check_vec(teleautonomy(t), Vec2(0, 0));
  check_vec(stop(), Vec2(0, 0));
}
