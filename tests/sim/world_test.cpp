// The Box2D world: scenes from hand-built overlays, robots, contacts, walls with
// openings, objects, determinism.
#include "cohort/sim/server/sim_state_message.hpp"
#include "cohort/sim/world/obstacle_field.hpp"
#include "cohort/sim/world/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using cohort::runtime::Action;
using cohort::runtime::Command;
using cohort::runtime::CommandMode;
using cohort::runtime::kPi;
using cohort::runtime::Vec2;
using namespace cohort::sim;
namespace odl = cohort::odl;

namespace {

odl::Measure measure(odl::MeasureKind kind, std::vector<Vec2> points, std::optional<double> size = std::nullopt,
                     int line = 1) {
  odl::Measure m;
  m.kind = kind;
  m.points = std::move(points);
  m.size = size;
  m.line = line;
  m.column = 1;
  return m;
}

odl::Measure object(Vec2 at, double radius, odl::Mobility mobility, std::string colour) {
  odl::Measure m = measure(odl::MeasureKind::object, {at}, radius);
  m.mobility = mobility;
  m.colour = std::move(colour);
  return m;
}

odl::Overlay area_overlay(double w, double h) {
  odl::Overlay o;
  o.file = "test.ovl";
  o.mission_area = Vec2(w, h);
  return o;
}

std::unique_ptr<World> make_world(const odl::Overlay& overlay, const WorldConfig& config = {}) {
  std::string error;
  auto world = World::create(overlay, config, &error);
  INFO(error);
  REQUIRE(world);
  return world;
}

RobotSpec robot_at(std::int32_t id, Vec2 at, double radius = 0.5) {
  RobotSpec spec;
  spec.id = id;
  spec.start.position_m = at;
  spec.radius_m = radius;
  return spec;
}

void add(World& world, const RobotSpec& spec) {
  std::string error;
  const bool ok = world.add_robot(spec, &error);
  INFO(error);
  REQUIRE(ok);
}

Command go(Vec2 v) {
  Command c;
  c.velocity_mps = v;
  return c;
}

Command act(Action action, std::int32_t object_id = -1) {
  Command c;
  c.action = action;
  c.action_object_id = object_id;
  return c;
}

void run(World& world, int steps) {
  for (int i = 0; i < steps; ++i) world.step();
}

// A mixed scene: a seeded field, twelve robots of all three kinds, each driven at a goal.
std::unique_ptr<World> mixed_scene(std::uint64_t field_seed) {
  auto world = make_world(area_overlay(200.0, 200.0));
  ObstacleFieldSpec spec;
  spec.area_max_m = Vec2(200.0, 200.0);
  spec.coverage_percent = 5.0;
  spec.min_radius_m = 1.0;
  spec.max_radius_m = 4.0;
  spec.seed = field_seed;
  for (int i = 0; i < 12; ++i) spec.keep_clear.push_back({Vec2(20.0 + 12.0 * i, 20.0), 3.0});
  REQUIRE(world->add_obstacles(make_obstacle_field(spec)));
  for (int i = 0; i < 12; ++i) {
    RobotSpec r = robot_at(i, Vec2(20.0 + 12.0 * i, 20.0), i % 3 == 2 ? 1.5 : 0.5);
    r.vehicle = static_cast<VehicleKind>(i % 3);
    add(*world, r);
  }
  for (int i = 0; i < 12; ++i) {
    const double angle = 2.0 * kPi * i / 12.0;
    world->set_command(i, go(Vec2(std::cos(angle), 1.0 + std::sin(angle)) * 1.5));
  }
  return world;
}

}  // namespace

TEST_CASE("the same scene stepped twice gives the same hash, a different command changes it") {
  auto a = mixed_scene(7);
  auto b = mixed_scene(7);
  CHECK(a->hash() == b->hash());
  const std::uint64_t at_start = a->hash();
  run(*a, 400);
  run(*b, 400);
  CHECK(a->hash() == b->hash());
  CHECK(a->hash() != at_start);
  CHECK(a->state().tick == 400);
  CHECK(a->state().time_s == Approx(20.0).margin(1e-12));

  auto c = mixed_scene(7);
  run(*c, 200);
  c->set_command(5, go(Vec2(-1.0, 0.0)));
  run(*c, 200);
  CHECK(c->hash() != a->hash());

  auto d = mixed_scene(8);  // Another field.
  run(*d, 400);
  CHECK(d->hash() != a->hash());
}

