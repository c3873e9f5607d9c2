#include "cohort/render/run_record.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace cohort::render;
namespace odl = cohort::odl;

namespace {

using render_test::body;

WorldState state_at(std::uint64_t tick, std::vector<RobotBody> robots) {
  WorldState w;
  w.tick = tick;
  w.time_s = 0.1 * static_cast<double>(tick);
  w.robots = std::move(robots);
  return w;
}

}  // namespace

TEST_CASE("run record config rejects a zero sampling interval and an absurd reservation") {
  std::string error;
  CHECK(validate(RunRecordConfig{}, &error));
  RunRecordConfig config;
  config.sample_every_ticks = 0;
  CHECK_FALSE(validate(config, &error));
  CHECK(error == "run_record.sample_every_ticks = 0: must be at least 1");
  config.sample_every_ticks = 1;
  CHECK(validate(config, &error));
  config.reserve_samples = 1048577;
  CHECK_FALSE(validate(config, &error));
  CHECK(error == "run_record.reserve_samples = 1048577: must be at most 1048576");
  config.reserve_samples = 1048576;
  CHECK(validate(config, &error));
}

TEST_CASE("start takes the statics, area and objects of the first state and each robot's first pose") {
  WorldState w = state_at(0, {body(3, 1.0, 2.0, 0.5), body(5, 4.0, 5.0)});
  w.obstacles = {{Vec2(10.0, 10.0), 1.5}};
  w.walls = {{Vec2(0.0, 0.0), Vec2(0.0, 20.0)}};
  w.objects.resize(1);
  w.objects[0].id = 9;
  w.objects[0].colour = "orange";
  w.area_min_m = Vec2(-1.0, -2.0);
  w.area_max_m = Vec2(30.0, 20.0);

  RunRecord record;
  CHECK_FALSE(record.has_world());
  record.start(w);
  CHECK(record.has_world());
  REQUIRE(record.obstacles().size() == 1);
  CHECK(record.obstacles()[0].radius_m == 1.5);
  REQUIRE(record.walls().size() == 1);
  CHECK(record.walls()[0].b_m == Vec2(0.0, 20.0));
  REQUIRE(record.objects().size() == 1);
  CHECK(record.objects()[0].colour.equals("orange"));
  CHECK(record.has_area());
  CHECK(record.area_min_m() == Vec2(-1.0, -2.0));
  REQUIRE(record.robots().size() == 2);
  const RobotTrack& first = record.robots()[0];
  CHECK(first.id == 3);
  CHECK(first.name == "robot 3");
  CHECK(first.radius_m == 0.4);
  REQUIRE(first.trail.size() == 1);
  CHECK(first.trail[0].position_m == Vec2(1.0, 2.0));
  CHECK(first.trail[0].heading_rad == 0.5);
  CHECK(first.trail[0].time_s == 0.0);
  CHECK(record.robots()[1].id == 5);
}

TEST_CASE("sample records at the first call and then every sample_every_ticks ticks, not between") {
  RunRecordConfig config;
  config.sample_every_ticks = 10;
  RunRecord record(config);
  std::vector<std::uint64_t> recorded;
  for (std::uint64_t tick = 3; tick <= 35; ++tick)
    if (record.sample(state_at(tick, {body(1, static_cast<double>(tick), 0.0)}))) recorded.push_back(tick);
  CHECK(recorded == std::vector<std::uint64_t>{3, 13, 23, 33});
  const RobotTrack& track = record.robots()[0];
  REQUIRE(track.trail.size() == 4);
  CHECK(track.trail[1].position_m.x() == 13.0);
  CHECK(track.trail[1].time_s == Approx(1.3));
  CHECK(record.end_time_s() == Approx(3.3));

  // Exactly at the interval boundary: 12 ticks after the last is early, 13 is due.
  RunRecord every_tick(RunRecordConfig{1, 16});
  CHECK(every_tick.sample(state_at(0, {body(1, 0, 0)})));
  CHECK_FALSE(every_tick.sample(state_at(0, {body(1, 0, 0)})));
  CHECK(every_tick.sample(state_at(1, {body(1, 0, 0)})));
}

