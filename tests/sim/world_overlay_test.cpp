// Worlds built from the original MissionLab overlays (the corpus), read by the ODL parser.
#include "corpus.hpp"

#include "cohort/odl/parser.hpp"
#include "cohort/sim/world/world.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using cohort::runtime::Vec2;
using namespace cohort::sim;
namespace odl = cohort::odl;

namespace {

std::unique_ptr<World> world_from(const std::filesystem::path& path) {
  odl::Overlay overlay;
  cohort::support::Diagnostics diags;
  const bool parsed = odl::load_overlay(path.string(), &overlay, diags);
  INFO(diags.render());
  REQUIRE(parsed);
  std::string error;
  auto world = World::create(overlay, {}, &error);
  INFO(error);
  REQUIRE(world);
  return world;
}

}  // namespace

TEST_CASE("every corpus overlay builds a world") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(*corpus)) {
    if (entry.path().extension() != ".ovl") continue;
    INFO(entry.path().string());
    world_from(entry.path());
    ++count;
  }
  CHECK(count == 32);
}

TEST_CASE("drv.ovl: the MARC 362 boundary is walled, with the Door gap cut out of its east side") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  auto world = world_from(*corpus / "mlab-2.0_demos/drv.ovl");
  const WorldState& s = world->state();
  CHECK(s.area_min_m == Vec2(0.0, 0.0));
  CHECK(s.area_max_m == Vec2(15.0, 10.0));
  // Six boundary sides; the gap (10.5..10.9 at y 4.3, width 1.5) splits x = 10.7.
  REQUIRE(s.walls.size() == 7);
  CHECK(s.walls[0].a_m == Vec2(0.0, 6.1));
  CHECK(s.walls[0].b_m == Vec2(10.7, 6.1));
  CHECK(s.walls[1].a_m == Vec2(10.7, 6.1));
  CHECK(s.walls[1].b_m.x() == Approx(10.7));
  CHECK(s.walls[1].b_m.y() == Approx(4.3 + 0.75).margin(1e-9));
  CHECK(s.walls[2].a_m.y() == Approx(4.3 - 0.75).margin(1e-9));
  CHECK(s.walls[2].b_m == Vec2(10.7, 0.0));
  CHECK(s.obstacles.empty());

  // A robot in the room drives east through the door and out.
  RobotSpec r;
  r.id = 0;
  r.radius_m = 0.25;
  r.start.position_m = Vec2(9.0, 4.3);  // PP NearDoor.
  std::string error;
  REQUIRE(world->add_robot(r, &error));
  cohort::runtime::Command c;
  c.velocity_mps = Vec2(0.5, 0.0);
  world->set_command(0, c);
  for (int i = 0; i < 200; ++i) world->step();
  CHECK(world->robot(0)->pose.position_m.x() > 12.0);
  CHECK(world->robot(0)->obstacle_collisions == 0);
}

TEST_CASE("usability Task2 World_A: 11 fixed objects are solid, 5 cans and the container are objects") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  auto world = world_from(*corpus / "usability_demos-1997/Task2/World_A.ovl");
  const WorldState& s = world->state();
  CHECK(s.area_max_m == Vec2(21.0, 15.0));
  REQUIRE(s.objects.size() == 17);
  REQUIRE(s.obstacles.size() == 11);
  std::size_t fixed = 0, movable = 0, containers = 0;
  for (const WorldObject& o : s.objects) {
    fixed += (!o.movable && !o.container) ? 1 : 0;
    movable += o.movable ? 1 : 0;
    containers += o.container ? 1 : 0;
  }
  CHECK(fixed == 11);
  CHECK(movable == 5);
  CHECK(containers == 1);
  CHECK(s.obstacles[0].centre_m == Vec2(8.0, 7.0));
  CHECK(s.obstacles[0].radius_m == 0.8);
  CHECK(s.objects[0].colour == "DarkSeaGreen");
  CHECK(s.objects[10].kind == "object");
  CHECK(s.objects[10].colour == "orange");
  CHECK(s.objects[10].position_m == Vec2(1.0, 8.0));
  CHECK(s.objects[10].movable);
  CHECK(s.objects[16].kind == "container");
  CHECK(s.objects[16].colour == "green");
  CHECK(s.objects[16].radius_m == 0.51);
}