TEST_CASE("a robot driven into an obstacle stops at it and counts one contact") {
  odl::Overlay overlay = area_overlay(20.0, 10.0);
  overlay.measures.push_back(measure(odl::MeasureKind::obstacle, {Vec2(5.0, 0.0)}, 1.0));
  auto world = make_world(overlay);
  add(*world, robot_at(0, Vec2(0.0, 0.0)));
  world->set_command(0, go(Vec2(1.0, 0.0)));
  run(*world, 200);  // 10 s: long enough to hit and keep pushing.
  const RobotBody& r = *world->robot(0);
  CHECK(r.obstacle_collisions == 1);
  CHECK(r.robot_collisions == 0);
  CHECK(world->obstacle_collisions() == 1);
  CHECK(world->robot_collisions() == 0);
  CHECK(r.pose.position_m.x() == Approx(3.5).margin(0.02));
  CHECK(r.pose.position_m.y() == Approx(0.0).margin(1e-6));
  CHECK(r.speed_mps < 0.05);
  // Backing off and driving in again is a second contact.
  world->set_command(0, go(Vec2(-1.0, 0.0)));
  run(*world, 40);
  world->set_command(0, go(Vec2(1.0, 0.0)));
  run(*world, 100);
  CHECK(world->robot(0)->obstacle_collisions == 2);
}

TEST_CASE("two robots driven into each other count one contact each and one in all") {
  auto world = make_world(area_overlay(20.0, 10.0));
  add(*world, robot_at(0, Vec2(2.0, 5.0)));
  add(*world, robot_at(1, Vec2(8.0, 5.0)));
  add(*world, robot_at(2, Vec2(2.0, 8.0)));  // Drives alongside, touches nothing.
  world->set_command(0, go(Vec2(1.0, 0.0)));
  world->set_command(1, go(Vec2(-1.0, 0.0)));
  world->set_command(2, go(Vec2(1.0, 0.0)));
  run(*world, 200);
  CHECK(world->robot(0)->robot_collisions == 1);
  CHECK(world->robot(1)->robot_collisions == 1);
  CHECK(world->robot(2)->robot_collisions == 0);
  CHECK(world->robot(0)->obstacle_collisions == 0);
  CHECK(world->robot_collisions() == 1);
  CHECK(world->obstacle_collisions() == 0);
  const double gap = world->robot(1)->pose.position_m.x() - world->robot(0)->pose.position_m.x();
  CHECK(gap == Approx(1.0).margin(0.02));
  CHECK(world->robot(0)->pose.position_m.x() == Approx(4.5).margin(0.02));
}

TEST_CASE("a gap in a boundary lets a robot through, elsewhere the wall stops it") {
  odl::Overlay overlay = area_overlay(20.0, 20.0);
  overlay.measures.push_back(measure(odl::MeasureKind::boundary, {Vec2(10.0, 0.0), Vec2(10.0, 20.0)}));
  overlay.measures.push_back(measure(odl::MeasureKind::gap, {Vec2(9.8, 10.0), Vec2(10.2, 10.0)}, 2.0));
  auto world = make_world(overlay);
  const auto& walls = world->state().walls;
  REQUIRE(walls.size() == 2);
  CHECK(walls[0].a_m == Vec2(10.0, 0.0));
  CHECK(walls[0].b_m == Vec2(10.0, 9.0));
  CHECK(walls[1].a_m == Vec2(10.0, 11.0));
  CHECK(walls[1].b_m == Vec2(10.0, 20.0));

  add(*world, robot_at(0, Vec2(5.0, 10.0), 0.3));  // Aimed at the gap.
  add(*world, robot_at(1, Vec2(5.0, 15.0), 0.3));  // Aimed at the wall.
  world->set_command(0, go(Vec2(1.0, 0.0)));
  world->set_command(1, go(Vec2(1.0, 0.0)));
  run(*world, 240);  // 12 s at 1 m/s.
  CHECK(world->robot(0)->pose.position_m.x() > 15.0);
  CHECK(world->robot(0)->obstacle_collisions == 0);
  CHECK(world->robot(1)->pose.position_m.x() == Approx(10.0 - 0.3).margin(0.03));
  CHECK(world->robot(1)->obstacle_collisions == 1);
}

