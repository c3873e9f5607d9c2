// What one robot sees: offsets, ranges, order, capacity, walls, objects, holding.

#include "sensors_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace sensors_test;
using cohort::runtime::kMaxObstacles;

namespace {

SensorConfig ranges(double obstacle_m, double teammate_m, double object_m) {
  SensorConfig c;
  c.obstacle_range_m = obstacle_m;
  c.teammate_range_m = teammate_m;
  c.object_range_m = object_m;
  return c;
}

Perception sense_once(Sensors& sensors, const WorldState& state, std::int32_t id) {
  sensors.update(state);
  Perception p;
  REQUIRE(sensors.sense(state, id, p));
  return p;
}

}  // namespace

TEST_CASE("sensor offsets are robot-centred and world-aligned, whatever the robot's heading") {
  WorldState w;
  w.time_s = 12.5;
  w.tick = 125;
  RobotBody me = robot(1, {10.0, 20.0}, 1.0, 0.75);
  me.steer_rad = -0.125;
  w.robots.push_back(me);
  w.robots.push_back(robot(2, {7.0, 16.0}, -2.0, 1.5));
  w.obstacles.push_back({{13.0, 24.0}, 1.0});
  w.objects.push_back(object(5, "can", "red", {10.0, 25.0}, 0.25));
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(30, 0, 30)), setup(2, ranges(30, 0, 30))});
  REQUIRE(sensors.valid());
  const Perception p = sense_once(sensors, w, 1);

  CHECK(p.time_s == 12.5);
  CHECK(p.robot_id == 1);
  CHECK(p.pose.position_m == Vec2(10.0, 20.0));
  CHECK(p.pose.heading_rad == 1.0);
  CHECK(p.speed_mps == 0.75);
  CHECK(p.steer_rad == -0.125);
  REQUIRE(p.obstacles.size() == 1);
  CHECK(p.obstacles[0].offset_m == Vec2(3.0, 4.0));
  CHECK(p.obstacles[0].radius_m == 1.0);
  REQUIRE(p.teammates.size() == 1);
  CHECK(p.teammates[0].id == 2);
  CHECK(p.teammates[0].offset_m == Vec2(-3.0, -4.0));
  CHECK(p.teammates[0].heading_rad == -2.0);
  CHECK(p.teammates[0].speed_mps == 1.5);
  CHECK(p.teammates[0].age_s == 0.0);
  REQUIRE(p.objects.size() == 1);
  CHECK(p.objects[0].id == 5);
  CHECK(p.objects[0].kind == cohort::runtime::Label("can"));
  CHECK(p.objects[0].colour == cohort::runtime::Label("red"));
  CHECK(p.objects[0].offset_m == Vec2(0.0, 5.0));
  CHECK(p.objects[0].radius_m == 0.25);
}

TEST_CASE("obstacles count from their edge: in range at exactly the range, out just beyond") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.obstacles.push_back({{13.5, 0.0}, 3.5});     // edge at 10: in
  w.obstacles.push_back({{0.0, -13.5}, 3.25});   // edge at 10.25: out
  w.obstacles.push_back({{-10.25, 0.0}, 0.0});   // a point at 10.25: out
  w.obstacles.push_back({{0.0, 10.0}, 0.0});     // a point at 10: in
  w.obstacles.push_back({{0.0, 1.0}, 2.0});      // the robot is inside it: in, edge -1
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(10, 0, 30))});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.obstacles.size() == 3);
  CHECK(p.obstacles[0].offset_m == Vec2(0.0, 1.0));
  CHECK(p.obstacles[1].offset_m == Vec2(13.5, 0.0));  // edge 10, before the point at 10 (index order)
  CHECK(p.obstacles[2].offset_m == Vec2(0.0, 10.0));
  CHECK(p.obstacles.dropped() == 0);
}