TEST_CASE("trails are reserved up front and do not move while within the reservation") {
  RunRecordConfig config;
  config.sample_every_ticks = 1;
  config.reserve_samples = 500;
  RunRecord record(config);
  record.start(state_at(0, {body(1, 0, 0), body(2, 1, 1)}));
  const TrailSample* before = record.robots()[0].trail.data();
  CHECK(record.robots()[0].trail.capacity() >= 500);
  CHECK(record.robots()[1].trail.capacity() >= 500);
  for (std::uint64_t tick = 1; tick < 500; ++tick) record.sample(state_at(tick, {body(1, 0, 0), body(2, 1, 1)}));
  CHECK(record.robots()[0].trail.size() == 500);
  CHECK(record.robots()[0].trail.data() == before);
}

TEST_CASE("a robot first seen later gets its own track after the others, and names stick") {
  RunRecord record(RunRecordConfig{1, 8});
  record.set_robot_name(7, "Scout");
  record.start(state_at(0, {body(2, 0, 0)}));
  record.record(state_at(1, {body(2, 1, 0), body(7, 5, 5)}));
  record.set_robot_name(2, "Leader");
  REQUIRE(record.robots().size() == 2);
  // Robot 7 was named before it was seen, so its track came first.
  CHECK(record.robots()[0].id == 7);
  CHECK(record.robots()[0].name == "Scout");
  CHECK(record.robots()[0].trail.size() == 1);
  CHECK(record.robots()[0].radius_m == 0.4);
  CHECK(record.robots()[1].id == 2);
  CHECK(record.robots()[1].name == "Leader");
  CHECK(record.robots()[1].trail.size() == 2);
  REQUIRE(record.find_robot(7) != nullptr);
  CHECK(record.find_robot(7)->trail[0].position_m == Vec2(5.0, 5.0));
  CHECK(record.find_robot(4) == nullptr);
}

TEST_CASE("a robot's trail ends at the sample where it was first seen dead") {
  RunRecord record(RunRecordConfig{1, 8});
  record.start(state_at(0, {body(1, 0, 0)}));
  RobotBody dying = body(1, 2, 0);
  dying.alive = false;
  record.record(state_at(1, {dying}));
  record.record(state_at(2, {dying}));
  record.record(state_at(3, {dying}));
  const RobotTrack& track = record.robots()[0];
  CHECK(track.trail.size() == 2);
  CHECK(track.trail.back().position_m == Vec2(2.0, 0.0));
  CHECK_FALSE(track.alive);
}

TEST_CASE("finish adds the last pose once, keeps the start's statics and takes the end's objects and counts") {
  RunRecordConfig config;
  config.sample_every_ticks = 10;
  RunRecord record(config);
  WorldState start = state_at(0, {body(1, 0, 0), body(2, 0, 5)});
  start.obstacles = {{Vec2(3.0, 3.0), 1.0}};
  start.objects.resize(1);
  start.objects[0].position_m = Vec2(1.0, 1.0);
  record.start(start);

  WorldState end = state_at(7, {body(1, 8, 0, 1.0)});
  end.robots[0].obstacle_collisions = 2;
  end.robots[0].robot_collisions = 1;
  end.obstacles.clear();  // Even if the end state says otherwise, the statics are the start's.
  end.objects.resize(1);
  end.objects[0].position_m = Vec2(6.0, 1.0);
  CHECK_FALSE(record.sample(end));  // Tick 7: not yet due.
  record.finish(end);
  const RobotTrack& one = record.robots()[0];
  REQUIRE(one.trail.size() == 2);
  CHECK(one.trail.back().position_m == Vec2(8.0, 0.0));
  CHECK(one.trail.back().heading_rad == 1.0);
  CHECK(one.alive);
  CHECK(one.obstacle_collisions == 2);
  CHECK(one.robot_collisions == 1);
  // Robot 2 is missing from the last state: lost.
  CHECK_FALSE(record.robots()[1].alive);
  CHECK(record.robots()[1].trail.size() == 1);
  REQUIRE(record.obstacles().size() == 1);
  CHECK(record.objects()[0].position_m == Vec2(6.0, 1.0));

  // Finishing at a tick already recorded adds nothing.
  RunRecord again(config);
  const WorldState only = state_at(4, {body(1, 0, 0)});
  again.start(only);
  again.finish(only);
  CHECK(again.robots()[0].trail.size() == 1);
}

TEST_CASE("finish without start still gives the world's statics") {
  RunRecord record;
  WorldState w = state_at(5, {body(1, 2, 2)});
  w.obstacles = {{Vec2(1.0, 1.0), 0.5}};
  w.area_max_m = Vec2(10.0, 10.0);
  record.finish(w);
  CHECK(record.has_world());
  CHECK(record.obstacles().size() == 1);
  CHECK(record.has_area());
  CHECK(record.robots()[0].trail.size() == 1);
}