TEST_CASE("a door drawn on a room's wall cuts its own span, a hallway has two side walls") {
  odl::Overlay overlay = area_overlay(30.0, 30.0);
  overlay.measures.push_back(
      measure(odl::MeasureKind::room, {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0), Vec2(0.0, 10.0)}));
  overlay.measures.push_back(measure(odl::MeasureKind::door, {Vec2(10.0, 4.0), Vec2(10.0, 5.5)}));
  overlay.measures.push_back(measure(odl::MeasureKind::hallway, {Vec2(10.0, 4.75), Vec2(25.0, 4.75)}, 2.0));
  auto world = make_world(overlay);
  const auto& walls = world->state().walls;
  REQUIRE(walls.size() == 7);  // 3 whole room sides, the east side in two, 2 hallway sides.
  CHECK(walls[0].a_m == Vec2(0.0, 0.0));
  CHECK(walls[0].b_m == Vec2(10.0, 0.0));
  CHECK(walls[1].a_m == Vec2(10.0, 0.0));
  CHECK(walls[1].b_m.y() == Approx(4.0).margin(1e-12));
  CHECK(walls[2].a_m.y() == Approx(5.5).margin(1e-12));
  CHECK(walls[2].b_m == Vec2(10.0, 10.0));
  CHECK(walls[4].a_m == Vec2(0.0, 10.0));  // The closing side, last to first.
  CHECK(walls[4].b_m == Vec2(0.0, 0.0));
  CHECK(walls[5].a_m == Vec2(10.0, 5.75));
  CHECK(walls[5].b_m == Vec2(25.0, 5.75));
  CHECK(walls[6].a_m == Vec2(10.0, 3.75));
  CHECK(walls[6].b_m == Vec2(25.0, 3.75));

  // Out of the room, through the door and down the hallway.
  add(*world, robot_at(0, Vec2(5.0, 4.75), 0.4));
  world->set_command(0, go(Vec2(1.0, 0.0)));
  run(*world, 300);
  CHECK(world->robot(0)->pose.position_m.x() > 18.0);
  CHECK(world->robot(0)->obstacle_collisions == 0);
}

TEST_CASE("obstacles held as one body each behave as on one shared body") {
  std::uint64_t hashes[2] = {0, 0};
  for (const StaticBodies layout : {StaticBodies::one_body, StaticBodies::body_per_shape}) {
    odl::Overlay overlay = area_overlay(20.0, 10.0);
    overlay.measures.push_back(measure(odl::MeasureKind::obstacle, {Vec2(5.0, 0.0)}, 1.0));
    overlay.measures.push_back(measure(odl::MeasureKind::wall, {Vec2(0.0, 3.0), Vec2(10.0, 3.0)}));
    WorldConfig config;
    config.static_bodies = layout;
    auto world = make_world(overlay, config);
    add(*world, robot_at(0, Vec2(0.0, 0.0)));
    add(*world, robot_at(1, Vec2(0.0, 1.5)));
    world->set_command(0, go(Vec2(1.0, 0.0)));
    world->set_command(1, go(Vec2(0.3, 1.0)));
    run(*world, 200);
    CHECK(world->robot(0)->obstacle_collisions == 1);
    CHECK(world->robot(1)->obstacle_collisions == 1);
    CHECK(world->robot(1)->pose.position_m.y() == Approx(3.0 - 0.5).margin(0.03));
    hashes[layout == StaticBodies::one_body ? 0 : 1] = world->hash();
  }
  CHECK(hashes[0] == hashes[1]);
}

TEST_CASE("continuous collision keeps a fast robot from passing through a thin wall") {
  for (const bool continuous : {true, false}) {
    odl::Overlay overlay = area_overlay(100.0, 10.0);
    overlay.measures.push_back(measure(odl::MeasureKind::wall, {Vec2(50.0, 0.0), Vec2(50.0, 10.0)}));
    WorldConfig config;
    config.continuous_physics = continuous;
    auto world = make_world(overlay, config);
    RobotSpec fast = robot_at(0, Vec2(10.0, 5.0), 0.1);
    fast.holonomic.max_speed_mps = 30.0;  // 1.5 m per step, 7.5 radii.
    fast.holonomic.max_accel_mps2 = 1000.0;
    add(*world, fast);
    world->set_command(0, go(Vec2(30.0, 0.0)));
    run(*world, 60);
    INFO("continuous_physics = " << continuous);
    if (continuous) {
      CHECK(world->robot(0)->pose.position_m.x() < 50.0);
      CHECK(world->robot(0)->obstacle_collisions >= 1);
    } else {
      CHECK(world->robot(0)->pose.position_m.x() > 50.0);  // Why it is on by default.
    }
  }
}