TEST_CASE("walls are seen at their nearest point, with radius 0, within the obstacle range") {
  WorldState w;
  w.robots.push_back(robot(1, {1.0, 1.0}));
  w.walls.push_back({{-4.0, 3.0}, {6.0, 3.0}});    // nearest point inside: (1, 3), distance 2
  w.walls.push_back({{4.0, 5.0}, {11.0, 5.0}});    // nearest point the end (4, 5), distance 5
  w.walls.push_back({{11.0, -19.0}, {11.0, 21.0}});  // (11, 1): distance 10, at the range
  w.walls.push_back({{-9.5, -20.0}, {-9.5, 20.0}});  // distance 10.5: out
  w.walls.push_back({{1.0, -2.0}, {1.0, -2.0}});   // a wall of no length: a point at distance 3
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(10, 0, 30))});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.obstacles.size() == 4);
  CHECK(p.obstacles[0].offset_m == Vec2(0.0, 2.0));
  CHECK(p.obstacles[1].offset_m == Vec2(0.0, -3.0));
  CHECK(p.obstacles[2].offset_m == Vec2(3.0, 4.0));
  CHECK(p.obstacles[3].offset_m == Vec2(10.0, 0.0));
  for (const auto& o : p.obstacles) CHECK(o.radius_m == 0.0);
}

TEST_CASE("obstacles and walls come nearest first by edge distance, circles before walls on ties") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.walls.push_back({{-5.0, 4.0}, {5.0, 4.0}});  // 4
  w.obstacles.push_back({{0.0, -9.0}, 1.0});     // 8
  w.obstacles.push_back({{6.0, 0.0}, 2.0});      // 4, ties with the wall
  w.obstacles.push_back({{-2.0, 0.0}, 0.5});     // 1.5
  w.walls.push_back({{-7.0, -5.0}, {-7.0, 5.0}});  // 7
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(20, 0, 30))});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.obstacles.size() == 5);
  CHECK(p.obstacles[0].offset_m == Vec2(-2.0, 0.0));
  CHECK(p.obstacles[1].offset_m == Vec2(6.0, 0.0));
  CHECK(p.obstacles[2].offset_m == Vec2(0.0, 4.0));
  CHECK(p.obstacles[3].offset_m == Vec2(-7.0, 0.0));
  CHECK(p.obstacles[4].offset_m == Vec2(0.0, -9.0));
}

TEST_CASE("obstacles beyond the perception's capacity are counted as dropped, the nearest kept") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  // 200 points on a spiral, at distances 1.0, 1.1, ... 20.9, added farthest first.
  for (int i = 199; i >= 0; --i) {
    const double d = 1.0 + 0.1 * i;
    w.obstacles.push_back({d * cohort::runtime::unit_vector(0.37 * i), 0.0});
  }
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(50, 0, 30))});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.obstacles.size() == kMaxObstacles);
  CHECK(p.obstacles.dropped() == 200 - kMaxObstacles);
  for (std::size_t i = 0; i < kMaxObstacles; ++i) CHECK(p.obstacles[i].offset_m.norm() == Approx(1.0 + 0.1 * static_cast<double>(i)));
}

TEST_CASE("teammates in range count from their centre: in at exactly the range, out beyond") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.robots.push_back(robot(2, {6.0, 8.0}));     // 10: in
  w.robots.push_back(robot(3, {-10.25, 0.0}));  // out
  w.robots.push_back(robot(4, {0.0, -3.0}));    // in
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(30, 10, 30)), setup(2), setup(3), setup(4)});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.teammates.size() == 2);
  CHECK(p.teammates[0].id == 4);  // nearest first
  CHECK(p.teammates[1].id == 2);
  CHECK(p.teammates[1].offset_m == Vec2(6.0, 8.0));
}

