#include "cohort/sim/server/roster.hpp"

#include <catch2/catch.hpp>

using namespace cohort::sim;

TEST_CASE("roster waits for every robot that is alive, and completes a tick when all answered") {
  Roster roster;
  for (int id : {0, 1, 2}) roster.expect(id);
  CHECK_FALSE(roster.all_present());
  for (int id : {0, 1, 2}) roster.on_presence(id);
  CHECK(roster.all_present());
  roster.begin_tick(1);
  CHECK(roster.on_command(0, 1));
  CHECK_FALSE(roster.on_command(1, 0));  // a late answer to the previous tick
  CHECK_FALSE(roster.on_command(7, 1));  // unknown robot
  CHECK(roster.on_command(1, 1));
  CHECK_FALSE(roster.tick_complete());
  CHECK(roster.on_command(2, 1));
  CHECK(roster.tick_complete());
}

TEST_CASE("a robot that misses ticks is unresponsive, then lost, and no longer waited for") {
  Roster roster(RosterConfig{3});
  roster.expect(0);
  roster.expect(1);
  roster.on_presence(0);
  roster.on_presence(1);
  for (std::uint64_t tick = 1; tick <= 3; ++tick) {
    roster.begin_tick(tick);
    roster.on_command(0, tick);
    CHECK_FALSE(roster.tick_complete());
    CHECK(roster.end_tick_timeout() == 1);
    CHECK(roster.find(1)->liveness == (tick < 3 ? RobotLiveness::unresponsive : RobotLiveness::lost));
  }
  CHECK(roster.find(1)->lost_reason == "no command for 3 ticks");
  CHECK(roster.find(1)->missed_ticks == 3);
  roster.begin_tick(4);
  roster.on_command(0, 4);
  CHECK(roster.tick_complete());
  CHECK_FALSE(roster.on_command(1, 4));  // lost stays lost
  CHECK(roster.count(RobotLiveness::lost) == 1);
  CHECK(roster.count(RobotLiveness::alive) == 1);
}

TEST_CASE("an unresponsive robot that answers again is alive and its miss count resets") {
  Roster roster(RosterConfig{2});
  roster.expect(5);
  roster.on_presence(5);
  roster.begin_tick(1);
  roster.end_tick_timeout();
  CHECK(roster.find(5)->liveness == RobotLiveness::unresponsive);
  roster.begin_tick(2);
  CHECK(roster.on_command(5, 2));
  CHECK(roster.find(5)->liveness == RobotLiveness::alive);
  CHECK(roster.find(5)->consecutive_misses == 0);
  roster.begin_tick(3);
  roster.end_tick_timeout();
  CHECK(roster.find(5)->liveness == RobotLiveness::unresponsive);
}

TEST_CASE("a death message loses the robot at once, a lost robot counts as present") {
  Roster roster;
  roster.expect(0);
  roster.expect(1);
  roster.on_presence(0);
  roster.on_death(1, "killed");
  CHECK(roster.all_present());
  CHECK(roster.find(1)->liveness == RobotLiveness::lost);
  CHECK(roster.find(1)->lost_reason == "killed");
  roster.on_presence(1);
  CHECK(roster.find(1)->liveness == RobotLiveness::lost);
  roster.begin_tick(1);
  roster.on_command(0, 1);
  CHECK(roster.tick_complete());
}