TEST_CASE("a robot picks up the nearest free object in reach, carries it and drops it into a basket") {
  odl::Overlay overlay = area_overlay(20.0, 10.0);
  overlay.measures.push_back(object(Vec2(2.0, 5.0), 0.2, odl::Mobility::movable, "orange"));    // id 0
  overlay.measures.push_back(object(Vec2(1.0, 7.0), 0.2, odl::Mobility::movable, "orange"));    // id 1
  overlay.measures.push_back(measure(odl::MeasureKind::basket, {Vec2(8.0, 5.0)}, 0.6));         // id 2
  auto world = make_world(overlay);
  add(*world, robot_at(4, Vec2(0.0, 5.0)));

  // Object 0's edge is 1.3 m from the robot's edge: out of reach.
  world->set_command(4, act(Action::pick_up));
  world->step();
  CHECK(world->robot(4)->holding_object_id == -1);

  world->set_command(4, go(Vec2(1.0, 0.0)));
  run(*world, 30);  // About 1 m: now about 0.3 m edge to edge (object 1 is 1.3 m away).
  world->set_command(4, act(Action::pick_up));
  world->step();
  const WorldState& s = world->state();
  CHECK(world->robot(4)->holding_object_id == 0);
  CHECK(s.objects[0].carried_by == 4);
  CHECK(s.objects[1].carried_by == -1);

  world->set_command(4, go(Vec2(1.0, 0.0)));
  run(*world, 140);  // About 7 m further: over the basket.
  CHECK(s.objects[0].position_m == world->robot(4)->pose.position_m);
  CHECK((s.objects[0].position_m - s.objects[2].position_m).norm() < 0.6);
  world->set_command(4, act(Action::drop));
  world->step();
  CHECK(world->robot(4)->holding_object_id == -1);
  CHECK(s.objects[0].carried_by == -1);
  CHECK(s.objects[0].inside == 2);
  const Vec2 dropped_at = s.objects[0].position_m;

  // In the basket it can no longer be picked up, and it stays put.
  world->set_command(4, act(Action::pick_up));
  world->step();
  CHECK(world->robot(4)->holding_object_id == -1);
  world->set_command(4, go(Vec2(-1.0, 0.0)));
  run(*world, 20);
  CHECK(s.objects[0].position_m == dropped_at);
}

TEST_CASE("pick-up reach is edge to edge and inclusive at exactly reach_m") {
  for (const double extra : {0.0, 1.0 / 1048576.0}) {
    odl::Overlay overlay = area_overlay(10.0, 10.0);
    overlay.measures.push_back(object(Vec2(1.25 + extra, 0.0), 0.25, odl::Mobility::movable, "red"));
    auto world = make_world(overlay);
    add(*world, robot_at(0, Vec2(0.0, 0.0)));
    world->set_command(0, act(Action::pick_up));
    world->step();
    CHECK(world->robot(0)->holding_object_id == (extra == 0.0 ? 0 : -1));
  }
}

TEST_CASE("a named pick-up takes that object only, and a drop outside a container leaves it pickable") {
  odl::Overlay overlay = area_overlay(10.0, 10.0);
  overlay.measures.push_back(object(Vec2(0.8, 0.0), 0.1, odl::Mobility::movable, "red"));     // id 0, nearer
  overlay.measures.push_back(object(Vec2(0.0, 0.9), 0.1, odl::Mobility::movable, "blue"));    // id 1
  overlay.measures.push_back(object(Vec2(-0.8, 0.0), 0.1, odl::Mobility::fixed, "black"));    // id 2, fixed
  auto world = make_world(overlay);
  add(*world, robot_at(0, Vec2(0.0, 0.0)));
  world->set_command(0, act(Action::pick_up, 2));  // Fixed: refused.
  world->step();
  CHECK(world->robot(0)->holding_object_id == -1);
  world->set_command(0, act(Action::pick_up, 1));
  world->step();
  CHECK(world->robot(0)->holding_object_id == 1);
  world->set_command(0, act(Action::drop));
  world->step();
  CHECK(world->state().objects[1].inside == -1);
  CHECK(world->state().objects[1].carried_by == -1);
  world->set_command(0, act(Action::pick_up));
  world->step();
  CHECK(world->robot(0)->holding_object_id == 1);  // Dropped at the robot's centre: now the nearest.
}

