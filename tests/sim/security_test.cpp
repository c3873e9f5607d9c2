// Only the team's operator commands the team (docs/security.md), end to end: the
// simulation server and four formation_robot processes in lockstep over LCM on
// loopback, and a console that sends the team its mission steps. An attacker on the
// same LCM, without the team key, sends an unsigned teleautonomy vector, a parameter
// change signed with another key and a copy of a mission step the console sent. With
// the key every one is refused and counted, and the trajectory is the one of a run
// without them; without a key the same messages (unsigned, as anyone can send them)
// change it, as they always did.

#include "child_process.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/support/diagnostic.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_teleautonomy.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

using namespace cohort;
using cohort::test::ChildProcess;
namespace rl = cohort::runtime::lcm;

namespace {

constexpr int kSeed = 11;
constexpr int kTicks = 400;
constexpr int kRobots = 4;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_sec_" + name + "_" + std::to_string(getpid()))).string();
}

// The team's key, in a file the robot processes read.
struct KeyFile {
  rl::TeamKey key;
  std::string path = temp_path("team.key");
  KeyFile() {
    std::string error;
    REQUIRE(rl::generate_team_key(&key, &error));
    std::filesystem::remove(path);
    REQUIRE(rl::write_team_key(path, key, false, &error) == rl::TeamKeyError::none);
  }
  ~KeyFile() { std::filesystem::remove(path); }
};

// Every message on one channel, byte for byte, as anyone on the LCM can copy them.
struct Tap {
  std::vector<std::vector<std::uint8_t>> messages;
  void on(const ::lcm::ReceiveBuffer* rb, const std::string&) {
    const auto* p = static_cast<const std::uint8_t*>(rb->data);
    messages.emplace_back(p, p + rb->data_size);
  }
};

// The latest status of each robot.
struct Statuses {
  std::map<std::int32_t, lcmt_robot_status> latest;
  void on(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_robot_status* m) { latest[m->robot_id] = *m; }
};

struct Outcome {
  std::uint64_t hash = 0;
  rl::AuthCounts server;                  // what the simulation server refused
  std::map<std::int32_t, lcmt_auth_stats> robots;  // what each robot reports it refused
  std::uint64_t missions = 0;
};

runtime::MissionStep step_to(std::int32_t index, const runtime::Vec2& goal) {
  runtime::MissionStep s;
  s.step_index = index;
  s.command = runtime::MissionCommand::moveto;
  s.has_goal = true;
  s.goal_m = goal;
  s.formation = runtime::FormationShape::wedge;
  for (std::int32_t id = 0; id < kRobots; ++id) s.unit_members.push_back(id);
  return s;
}

// Spins `server` until `done` or five seconds; whether `done` came.
bool spin_until(sim::LcmServer& server, const std::function<bool()>& done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done() && std::chrono::steady_clock::now() < until) server.spin(10);
  return done();
}