TEST_CASE("teammate range 0 without a unit reports every alive robot but the robot itself") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.robots.push_back(robot(2, {3000.0, 0.0}));
  w.robots.push_back(robot(3, {-1.0, 0.0}));
  RobotBody dead = robot(4, {2.0, 0.0});
  dead.alive = false;
  w.robots.push_back(dead);
  w.robots.push_back(robot(9, {1.0, 1.0}));  // no set-up: not sensed by anyone
  Sensors sensors(rate(10.0), std::vector{setup(1), setup(2), setup(3), setup(4)});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.teammates.size() == 2);
  CHECK(p.teammates[0].id == 3);
  CHECK(p.teammates[1].id == 2);
  CHECK(p.teammates[1].offset_m == Vec2(3000.0, 0.0));
  Perception q;
  CHECK_FALSE(sensors.sense(w, 9, q));
}

TEST_CASE("unit mates are reported at any distance and first, others only within the teammate range") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.robots.push_back(robot(2, {500.0, 0.0}));   // unit 7, far
  w.robots.push_back(robot(3, {0.0, 40.0}));    // unit 7
  w.robots.push_back(robot(4, {5.0, 0.0}));     // unit 8, near
  w.robots.push_back(robot(5, {0.0, -300.0}));  // unit 8, far
  w.robots.push_back(robot(6, {-3.0, 0.0}));    // no unit, near
  SensorConfig unlimited = ranges(30, 0, 30);
  SensorConfig ten = ranges(30, 10, 30);

  SECTION("range 0: the unit only") {
    Sensors sensors(rate(10.0), std::vector{setup(1, unlimited, 7), setup(2, {}, 7), setup(3, {}, 7), setup(4, {}, 8),
                                            setup(5, {}, 8), setup(6)});
    const Perception p = sense_once(sensors, w, 1);
    REQUIRE(p.teammates.size() == 2);
    CHECK(p.teammates[0].id == 3);
    CHECK(p.teammates[1].id == 2);
  }
  SECTION("range 10: the unit, then everybody else within 10 m") {
    Sensors sensors(rate(10.0), std::vector{setup(1, ten, 7), setup(2, {}, 7), setup(3, {}, 7), setup(4, {}, 8),
                                            setup(5, {}, 8), setup(6)});
    const Perception p = sense_once(sensors, w, 1);
    REQUIRE(p.teammates.size() == 4);
    CHECK(p.teammates[0].id == 3);
    CHECK(p.teammates[1].id == 2);
    CHECK(p.teammates[2].id == 6);
    CHECK(p.teammates[3].id == 4);
  }
}

TEST_CASE("objects count from their edge and are nearest first") {
  WorldState w;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.objects.push_back(object(10, "basket", "blue", {0.0, 12.0}, 2.0));   // edge 10: in
  w.objects.push_back(object(11, "can", "red", {-3.0, 4.0}, 0.5));       // 4.5
  w.objects.push_back(object(12, "can", "green", {10.5, 0.0}, 0.25));    // 10.25: out
  w.objects.push_back(object(13, "flag", "yellow", {0.0, -6.0}, 1.5));   // 4.5, tie: by id
  Sensors sensors(rate(10.0), std::vector{setup(1, ranges(30, 0, 10))});
  const Perception p = sense_once(sensors, w, 1);
  REQUIRE(p.objects.size() == 3);
  CHECK(p.objects[0].id == 11);
  CHECK(p.objects[1].id == 13);
  CHECK(p.objects[2].id == 10);
  CHECK(p.objects[2].kind == cohort::runtime::Label("basket"));
  CHECK(p.objects[2].colour == cohort::runtime::Label("blue"));
}