TEST_CASE("overlay objects become obstacles and objects by kind") {
  odl::Overlay overlay = area_overlay(20.0, 20.0);
  overlay.measures.push_back(measure(odl::MeasureKind::obstacle, {Vec2(1.0, 2.0)}, 0.5));
  overlay.measures.push_back(object(Vec2(3.0, 4.0), 0.8, odl::Mobility::fixed, "DarkSeaGreen"));
  overlay.measures.push_back(object(Vec2(5.0, 6.0), 0.5, odl::Mobility::movable, "orange"));
  overlay.measures.push_back(object(Vec2(8.0, 1.0), 0.51, odl::Mobility::container, "green"));
  odl::Measure basket = measure(odl::MeasureKind::basket, {Vec2(9.0, 9.0)}, 1.0);
  basket.colour = "blue";
  overlay.measures.push_back(basket);
  overlay.measures.push_back(measure(odl::MeasureKind::attractor, {Vec2(12.0, 12.0)}, 0.3));
  overlay.measures.push_back(measure(odl::MeasureKind::pp, {Vec2(15.0, 15.0)}, 2.0));
  auto world = make_world(overlay);
  const WorldState& s = world->state();
  REQUIRE(s.obstacles.size() == 2);
  CHECK(s.obstacles[0].centre_m == Vec2(1.0, 2.0));
  CHECK(s.obstacles[1].centre_m == Vec2(3.0, 4.0));
  CHECK(s.obstacles[1].radius_m == 0.8);
  REQUIRE(s.objects.size() == 5);
  CHECK(s.objects[0].kind == "object");
  CHECK(s.objects[0].colour == "darkseagreen");
  CHECK_FALSE(s.objects[0].movable);
  CHECK(s.objects[1].kind == "object");
  CHECK(s.objects[1].movable);
  CHECK(s.objects[2].kind == "container");
  CHECK(s.objects[2].container);
  CHECK(s.objects[3].kind == "basket");
  CHECK(s.objects[3].colour == "blue");
  CHECK(s.objects[3].container);
  CHECK(s.objects[4].kind == "attractor");
  CHECK(s.objects[4].movable);
  for (std::size_t i = 0; i < s.objects.size(); ++i) CHECK(s.objects[i].id == static_cast<std::int32_t>(i));
  CHECK(s.area_min_m == Vec2(0.0, 0.0));
  CHECK(s.area_max_m == Vec2(20.0, 20.0));
  // The fixed object is solid; the movable one is not.
  add(*world, robot_at(0, Vec2(5.0, 6.0)));
  std::string error;
  CHECK_FALSE(world->add_robot(robot_at(1, Vec2(3.5, 4.0)), &error));
  CHECK(error == "robot[1]: start (3.5, 4) radius 0.5 overlaps an obstacle at (3, 4) radius 0.8");
}

TEST_CASE("without MISSION-AREA the area is the overlay's extent") {
  odl::Overlay overlay;
  overlay.measures.push_back(measure(odl::MeasureKind::pp, {Vec2(-5.0, 2.0)}, 1.0));
  overlay.measures.push_back(measure(odl::MeasureKind::wall, {Vec2(0.0, 0.0), Vec2(30.0, 12.0)}));
  auto world = make_world(overlay);
  CHECK(world->state().area_min_m == Vec2(-6.0, 0.0));
  CHECK(world->state().area_max_m == Vec2(30.0, 12.0));
  auto empty = make_world(odl::Overlay{});
  CHECK(empty->state().area_min_m == Vec2::Zero());
  CHECK(empty->state().area_max_m == Vec2::Zero());
}

TEST_CASE("a non-finite command is taken as stop and counted") {
  auto world = make_world(area_overlay(10.0, 10.0));
  add(*world, robot_at(0, Vec2(5.0, 5.0)));
  CHECK(world->set_command(0, go(Vec2(std::nan(""), 0.0))));
  run(*world, 10);
  CHECK(world->robot(0)->pose.position_m == Vec2(5.0, 5.0));
  CHECK(world->non_finite_commands() == 1);
  CHECK(world->non_finite_commands(0) == 1);
  Command c;
  c.mode = CommandMode::steer_speed;
  c.speed_mps = std::numeric_limits<double>::infinity();
  world->set_command(0, c);
  CHECK(world->non_finite_commands() == 2);
  // The unused half of a command may be anything.
  Command unused = go(Vec2(1.0, 0.0));
  unused.steer_rad = std::nan("");
  world->set_command(0, unused);
  run(*world, 20);
  CHECK(world->non_finite_commands() == 2);
  CHECK(world->robot(0)->pose.position_m.x() > 5.3);
}

