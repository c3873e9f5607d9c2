// The teleautonomy metrics (mlab/src/experiment/teleauto_metrics.*) on world states
// made by hand: steps per FSA state, attractors delivered and when all were, the
// share of the mission area grazed, the robots penned.

#include "experiment/teleauto_metrics.hpp"

#include <catch2/catch.hpp>

#include <string>

using cohort::lcmt_sim_object;
using cohort::lcmt_sim_robot;
using cohort::lcmt_sim_state;
using namespace cohort::mlab::experiment;

namespace {

lcmt_sim_robot robot(int id, double x, double y, int state, const std::string& name) {
  lcmt_sim_robot r{};
  r.robot_id = id;
  r.pose.position_m.x = x;
  r.pose.position_m.y = y;
  r.alive = true;
  r.fsa_state = state;
  r.fsa_state_name = name;
  return r;
}

lcmt_sim_object object(int id, const std::string& kind, const std::string& colour, double x, double y, double radius,
                       int carried_by = -1, int inside = -1) {
  lcmt_sim_object o{};
  o.id = id;
  o.kind = kind;
  o.colour = colour;
  o.position_m.x = x;
  o.position_m.y = y;
  o.radius_m = radius;
  o.carried_by = carried_by;
  o.inside = inside;
  return o;
}

lcmt_sim_state state(std::int64_t tick, std::vector<lcmt_sim_robot> robots, std::vector<lcmt_sim_object> objects) {
  lcmt_sim_state s{};
  s.tick = tick;
  s.sim_time_s = 0.1 * static_cast<double>(tick);
  s.num_robots = static_cast<std::int32_t>(robots.size());
  s.robots = std::move(robots);
  s.num_objects = static_cast<std::int32_t>(objects.size());
  s.objects = std::move(objects);
  return s;
}

}  // namespace

TEST_CASE("an empty log scores zero, and no tick on which every attractor was delivered") {
  const TeleautoMetrics m = teleauto_metrics(TeleautoLog{});
  CHECK(m.ticks == 0);
  CHECK(m.robots.empty());
  CHECK(m.delivered == 0);
  CHECK(m.all_delivered_step == -1);
  CHECK(m.cells == 0);
  CHECK(m.grazed_share == 0.0);
}

TEST_CASE("the steps in each FSA state are counted per robot, and sum to the ticks it had a state") {
  TeleautoLog log;
  log.states.push_back(state(1, {robot(0, 1, 1, -1, ""), robot(1, 2, 2, 0, "Wander")}, {}));
  log.states.push_back(state(2, {robot(0, 1, 1, 0, "Wander"), robot(1, 2, 2, 1, "Acquire")}, {}));
  log.states.push_back(state(3, {robot(0, 1, 1, 0, "Wander"), robot(1, 2, 2, 1, "Acquire")}, {}));
  auto dead = robot(1, 2, 2, 1, "Acquire");
  dead.alive = false;
  log.states.push_back(state(4, {robot(0, 1, 1, 2, "Return_home"), dead}, {}));
  const TeleautoMetrics m = teleauto_metrics(log);
  CHECK(m.ticks == 4);
  REQUIRE(m.robots.size() == 2);
  CHECK(m.robots[0].robot_id == 0);
  CHECK(m.robots[0].steps == std::map<std::string, std::int64_t>{{"Wander", 2}, {"Return_home", 1}});
  CHECK(m.robots[0].total == 3);  // its first tick had no FSA state yet
  CHECK(m.robots[1].steps == std::map<std::string, std::int64_t>{{"Wander", 1}, {"Acquire", 2}});
  CHECK(m.robots[1].total == 3);  // dead on the last
}

TEST_CASE("an attractor is delivered once it is in a container and carried by no one, all_delivered_step says when all were") {
  TeleautoLog log;
  const auto home = object(0, "container", "home", 20, 40, 3);
  log.states.push_back(state(10, {}, {home, object(1, "attractor", "", 50, 50, 0.5), object(2, "attractor", "", 20, 40, 0.5, -1, 0)}));
  log.states.push_back(state(11, {}, {home, object(1, "attractor", "", 30, 40, 0.5, 1), object(2, "attractor", "", 20, 40, 0.5, -1, 0)}));
  log.states.push_back(state(12, {}, {home, object(1, "attractor", "", 20, 40, 0.5, -1, 0), object(2, "attractor", "", 20, 40, 0.5, -1, 0)}));
  log.states.push_back(state(13, {}, {home, object(1, "attractor", "", 20, 40, 0.5, -1, 0), object(2, "attractor", "", 20, 40, 0.5, -1, 0)}));
  const TeleautoMetrics m = teleauto_metrics(log);
  CHECK(m.attractors == 2);
  CHECK(m.delivered == 2);
  CHECK(m.all_delivered_step == 3);
  CHECK(m.all_delivered_s == Approx(1.2));
  log.states.pop_back();
  log.states.pop_back();
  const TeleautoMetrics before = teleauto_metrics(log);
  CHECK(before.delivered == 1);
  CHECK(before.all_delivered_step == -1);
  CHECK(before.all_delivered_s == -1.0);
}

TEST_CASE("the share grazed is the mission area's cells a live robot's centre was in") {
  TeleautoLog log;
  log.has_area = true;
  log.area_min_m = {0, 0};
  log.area_max_m = {20, 10};  // 4 x 2 cells of 5 m
  auto dead = robot(2, 17, 7, 0, "Graze");
  dead.alive = false;
  log.states.push_back(state(1, {robot(0, 1, 1, 0, "Graze"), robot(1, 6, 1, 0, "Graze"), dead}, {}));
  log.states.push_back(state(2, {robot(0, 2, 2, 0, "Graze"), robot(1, 6, 6, 0, "Graze"), dead}, {}));
  log.states.push_back(state(3, {robot(0, 25, 2, 0, "Graze"), robot(1, 6, 6, 0, "Graze"), dead}, {}));  // outside
  const TeleautoMetrics m = teleauto_metrics(log);
  CHECK(m.cells == 8);
  CHECK(m.cells_grazed == 3);
  CHECK(m.grazed_share == Approx(3.0 / 8.0));
  TeleautoScoring coarse;
  coarse.grazing_cell_m = 10;
  CHECK(teleauto_metrics(log, coarse).cells == 2);
  CHECK(teleauto_metrics(log, coarse).cells_grazed == 1);
  log.has_area = false;
  CHECK(teleauto_metrics(log).cells == 0);
}

TEST_CASE("a robot is penned when its centre is within the pen container's radius in the last state") {
  TeleautoLog log;
  const auto pen = object(0, "container", "pen", 90, 70, 10);
  const auto basket = object(1, "basket", "", 10, 10, 5);
  log.states.push_back(state(1, {robot(0, 90, 70, 0, "Roam"), robot(1, 10, 10, 0, "Roam")}, {pen, basket}));
  log.states.push_back(
      state(2, {robot(0, 85, 75, 1, "Penned"), robot(1, 10, 10, 0, "Roam"), robot(2, 99, 70, 0, "Roam")}, {pen, basket}));
  const TeleautoMetrics m = teleauto_metrics(log);
  CHECK(m.penned == 2);
  REQUIRE(m.robots.size() == 3);  // the one that appeared later too
  CHECK(m.robots[2].total == 1);
}
