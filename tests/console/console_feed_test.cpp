// What pages are fed: the scene of a plan, frames that carry only the reports that
// changed and each event once, trails that keep every robot's way.

#include "cohort/console/console_feed.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace cohort;
using console::ConsoleFeed;
using console::ConsoleFrame;
using nlohmann::json;

namespace {

mlab::Plan dogleg() {
  support::Diagnostics diags;
  mlab::Plan plan;
  REQUIRE(mlab::load_plan(std::string(COHORT_MISSIONS_DIR) + "/dogleg", &plan, diags));
  return plan;
}

mlab::RobotReport report(std::int32_t id, std::string state) {
  mlab::RobotReport r;
  r.id = id;
  r.reported = true;
  r.fsa_state = std::move(state);
  r.behaviors = {{"move_to_goal", 0.8}, {"noise", 0.1}};
  return r;
}

}  // namespace

TEST_CASE("the scene of a plan names its robots in the picture's colours, its units and its steps in words") {
  const auto plan = dogleg();
  render::WorldState world;
  world.area_max_m = {1200, 1000};
  world.obstacles.push_back({{760, 520}, 18});
  const auto j = json::parse(console::scene_json(console::scene_of(plan, world), true));
  CHECK(j["type"] == "scene");
  CHECK(j["control"] == true);
  CHECK(j["mission"] == "Dogleg");
  REQUIRE(j["robots"].size() == 4);
  CHECK(j["robots"][0]["name"] == "scouts-1-1");
  CHECK(j["robots"][0]["unit"] == "scouts-1");
  CHECK(j["robots"][0]["colour"] == "#1f5fbf");  // render's palette, first colour
  CHECK(j["units"] == json::array({"scouts", "scouts-1", "scouts-2"}));
  REQUIRE(j["steps"].size() == 6);
  CHECK(j["steps"][1]["text"] == "scouts MOVETO PP-Bend (wedge)");
  CHECK(j["world"]["obstacles"][0] == json::array({760, 520, 18}));
  CHECK(j["world"]["area"] == json::array({json::array({0, 0}), json::array({1200, 1000})}));
  CHECK(j["style"]["OBJ"] == "#be1e1e");
  bool summit = false;
  for (const auto& m : j["measures"]) summit |= m["kind"] == "OBJ" && m["name"] == "Summit" && m["size"] == 30;
  CHECK(summit);
}

TEST_CASE("a frame carries the reports that changed since the last and each event once") {
  ConsoleFeed feed;
  feed.add_event({"step_started", 0.0, 1, "mlab: step 1 started"});
  ConsoleFrame f;
  f.robots.push_back({0, {1.23456, 2.0}, true, 0.5});
  auto first = json::parse(feed.next_frame(f, {report(0, "Move"), report(1, "Wait")}));
  CHECK(first["robots"][0] == json::array({0, 1.235, 2, 0.5, 1}));
  CHECK(first["reports"].size() == 2);
  CHECK(first["reports"][0]["behaviors"][0] == json::array({"move_to_goal", 0.8}));
  REQUIRE(first["events"].size() == 1);
  CHECK(first["events"][0]["text"] == "mlab: step 1 started");
  auto second = json::parse(feed.next_frame(f, {report(0, "Move"), report(1, "Hold")}));
  REQUIRE(second["reports"].size() == 1);
  CHECK(second["reports"][0]["id"] == 1);
  CHECK(second["reports"][0]["state"] == "Hold");
  CHECK(second["events"].empty());
  // A page that opens now gets every report and the events so far.
  const auto reports = json::parse(feed.reports_json());
  CHECK(reports["reports"].size() == 2);
  CHECK(json::parse(feed.log_json())["events"].size() == 1);
}

TEST_CASE("the measured pace is mission seconds per wall second") {
  ConsoleFeed feed;
  ConsoleFrame f;
  feed.next_frame(f, {});
  f.wall_s = 1.0;
  f.time_s = 4.0;
  CHECK(json::parse(feed.next_frame(f, {}))["pace"]["measured"] == 4.0);
}

TEST_CASE("a trail takes a point once its robot has moved a step, and coarsens instead of ending") {
  console::TrailOptions options;
  options.step_m = 1.0;
  options.max_points = 8;
  ConsoleFeed feed({}, options);
  mlab::TeamView view;
  view.robots.push_back({3, {0, 0}, true, 0});
  for (int i = 0; i <= 40; ++i) {
    view.robots[0].position_m = {0.5 * i, 0};
    feed.track(view);
  }
  const auto trails = json::parse(feed.trails_json());
  const auto& points = trails["robots"]["3"];
  CHECK(points.size() <= 8);
  CHECK(points.front() == json::array({0, 0}));
  CHECK(points.back() == json::array({20, 0}));
  CHECK(feed.trail_points() == points.size());
}