TEST_CASE("a removed robot is marked dead, loses its body and drops what it carried") {
  odl::Overlay overlay = area_overlay(20.0, 10.0);
  overlay.measures.push_back(object(Vec2(1.0, 5.0), 0.2, odl::Mobility::movable, "orange"));
  auto world = make_world(overlay);
  add(*world, robot_at(0, Vec2(0.5, 5.0)));
  add(*world, robot_at(1, Vec2(6.0, 5.0)));
  world->set_command(0, act(Action::pick_up));
  world->step();
  REQUIRE(world->robot(0)->holding_object_id == 0);
  CHECK(world->remove_robot(0));
  CHECK_FALSE(world->remove_robot(0));
  CHECK_FALSE(world->remove_robot(9));
  CHECK_FALSE(world->robot(0)->alive);
  CHECK(world->robot(0)->holding_object_id == -1);
  CHECK(world->state().objects[0].carried_by == -1);
  CHECK_FALSE(world->set_command(0, go(Vec2(1.0, 0.0))));
  // Robot 1 drives through where robot 0 stood without touching anything.
  world->set_command(1, go(Vec2(-1.0, 0.0)));
  run(*world, 160);
  CHECK(world->robot(1)->pose.position_m.x() < 0.0);
  CHECK(world->robot_collisions() == 0);
  const Vec2 dead_at = world->robot(0)->pose.position_m;
  CHECK(dead_at == Vec2(0.5, 5.0));
}

TEST_CASE("world and robot settings are refused with messages naming the parameter") {
  std::string error;
  WorldConfig config;
  config.physics_rate_hz = 0.0;
  CHECK(World::create(odl::Overlay{}, config, &error) == nullptr);
  CHECK(error == "world.physics_rate_hz = 0: must be > 0");
  config = {};
  config.velocity_iterations = 0;
  CHECK_FALSE(validate(config, &error));
  CHECK(error == "world.velocity_iterations = 0: must be >= 1");

  odl::Overlay overlay = area_overlay(30.0, 30.0);
  overlay.measures.push_back(measure(odl::MeasureKind::obstacle, {Vec2(10.0, 10.0)}, 1.0));
  overlay.measures.push_back(measure(odl::MeasureKind::wall, {Vec2(20.0, 0.0), Vec2(20.0, 30.0)}));
  auto world = make_world(overlay);
  add(*world, robot_at(1, Vec2(2.0, 2.0)));
  CHECK_FALSE(world->add_robot(robot_at(1, Vec2(5.0, 5.0)), &error));
  CHECK(error == "robot[1].id = 1: already in the world");
  CHECK_FALSE(world->add_robot(robot_at(-1, Vec2(5.0, 5.0)), &error));
  CHECK(error == "robot.id = -1: must be >= 0");
  CHECK_FALSE(world->add_robot(robot_at(2, Vec2(5.0, 5.0), 0.0), &error));
  CHECK(error == "robot[2].radius_m = 0: must be > 0");
  RobotSpec bad = robot_at(2, Vec2(5.0, 5.0));
  bad.holonomic.max_accel_mps2 = 0.0;
  CHECK_FALSE(world->add_robot(bad, &error));
  CHECK(error == "robot[2]: holonomic.max_accel_mps2 = 0: must be > 0");
  bad = robot_at(2, Vec2(5.0, 5.0));
  bad.holonomic.max_speed_mps = 50.0;
  CHECK_FALSE(world->add_robot(bad, &error));
  CHECK(error == "robot[2]: holonomic.max_speed_mps = 50: must be at most 40 (Box2D moves a body at most 2 m per "
                 "step at 20 Hz)");
  bad = robot_at(2, Vec2(5.0, 5.0));
  bad.start.heading_rad = std::numeric_limits<double>::infinity();
  CHECK_FALSE(world->add_robot(bad, &error));
  CHECK(error == "robot[2].start.heading_rad = inf: must be finite");
  CHECK_FALSE(world->add_robot(robot_at(3, Vec2(10.8, 10.0)), &error));
  CHECK(error == "robot[3]: start (10.8, 10) radius 0.5 overlaps an obstacle at (10, 10) radius 1");
  CHECK_FALSE(world->add_robot(robot_at(3, Vec2(19.7, 12.0)), &error));
  CHECK(error == "robot[3]: start (19.7, 12) radius 0.5 overlaps a wall from (20, 0) to (20, 30)");
  CHECK_FALSE(world->add_robot(robot_at(3, Vec2(2.5, 2.8)), &error));
  CHECK(error == "robot[3]: start (2.5, 2.8) radius 0.5 overlaps robot 1 at (2, 2)");
  CHECK(world->state().robots.size() == 1);
  add(*world, robot_at(3, Vec2(3.0, 3.0)));  // Clear of all of them.

  const CircleObstacle obstacles[] = {{Vec2(1.0, 1.0), 1.0}, {Vec2(2.0, 2.0), 0.0}};
  CHECK_FALSE(world->add_obstacles(obstacles, &error));
  CHECK(error == "obstacles[1].radius_m = 0: must be > 0");
  CHECK(world->state().obstacles.size() == 1);
}