TEST_CASE("an object carried by another robot or inside a container is not reported, but a robot's own load is") {
  WorldState w;
  RobotBody one = robot(1, {0.0, 0.0});
  RobotBody two = robot(2, {2.0, 0.0});
  two.holding_object_id = 20;
  one.holding_object_id = 22;
  w.robots = {one, two};
  WorldObject carried = object(20, "can", "red", {2.0, 0.0}, 0.2);
  carried.movable = true;
  carried.carried_by = 2;
  WorldObject basket = object(21, "basket", "blue", {0.0, 5.0}, 1.0);
  basket.container = true;
  WorldObject mine = object(22, "can", "green", {0.0, 0.0}, 0.2);
  mine.carried_by = 1;
  WorldObject dropped = object(23, "can", "red", {0.0, 5.0}, 0.2);
  dropped.inside = 21;
  w.objects = {carried, basket, mine, dropped};
  Sensors sensors(rate(10.0), std::vector{setup(1), setup(2)});
  sensors.update(w);

  Perception p1, p2;
  REQUIRE(sensors.sense(w, 1, p1));
  REQUIRE(sensors.sense(w, 2, p2));
  REQUIRE(p1.objects.size() == 2);
  CHECK(p1.objects[0].id == 22);
  CHECK(p1.objects[1].id == 21);
  REQUIRE(p2.objects.size() == 2);
  CHECK(p2.objects[0].id == 20);
  CHECK(p2.objects[1].id == 21);
}

TEST_CASE("holding fields come from the robot's body and the held object's kind") {
  WorldState w;
  RobotBody one = robot(1, {0.0, 0.0});
  one.holding_object_id = 7;
  w.robots = {one, robot(2, {1.0, 0.0})};
  WorldObject can = object(7, "can", "red", {0.0, 0.0}, 0.2);
  can.carried_by = 1;
  w.objects = {object(3, "flag", "white", {9.0, 9.0}, 0.2), can};
  Sensors sensors(rate(10.0), std::vector{setup(1), setup(2)});
  sensors.update(w);
  Perception p1, p2;
  p2.holding_object_id = 99;
  p2.holding_kind = "junk";
  REQUIRE(sensors.sense(w, 1, p1));
  REQUIRE(sensors.sense(w, 2, p2));
  CHECK(p1.holding_object_id == 7);
  CHECK(p1.holding_kind == cohort::runtime::Label("can"));
  CHECK(p2.holding_object_id == -1);
  CHECK(p2.holding_kind.empty());
}

TEST_CASE("sensing leaves the mission and the operator's fields alone and refills the lists") {
  WorldState w;
  w.robots = {robot(1, {0.0, 0.0}), robot(2, {1.0, 0.0})};
  Sensors sensors(rate(10.0), std::vector{setup(1), setup(2)});
  sensors.update(w);
  Perception p;
  p.mission.step_index = 5;
  p.mission.goal_m = Vec2(3.0, 4.0);
  p.teleop.active = true;
  p.teleop.vector = Vec2(0.5, 0.0);
  for (int i = 0; i < 10; ++i) p.obstacles.push_back({});
  p.objects.push_back({});
  REQUIRE(sensors.sense(w, 1, p));
  CHECK(p.mission.step_index == 5);
  CHECK(p.mission.goal_m == Vec2(3.0, 4.0));
  CHECK(p.teleop.active);
  CHECK(p.teleop.vector == Vec2(0.5, 0.0));
  CHECK(p.obstacles.empty());
  CHECK(p.objects.empty());
  CHECK(p.teammates.size() == 1);
}

TEST_CASE("an unknown robot or an invalid set-up senses nothing and leaves the perception alone") {
  WorldState w;
  w.robots = {robot(1, {0.0, 0.0})};
  Sensors sensors(rate(10.0), std::vector{setup(1), setup(2)});
  sensors.update(w);
  Perception p;
  p.robot_id = 42;
  CHECK_FALSE(sensors.sense(w, 3, p));  // no set-up
  CHECK_FALSE(sensors.sense(w, 2, p));  // set up, not in the world
  CHECK(p.robot_id == 42);

  SensorConfig bad;
  bad.teammate_drop_rate = 2.0;
  Sensors invalid(rate(10.0), std::vector{setup(1, bad)});
  CHECK_FALSE(invalid.valid());
  CHECK(invalid.config_error() == "sensors.robot[1].teammate_drop_rate = 2: must be in [0, 1]");
  invalid.update(w);
  CHECK(invalid.updates() == 0);
  CHECK_FALSE(invalid.sense(w, 1, p));
  CHECK(p.robot_id == 42);
}