// One run of kTicks ticks; `key` null: no team key anywhere. With `attack`, the
// attacker's three messages go out at fixed ticks.
Outcome run(int port, const KeyFile* key, bool attack) {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
  odl::Overlay overlay;
  support::Diagnostics diagnostics;
  REQUIRE(odl::load_overlay(std::string(COHORT_MISSIONS_DIR) + "/dogleg.ovl", &overlay, diagnostics));
  sim::ScenarioOptions scenario;
  scenario.start = "AA-Staging";
  scenario.goal = "PP-Bend";
  scenario.seed = kSeed;
  std::string error;
  const auto config = sim::make_scenario(overlay, scenario, &error);
  REQUIRE(config);
  auto simulation = sim::Simulation::create(overlay, *config, &error);
  REQUIRE(simulation);
  sim::LcmServerConfig sc;
  sc.lcm_url = url;
  sc.wait_births_s = 20.0;
  sc.team_key = key ? &key->key : nullptr;
  auto server = sim::LcmServer::create(*simulation, sc, &error);
  REQUIRE(server);

  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < kRobots; ++id) {
    std::vector<std::string> argv{FORMATION_ROBOT_PATH, "--id", std::to_string(id), "--lcm-url", url, "--seed",
                                  std::to_string(kSeed + id)};
    if (key) argv.insert(argv.end(), {"--team-key", key->path});
    robots.push_back(std::make_unique<ChildProcess>(argv, temp_path("robot" + std::to_string(id) + "_" +
                                                                    std::to_string(port))));
  }
  std::atomic<bool> stop{false};
  REQUIRE(server->wait_for_births(stop));

  // The console, and what anyone listening copies of its mission steps.
  ::lcm::LCM console(url);
  REQUIRE(console.good());
  rl::CommandSender commands(console, key ? &key->key : nullptr, "console");
  Tap copied;
  console.subscribe(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::mission), &Tap::on, &copied);
  Statuses statuses;
  console.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)), &Statuses::on, &statuses);
  // The attacker: no key, or another one.
  rl::TeamKey other;
  REQUIRE(rl::generate_team_key(&other, &error));
  rl::CommandSender forger(console, key ? &other : nullptr, "attacker");

  const runtime::Vec2 start = simulation->state().robots[0].pose.position_m;
  auto send_step = [&](const runtime::MissionStep& step) {
    lcmt_mission_step m;
    for (std::int32_t id = 0; id < kRobots; ++id) {
      rl::to_message(step, m);
      m.unit_name = "alpha";
      REQUIRE(commands.publish(lcmtypes::robot_channel(id, lcmtypes::RobotChannel::mission), m));
    }
  };
  const auto auth = [&] { return server->stats().auth; };
  for (int tick = 0; tick < kTicks; ++tick) {
    if (tick == 0 || tick == 150) {
      const std::uint64_t before = server->stats().missions;
      send_step(tick == 0 ? step_to(1, start + runtime::Vec2(300, 0)) : step_to(2, start + runtime::Vec2(300, 250)));
      REQUIRE(spin_until(*server, [&] { return server->stats().missions == before + kRobots; }));
    }
    if (attack && tick == 50) {
      // The joystick pushed south, unsigned.
      lcmt_teleautonomy t{};
      t.unit_name = "alpha";
      t.active = true;
      t.direction.y = -1.0;
      t.magnitude = 1.0;
      console.publish(lcmtypes::team_channel("alpha", lcmtypes::TeamChannel::teleop), &t);
      if (key) REQUIRE(spin_until(*server, [&] { return auth().unsigned_refused == 1; }));
      else server->spin(100);
    }
    if (attack && tick == 80) {
      // The robots slowed to a crawl, signed with the attacker's own key.
      lcmt_parameter_change c{};
      c.target_robot_id = lcmt_parameter_change::ALL_ROBOTS;
      c.kind = lcmt_parameter_change::KIND_KEY_VALUE;
      c.key = "base_velocity";
      c.value = 0.5;
      REQUIRE(forger.publish(std::string(lcmtypes::kParamsChannel), c));
      server->spin(100);
    }
    if (attack && tick == 250) {
      // The first step sent again, as it was copied off the wire: back to the first goal.
      REQUIRE(!copied.messages.empty());
      const auto& first = copied.messages.front();
      const std::uint64_t before = server->stats().missions;
      console.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::mission), first.data(),
                      static_cast<unsigned>(first.size()));
      if (key) REQUIRE(spin_until(*server, [&] { return auth().replayed == 1; }));
      else REQUIRE(spin_until(*server, [&] { return server->stats().missions == before + 1; }));
    }
    REQUIRE(server->tick());
    while (console.handleTimeout(0) > 0) {
    }
  }
  Outcome o;
  o.hash = simulation->metrics().trajectory_hash;
  o.server = server->stats().auth;
  o.missions = server->stats().missions;
  // What the robots say they refused: a status of each that has seen the forgery.
  const auto reported = [&] {
    if (statuses.latest.size() < static_cast<std::size_t>(kRobots)) return false;
    for (const auto& [id, s] : statuses.latest)
      if (key && attack && s.auth.forged < 1) return false;
    return true;
  };
  for (const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
       !reported() && std::chrono::steady_clock::now() < until;)
    console.handleTimeout(50);
  for (const auto& [id, s] : statuses.latest) o.robots[id] = s.auth;
  server->publish_quit();
  for (auto& r : robots) CHECK(r->wait(std::chrono::seconds(10)) == 0);
  return o;
}

}  // namespace

TEST_CASE("with a team key an unsigned joystick, a forged parameter change and a replayed step are refused, counted "
          "and change nothing, and without one they steer the team as they always did") {
  KeyFile key;
  const Outcome clean = run(7761, nullptr, false);
  const Outcome keyed = run(7762, &key, false);
  const Outcome attacked = run(7763, &key, true);
  const Outcome open = run(7764, nullptr, true);
  // A key changes nothing of the run: the same steps, the same trajectory.
  CHECK(keyed.hash == clean.hash);
  CHECK(keyed.missions == clean.missions);
  CHECK(keyed.server == rl::AuthCounts{2 * kRobots, 0, 0, 0});
  CHECK(clean.server == rl::AuthCounts{});
  // Under attack with the key: the trajectory of the run without the attack.
  CHECK(attacked.hash == clean.hash);
  CHECK(attacked.missions == clean.missions);
  CHECK(attacked.server.accepted == 2 * kRobots);
  CHECK(attacked.server.unsigned_refused == 1);  // the joystick
  CHECK(attacked.server.replayed == 1);          // the copied step
  CHECK(attacked.server.forged == 0);            // the parameter change is not the server's
  REQUIRE(attacked.robots.size() == static_cast<std::size_t>(kRobots));
  for (const auto& [id, a] : attacked.robots) {
    INFO("robot " << id);
    CHECK(a.forged == 1);  // the parameter change, signed with another key
    CHECK(a.unsigned_refused == 0);
    CHECK(a.replayed == 0);
    CHECK(a.accepted == 0);
  }
  for (const auto& [id, a] : keyed.robots) CHECK(a.forged == 0);
  // Without a key the same messages get in: the team goes elsewhere.
  CHECK(open.hash != clean.hash);
  CHECK(open.missions == clean.missions + 1);
}