TEST_CASE("overlay measures that cannot be built are refused at their line") {
  std::string error;
  odl::Overlay overlay = area_overlay(10.0, 10.0);
  overlay.measures.push_back(measure(odl::MeasureKind::obstacle, {Vec2(1.0, 1.0)}, std::nullopt, 3));
  CHECK(World::create(overlay, {}, &error) == nullptr);
  CHECK(error == "test.ovl:3:1: error: OBSTACLE needs a radius");
  overlay.measures.back().size = -1.0;
  CHECK(World::create(overlay, {}, &error) == nullptr);
  CHECK(error == "test.ovl:3:1: error: OBSTACLE needs a radius > 0 (got -1)");
  overlay.measures.back() = measure(odl::MeasureKind::wall, {Vec2(1.0, 1.0)}, std::nullopt, 4);
  CHECK(World::create(overlay, {}, &error) == nullptr);
  CHECK(error == "test.ovl:4:1: error: WALL needs at least 2 points (got 1)");
  overlay.measures.back() = measure(odl::MeasureKind::hallway, {Vec2(1.0, 1.0), Vec2(5.0, 1.0)}, std::nullopt, 5);
  overlay.measures.back().name = "Main";
  CHECK(World::create(overlay, {}, &error) == nullptr);
  CHECK(error == "test.ovl:5:1: error: HALLWAY Main needs a width");
  overlay.mission_area = Vec2(0.0, 10.0);
  overlay.measures.clear();
  CHECK(World::create(overlay, {}, &error) == nullptr);
  CHECK(error == "test.ovl: error: MISSION-AREA must be positive (got 0 10)");
}

TEST_CASE("ackermann and synchro robots drive in the world as their models do in free space") {
  auto world = make_world(area_overlay(100.0, 100.0));
  RobotSpec hummer = robot_at(0, Vec2(10.0, 50.0), 2.0);
  hummer.vehicle = VehicleKind::ackermann;
  add(*world, hummer);
  RobotSpec nomad = robot_at(1, Vec2(10.0, 10.0), 0.25);
  nomad.vehicle = VehicleKind::synchro;
  add(*world, nomad);
  Command steer;
  steer.mode = CommandMode::steer_speed;
  steer.steer_rad = 0.2;
  steer.speed_mps = 3.0;
  world->set_command(0, steer);
  world->set_command(1, go(Vec2(0.0, 0.5)));

  const AckermannModel ackermann;
  const SynchroModel synchro;
  VehicleState a, s;
  a.pose.position_m = Vec2(10.0, 50.0);
  s.pose.position_m = Vec2(10.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    world->step();
    a = ackermann.step(a, steer, world->dt_s());
    s = synchro.step(s, go(Vec2(0.0, 0.5)), world->dt_s());
  }
  // Box2D holds positions in float: the paths agree to float precision.
  CHECK((world->robot(0)->pose.position_m - a.pose.position_m).norm() < 1e-3);
  CHECK(world->robot(0)->pose.heading_rad == Approx(a.pose.heading_rad).margin(1e-9));
  CHECK(world->robot(0)->steer_rad == a.steer_rad);
  CHECK((world->robot(1)->pose.position_m - s.pose.position_m).norm() < 1e-3);
  CHECK(world->robot(1)->pose.heading_rad == Approx(kPi / 2.0).margin(1e-9));
  CHECK(world->robot(1)->speed_mps == 0.5);
  CHECK(world->vehicle_state(0)->throttle > 0.0);
}