TEST_CASE("sensor configuration is validated with messages naming the parameter and value") {
  std::string error;
  CHECK(validate(SensorConfig{}, &error));
  auto fails = [&](SensorConfig c, const char* message) {
    CHECK_FALSE(validate(c, &error));
    CHECK(error == message);
  };
  SensorConfig c;
  c.obstacle_range_m = 0.0;
  fails(c, "sensor.obstacle_range_m = 0: must be > 0");
  c = {};
  c.teammate_range_m = -1.0;
  fails(c, "sensor.teammate_range_m = -1: must be >= 0");
  c = {};
  c.object_range_m = std::nan("");
  fails(c, "sensor.object_range_m = nan: must be > 0");
  c = {};
  c.position_noise_m = -0.5;
  fails(c, "sensor.position_noise_m = -0.5: must be >= 0");
  c = {};
  c.localization_noise_m = -1.0;
  fails(c, "sensor.localization_noise_m = -1: must be >= 0");
  c = {};
  c.localization_heading_noise_rad = -1.0;
  fails(c, "sensor.localization_heading_noise_rad = -1: must be >= 0");
  c = {};
  c.teammate_delay_s = -0.1;
  fails(c, "sensor.teammate_delay_s = -0.1: must be >= 0");
  c = {};
  c.teammate_drop_rate = 1.5;
  fails(c, "sensor.teammate_drop_rate = 1.5: must be in [0, 1]");
  c = {};
  c.teammate_max_age_s = 0.0;
  fails(c, "sensor.teammate_max_age_s = 0: must be > 0");
  c = {};
  c.teammate_delay_s = 7.0;
  c.teammate_max_age_s = 5.0;
  fails(c, "sensor.teammate_max_age_s = 5: must be >= teammate_delay_s (7)");
  c.teammate_max_age_s = 7.0;
  CHECK(validate(c, &error));

  std::vector<RobotSensorSetup> robots{setup(3), setup(4), setup(5)};
  CHECK(validate(SensorsConfig{}, robots, &error));
  CHECK_FALSE(validate(rate(0.0), robots, &error));
  CHECK(error == "sensors.update_rate_hz = 0: must be > 0");
  SensorsConfig g;
  g.grid_cell_m = -5.0;
  CHECK_FALSE(validate(g, robots, &error));
  CHECK(error == "sensors.grid_cell_m = -5: must be >= 0");
  g = {};
  g.max_grid_cells = 0;
  CHECK_FALSE(validate(g, robots, &error));
  CHECK(error == "sensors.max_grid_cells = 0: must be in [1, 2.14748e+09]");
  robots.push_back(setup(4));
  robots.push_back(setup(3));
  CHECK_FALSE(validate(SensorsConfig{}, robots, &error));
  CHECK(error == "sensors.robots[3].robot_id = 4: must be unique (robots[1] has it too)");
  robots = {setup(3), setup(-1)};
  CHECK_FALSE(validate(SensorsConfig{}, robots, &error));
  CHECK(error == "sensors.robots[1].robot_id = -1: must be >= 0");
  robots = {setup(3, {}, -2)};
  CHECK_FALSE(validate(SensorsConfig{}, robots, &error));
  CHECK(error == "sensors.robots[0].unit_id = -2: must be >= -1 (-1: no unit)");
  SensorConfig far;
  far.object_range_m = -3.0;
  robots = {setup(3), setup(8, far)};
  CHECK_FALSE(validate(SensorsConfig{}, robots, &error));
  CHECK(error == "sensors.robot[8].object_range_m = -3: must be > 0");
}