TEST_CASE("circle obstacles far from a robot's start, or added after it, stop it as any other") {
  auto world = make_world(area_overlay(200.0, 20.0));
  const CircleObstacle far[] = {{Vec2(60.0, 5.0), 1.0}};
  REQUIRE(world->add_obstacles(far));
  add(*world, robot_at(0, Vec2(10.0, 5.0)));
  add(*world, robot_at(1, Vec2(10.0, 15.0)));
  // Added with the robots already in the world: 3 m ahead of robot 1.
  const CircleObstacle late[] = {{Vec2(14.5, 15.0), 1.0}};
  REQUIRE(world->add_obstacles(late));
  world->set_command(0, go(Vec2(1.0, 0.0)));  // the default top speed
  world->set_command(1, go(Vec2(1.0, 0.0)));
  run(*world, 1400);  // 70 s: robot 0 covers the 48.5 m in 48.5 s
  CHECK(world->robot(0)->obstacle_collisions == 1);
  CHECK(world->robot(0)->pose.position_m.x() == Approx(60.0 - 1.5).margin(0.03));
  CHECK(world->robot(1)->obstacle_collisions == 1);
  CHECK(world->robot(1)->pose.position_m.x() == Approx(14.5 - 1.5).margin(0.03));
}

TEST_CASE("a robot at Box2D's top speed meets a small circle obstacle far ahead") {
  auto world = make_world(area_overlay(200.0, 10.0));
  const CircleObstacle post[] = {{Vec2(150.0, 5.0), 0.2}};
  REQUIRE(world->add_obstacles(post));
  RobotSpec fast = robot_at(0, Vec2(10.0, 5.0), 0.1);
  fast.holonomic.max_speed_mps = 40.0;  // 2 m per step, Box2D's limit: 10 radii.
  fast.holonomic.max_accel_mps2 = 1000.0;
  add(*world, fast);
  world->set_command(0, go(Vec2(40.0, 0.0)));
  run(*world, 100);
  CHECK(world->robot(0)->obstacle_collisions >= 1);
  CHECK(world->robot(0)->pose.position_m.x() < 150.0);
}

TEST_CASE("a start overlapping a circle obstacle of a field is refused wherever it is") {
  auto world = make_world(area_overlay(500.0, 500.0));
  const CircleObstacle field[] = {{Vec2(50.0, 50.0), 2.0}, {Vec2(400.0, 420.0), 3.0}};
  REQUIRE(world->add_obstacles(field));
  std::string error;
  CHECK_FALSE(world->add_robot(robot_at(0, Vec2(402.0, 421.0)), &error));
  CHECK(error == "robot[0]: start (402, 421) radius 0.5 overlaps an obstacle at (400, 420) radius 3");
  add(*world, robot_at(0, Vec2(405.0, 420.0)));  // Clear of it.
  CHECK(world->state().robots.size() == 1);
}

TEST_CASE("the world's state message carries each robot's FSA state from its command and every object's place") {
  odl::Overlay overlay = area_overlay(20.0, 10.0);
  overlay.measures.push_back(object(Vec2(1.2, 5.0), 0.2, odl::Mobility::movable, "red"));  // id 0, in reach
  overlay.measures.push_back(measure(odl::MeasureKind::basket, {Vec2(8.0, 5.0)}, 0.6));     // id 1
  auto world = make_world(overlay);
  add(*world, robot_at(0, Vec2(0.0, 5.0)));
  add(*world, robot_at(1, Vec2(5.0, 2.0)));
  cohort::lcmt_sim_state m;
  to_message(world->state(), m);
  REQUIRE(m.robots.size() == 2);
  CHECK(m.robots[0].fsa_state == -1);  // no command yet
  CHECK(m.robots[0].fsa_state_name == "");

  Command c = act(Action::pick_up);
  c.fsa_state = 2;
  c.fsa_state_name = "Pick_up_can";
  world->set_command(0, c);
  world->step();
  to_message(world->state(), m);
  CHECK(m.robots[0].fsa_state == 2);
  CHECK(m.robots[0].fsa_state_name == "Pick_up_can");
  CHECK(m.robots[1].fsa_state == -1);
  REQUIRE(m.num_objects == 2);
  REQUIRE(m.objects.size() == 2);
  CHECK(m.objects[0].id == 0);
  CHECK(m.objects[0].kind == "object");
  CHECK(m.objects[0].colour == "red");
  CHECK(m.objects[0].carried_by == 0);
  CHECK(m.objects[0].inside == -1);
  CHECK(m.objects[0].position_m.x == world->state().objects[0].position_m.x());
  CHECK(m.objects[1].kind == "basket");
  CHECK(m.objects[1].radius_m == 0.6);
  CHECK(m.objects[1].position_m.x == 8.0);
}
