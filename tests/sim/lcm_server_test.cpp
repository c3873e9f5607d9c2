// The LCM server's lockstep and control rules over memq://, with stand-in robots
// that answer every perception from inside the same process.

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/reset.hpp"
#include "cohort/sim/server/scenario.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_sim_clock.hpp"
#include "cohort/lcmt_sim_control.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::sim;

namespace {

odl::Overlay two_points() {
  odl::Overlay o;
  o.file = "test.ovl";
  o.mission_area = Vec2(500, 500);
  odl::Measure a;
  a.kind = odl::MeasureKind::pp;
  a.name = "A";
  a.points = {Vec2(50, 250)};
  odl::Measure b = a;
  b.name = "B";
  b.points = {Vec2(450, 250)};
  o.measures = {a, b};
  return o;
}

// Answers each perception with a command toward +x, unless told to be silent.
struct StandIn {
  ::lcm::LCM* bus = nullptr;
  std::vector<bool> silent;
  std::vector<bool> deaf_once;  // by id: misses the first copy of each tick's perception
  std::vector<double> heard_s;  // by id: the time of the last perception heard
  bool answer_twice = false;
  int answered = 0;
  double last_time_s = -1.0;  // of the latest perception, any robot
  std::vector<lcmt_mission_step> missions;  // by robot id: the step its latest perception carried
  std::vector<lcmt_perception> latest;      // by robot id: its latest perception
  void on_perception(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_perception* p) {
    last_time_s = p->time_s;
    missions[static_cast<std::size_t>(p->robot_id)] = p->mission;
    latest[static_cast<std::size_t>(p->robot_id)] = *p;
    const auto id = static_cast<std::size_t>(p->robot_id);
    if (silent[id]) return;
    if (deaf_once[id] && heard_s[id] != p->time_s) {
      heard_s[id] = p->time_s;  // "lost" on the way: the next copy is heard
      return;
    }
    lcmt_command c{};
    c.robot_id = p->robot_id;
    c.perception_time_s = p->time_s;
    c.perception_tick = p->tick;
    c.mode = lcmt_command::MODE_VELOCITY;
    c.velocity_mps.x = 1.0;
    bus->publish(lcmtypes::robot_channel(p->robot_id, lcmtypes::RobotChannel::command), &c);
    if (answer_twice) bus->publish(lcmtypes::robot_channel(p->robot_id, lcmtypes::RobotChannel::command), &c);
    ++answered;
  }
};

struct Fixture {
  ::lcm::LCM bus{"memq://"};
  odl::Overlay overlay = two_points();
  std::optional<SimulationConfig> config;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<LcmServer> server;
  StandIn robots;
  explicit Fixture(int n = 3, double obstacle_coverage_percent = 0.0, double command_timeout_s = 0.05,
                   double resend_after_s = 0.05, const FaultPlan& faults = {}) {
    ScenarioOptions o;
    o.robots = n;
    o.start = "PP-A";
    o.goal = "PP-B";
    o.obstacle_coverage_percent = obstacle_coverage_percent;
    std::string error;
    config = make_scenario(overlay, o, &error);
    REQUIRE(config);
    sim = Simulation::create(overlay, *config, &error);
    REQUIRE(sim);
    LcmServerConfig sc;
    sc.shared_lcm = &bus;
    sc.command_timeout_s = command_timeout_s;
    sc.resend_after_s = resend_after_s;
    sc.lost_after_misses = 2;
    sc.wait_births_s = 1.0;
    sc.faults = faults;
    server = LcmServer::create(*sim, sc, &error);
    REQUIRE(server);
    robots.bus = &bus;
    robots.silent.assign(static_cast<std::size_t>(n), false);
    robots.deaf_once.assign(static_cast<std::size_t>(n), false);
    robots.heard_s.assign(static_cast<std::size_t>(n), -1.0);
    robots.missions.resize(static_cast<std::size_t>(n));
    robots.latest.resize(static_cast<std::size_t>(n));
    for (int id = 0; id < n; ++id)
      bus.subscribe(lcmtypes::robot_channel(id, lcmtypes::RobotChannel::perception), &StandIn::on_perception, &robots);
    for (int id = 0; id < n; ++id) {
      lcmt_robot_birth birth{};
      birth.robot_id = id;
      bus.publish(std::string(lcmtypes::kBirthChannel), &birth);
    }
    std::atomic<bool> stop{false};
    REQUIRE(server->wait_for_births(stop));
  }
  void control(std::int8_t op, double value = 0) {
    lcmt_sim_control c{};
    c.op = op;
    c.value = value;
    bus.publish(std::string(lcmtypes::kSimControlChannel), &c);
    server->spin(0);
  }
};

}  // namespace

TEST_CASE("lockstep server advances one tick per round of commands from every robot") {
  Fixture f;
  for (int t = 0; t < 5; ++t) REQUIRE(f.server->tick());
  CHECK(f.sim->metrics().ticks == 5);
  CHECK(f.server->stats().perceptions_sent == 15);
  CHECK(f.server->stats().commands == 15);
  CHECK(f.server->stats().missed_commands == 0);
  // Commanded +x at 1 m/s: the robots have moved east.
  CHECK(f.sim->state().robots[0].pose.position_m.x() > 50.0);
}

TEST_CASE("a robot that missed its perception gets it again and the tick goes on without a timeout") {
  // A 60 s command timeout: were the perception not sent again, the ticks would take
  // minutes and count missed commands; sent again after 10 ms, none is missed.
  Fixture f(3, 0.0, 60.0, 0.01);
  f.robots.deaf_once[1] = true;
  for (int t = 0; t < 5; ++t) REQUIRE(f.server->tick());
  CHECK(f.sim->metrics().ticks == 5);
  CHECK(f.server->stats().missed_commands == 0);
  CHECK(f.server->stats().perceptions_resent >= 5);
  CHECK(f.server->stats().commands == 15);
  CHECK(f.server->roster().find(1)->liveness == RobotLiveness::alive);
}

TEST_CASE("without resending, a lost perception costs the tick its command timeout") {
  Fixture f(3, 0.0, 0.05, 0.0);
  f.robots.deaf_once[1] = true;
  REQUIRE(f.server->tick());
  CHECK(f.server->stats().missed_commands == 1);
  CHECK(f.server->stats().perceptions_resent == 0);
}

TEST_CASE("a second answer for a tick is counted duplicate and dropped") {
  Fixture f;
  f.robots.answer_twice = true;
  for (int t = 0; t < 3; ++t) REQUIRE(f.server->tick());
  CHECK(f.server->stats().commands == 9);
  CHECK(f.server->stats().duplicate_commands == 9);
  CHECK(f.server->stats().late_commands == 0);
  CHECK(f.server->stats().missed_commands == 0);
}

TEST_CASE("an answer again for the tick before is a duplicate, one for an older tick is late") {
  Fixture f;
  std::vector<double> times;
  for (int t = 0; t < 3; ++t) {
    times.push_back(f.sim->state().time_s);
    REQUIRE(f.server->tick());
  }
  auto answer = [&](std::int64_t tick) {
    lcmt_command c{};
    c.robot_id = 0;
    c.perception_time_s = times[static_cast<std::size_t>(tick)];
    c.perception_tick = tick;
    c.mode = lcmt_command::MODE_VELOCITY;
    f.bus.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::command), &c);
    f.server->spin(0);
  };
  answer(2);  // robot 0 answered tick 2: this is its answer to a perception sent again
  CHECK(f.server->stats().duplicate_commands == 1);
  CHECK(f.server->stats().late_commands == 0);
  answer(1);
  CHECK(f.server->stats().late_commands == 1);
  CHECK(f.server->stats().commands == 9);
}

TEST_CASE("a negative or non-finite resend interval is refused") {
  Fixture f;
  for (double bad : {-0.1, 1e-7, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    LcmServerConfig sc;
    sc.shared_lcm = &f.bus;
    sc.resend_after_s = bad;
    std::string error;
    CHECK_FALSE(LcmServer::create(*f.sim, sc, &error));
    CHECK(error.find("resend-after") != std::string::npos);
  }
}

TEST_CASE("a silent robot is unresponsive, then lost and taken out, and the run goes on") {
  Fixture f;
  f.robots.silent[1] = true;
  REQUIRE(f.server->tick());
  CHECK(f.server->roster().find(1)->liveness == RobotLiveness::unresponsive);
  REQUIRE(f.server->tick());
  CHECK(f.server->roster().find(1)->liveness == RobotLiveness::lost);
  REQUIRE(f.server->lost().size() == 1);
  CHECK(f.server->lost()[0].first == 1);
  CHECK(f.server->lost()[0].second == "no command for 2 ticks");
  CHECK_FALSE(f.sim->alive(1));
  REQUIRE(f.server->tick());  // no longer waited for
  CHECK(f.server->stats().missed_commands == 2);
  CHECK(f.sim->metrics().robots_alive == 2);
}

TEST_CASE("pause holds the simulation, step runs single ticks while paused, resume carries on") {
  Fixture f;
  f.control(lcmt_sim_control::OP_PAUSE);
  CHECK(f.server->paused());
  CHECK_FALSE(f.server->tick());
  CHECK(f.sim->metrics().ticks == 0);
  f.control(lcmt_sim_control::OP_STEP, 2);
  CHECK(f.server->tick());
  CHECK(f.server->tick());
  CHECK_FALSE(f.server->tick());
  CHECK(f.sim->metrics().ticks == 2);
  f.control(lcmt_sim_control::OP_RESUME);
  CHECK(f.server->tick());
  CHECK(f.sim->metrics().ticks == 3);
}

TEST_CASE("quit stops the server, reset is reported to its owner, junk control messages are dropped") {
  Fixture f;
  const std::vector<std::uint8_t> junk{9, 9, 9};
  f.bus.publish(std::string(lcmtypes::kSimControlChannel), junk.data(), static_cast<unsigned>(junk.size()));
  f.server->spin(0);
  CHECK(f.server->stats().malformed == 1);
  f.control(lcmt_sim_control::OP_RESET);
  CHECK(f.server->reset_requested());
  f.control(lcmt_sim_control::OP_QUIT);
  CHECK(f.server->quit_requested());
  CHECK_FALSE(f.server->tick());
}

TEST_CASE("a command for an earlier tick is late and dropped") {
  Fixture f;
  REQUIRE(f.server->tick());
  REQUIRE(f.server->tick());
  lcmt_command stale{};
  stale.robot_id = 0;
  stale.perception_tick = 0;  // two ticks ago
  f.bus.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::command), &stale);
  REQUIRE(f.server->tick());
  CHECK(f.server->stats().late_commands == 1);
}

TEST_CASE("a reset over the control channel puts the run back at its start, and the run after it is a fresh run") {
  Fixture f(3, 2.0);
  const std::vector<RobotBody> start = f.sim->state().robots;
  const std::vector<CircleObstacle> field = f.sim->state().obstacles;
  const std::uint64_t start_hash = f.sim->metrics().trajectory_hash;
  REQUIRE_FALSE(field.empty());
  for (int t = 0; t < 10; ++t) REQUIRE(f.server->tick());
  REQUIRE(f.sim->state().robots[0].pose.position_m.x() > start[0].pose.position_m.x() + 0.5);

  f.control(lcmt_sim_control::OP_RESET);
  REQUIRE(f.server->reset_requested());
  std::string error;
  REQUIRE(apply_reset(*f.server, f.overlay, *f.config, f.sim, &error));
  CHECK_FALSE(f.server->reset_requested());
  const WorldState& s = f.sim->state();
  CHECK(s.time_s == 0.0);
  CHECK(s.tick == 0);
  CHECK(f.sim->metrics().ticks == 0);
  CHECK(f.sim->metrics().trajectory_hash == start_hash);
  REQUIRE(s.robots.size() == start.size());
  for (std::size_t i = 0; i < start.size(); ++i) {
    INFO("robot " << start[i].id);
    CHECK(s.robots[i].id == start[i].id);
    CHECK(s.robots[i].alive);
    CHECK(s.robots[i].pose.position_m == start[i].pose.position_m);
    CHECK(s.robots[i].pose.heading_rad == start[i].pose.heading_rad);
    CHECK(s.robots[i].velocity_mps == Vec2::Zero());
  }
  REQUIRE(s.obstacles.size() == field.size());
  for (std::size_t i = 0; i < field.size(); ++i) {
    CHECK(s.obstacles[i].centre_m == field[i].centre_m);
    CHECK(s.obstacles[i].radius_m == field[i].radius_m);
  }

  // The robots hear the reset as the clock and perceptions from time 0 again, and the
  // run that follows is bit for bit a fresh run's.
  struct ClockWatch {
    std::int64_t tick = -1;
    double time_s = -1.0;
    void on(const ::lcm::ReceiveBuffer*, const std::string&, const lcmt_sim_clock* m) {
      tick = m->tick;
      time_s = m->sim_time_s;
    }
  } clock;
  f.bus.subscribe(std::string(lcmtypes::kSimClockChannel), &ClockWatch::on, &clock);
  REQUIRE(f.server->tick());
  CHECK(clock.tick == 0);
  CHECK(clock.time_s == 0.0);
  CHECK(f.robots.last_time_s == 0.0);
  for (int t = 1; t < 10; ++t) REQUIRE(f.server->tick());
  Fixture fresh(3, 2.0);
  for (int t = 0; t < 10; ++t) REQUIRE(fresh.server->tick());
  CHECK(f.sim->metrics().ticks == 10);
  CHECK(f.sim->metrics().trajectory_hash == fresh.sim->metrics().trajectory_hash);
  CHECK(f.sim->state().robots[0].pose.position_m == fresh.sim->state().robots[0].pose.position_m);
  CHECK(f.server->stats().missed_commands == 0);
}

TEST_CASE("a robot lost before a reset stays out of the run after it") {
  Fixture f;
  f.robots.silent[1] = true;
  REQUIRE(f.server->tick());
  REQUIRE(f.server->tick());
  REQUIRE(f.server->lost().size() == 1);
  f.control(lcmt_sim_control::OP_RESET);
  std::string error;
  REQUIRE(apply_reset(*f.server, f.overlay, *f.config, f.sim, &error));
  CHECK(f.sim->metrics().ticks == 0);
  CHECK_FALSE(f.sim->alive(1));
  CHECK(f.sim->alive(0));
  CHECK(f.sim->alive(2));
  REQUIRE(f.server->tick());  // not waited for
  CHECK(f.sim->metrics().robots_alive == 2);
  CHECK(f.server->stats().missed_commands == 2);
}

TEST_CASE("a mission step from the console reaches its robot in the next perception, and only that robot") {
  Fixture f;
  REQUIRE(f.server->tick());
  const std::int32_t first_index = f.robots.missions[1].step_index;

  runtime::MissionStep step;
  step.step_index = first_index + 7;
  step.step_label = "2a";
  step.command = runtime::MissionCommand::occupy;
  step.has_goal = true;
  step.goal_m = Vec2(300.5, 120.25);
  step.formation = runtime::FormationShape::line;
  step.speed_mps = 2.5;
  step.timeout_s = 30;
  for (std::int32_t id : {0, 1, 2}) step.unit_members.push_back(id);
  lcmt_mission_step message;
  runtime::lcm::to_message(step, message);
  message.unit_name = "scouts";
  f.bus.publish(lcmtypes::robot_channel(1, lcmtypes::RobotChannel::mission), &message);
  f.server->spin(0);
  CHECK(f.server->stats().missions == 1);

  // The perceptions of the tick that follows: robot 1's carries the step exactly.
  REQUIRE(f.server->tick());
  const lcmt_mission_step& got = f.robots.missions[1];
  CHECK(got.step_index == step.step_index);
  CHECK(got.step_label == "2a");
  CHECK(got.command == lcmt_mission_step::COMMAND_OCCUPY);
  CHECK(got.has_goal);
  CHECK(got.goal_m.x == 300.5);
  CHECK(got.goal_m.y == 120.25);
  CHECK(got.formation == lcmt_mission_step::FORMATION_LINE);
  CHECK(got.speed_mps == 2.5);
  CHECK(got.timeout_s == 30.0);
  CHECK(got.unit_members == std::vector<std::int32_t>{0, 1, 2});
  // The others keep theirs.
  CHECK(f.robots.missions[0].step_index == first_index);
  CHECK(f.robots.missions[2].step_index == first_index);
  CHECK(f.server->stats().malformed == 0);
}

TEST_CASE("a mission step for a robot the world lacks, or one that does not decode, is counted and dropped") {
  Fixture f;
  REQUIRE(f.server->tick());
  const std::int32_t first_index = f.robots.missions[2].step_index;
  lcmt_mission_step message;
  runtime::MissionStep step;
  step.step_index = first_index + 1;
  step.command = runtime::MissionCommand::stop;
  runtime::lcm::to_message(step, message);
  f.bus.publish(lcmtypes::robot_channel(9, lcmtypes::RobotChannel::mission), &message);
  f.bus.publish(lcmtypes::robot_channel(123456, lcmtypes::RobotChannel::mission), &message);
  const std::vector<std::uint8_t> junk{1, 2, 3, 4, 5};
  f.bus.publish(lcmtypes::robot_channel(2, lcmtypes::RobotChannel::mission), junk.data(),
                static_cast<unsigned>(junk.size()));
  // A step cut short.
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  f.bus.publish(lcmtypes::robot_channel(2, lcmtypes::RobotChannel::mission), bytes.data(),
                static_cast<unsigned>(bytes.size() - 3));
  f.server->spin(0);
  CHECK(f.server->stats().unknown_missions == 2);
  CHECK(f.server->stats().malformed == 2);
  CHECK(f.server->stats().missions == 0);
  REQUIRE(f.server->tick());
  CHECK(f.robots.missions[2].step_index == first_index);
  CHECK(f.server->stats().missed_commands == 0);
}

TEST_CASE("under a latency fault a robot perceives the world of a latency ago and its commands act a latency later") {
  FaultPlan faults;
  faults.latency_s = 0.3;  // 3 ticks at 10 Hz
  Fixture f(2, 0.0, 0.05, 0.05, faults);
  Fixture prompt(2);
  std::vector<double> world_x, prompt_x;
  for (int t = 0; t < 12; ++t) {
    world_x.push_back(f.sim->state().robots[0].pose.position_m.x());
    const double now_s = f.sim->state().time_s;
    REQUIRE(f.server->tick());
    REQUIRE(prompt.server->tick());
    prompt_x.push_back(prompt.sim->state().robots[0].pose.position_m.x());
    // Stamped now, for lockstep; what it says is of 3 ticks ago (the start, before).
    CHECK(f.robots.latest[0].time_s == now_s);
    CHECK(f.robots.latest[0].pose.position_m.x == world_x[static_cast<std::size_t>(std::max(0, t - 3))]);
  }
  CHECK(f.server->stats().missed_commands == 0);
  // The first command reaches the vehicle at tick 3: it moves as the prompt team did,
  // three ticks behind.
  CHECK(f.sim->state().robots[0].pose.position_m.x() < prompt.sim->state().robots[0].pose.position_m.x());
  CHECK(world_x[3] == world_x[0]);
  CHECK(world_x[4] > world_x[0]);
}

TEST_CASE("a robot whose clock is skewed gets perceptions on its clock, and its answers on it are taken") {
  FaultPlan faults;
  faults.skews.push_back({1, 1000.25});
  Fixture f(2, 0.0, 5.0, 0.0, faults);
  for (int t = 0; t < 5; ++t) {
    const double now_s = f.sim->state().time_s;
    REQUIRE(f.server->tick());
    CHECK(f.robots.latest[0].time_s == now_s);
    CHECK(f.robots.latest[1].time_s == now_s + 1000.25);
  }
  CHECK(f.server->stats().commands == 10);
  CHECK(f.server->stats().missed_commands == 0);
  CHECK(f.server->stats().late_commands == 0);
}

TEST_CASE("a robot born sensing its teammates has them sensed, after a reset too, and --teammates overrides births") {
  Fixture f;
  CHECK(f.sim->teammate_source(1) == runtime::TeammateSource::reported);
  lcmt_robot_birth birth{};
  birth.robot_id = 1;
  birth.teammate_source = lcmt_robot_birth::TEAMMATES_SENSED;
  f.bus.publish(std::string(lcmtypes::kBirthChannel), &birth);
  f.server->spin(0);
  CHECK(f.sim->teammate_source(1) == runtime::TeammateSource::sensed);
  CHECK(f.sim->teammate_source(0) == runtime::TeammateSource::reported);
  std::string error;
  REQUIRE(apply_reset(*f.server, f.overlay, *f.config, f.sim, &error));
  CHECK(f.sim->teammate_source(1) == runtime::TeammateSource::sensed);
  CHECK(f.sim->teammate_source(2) == runtime::TeammateSource::reported);

  LcmServerConfig sc;
  sc.shared_lcm = &f.bus;
  sc.teammate_source = runtime::TeammateSource::sensed;
  auto other = Simulation::create(f.overlay, *f.config, &error);
  REQUIRE(other);
  auto server = LcmServer::create(*other, sc, &error);
  REQUIRE(server);
  CHECK(other->teammate_source(0) == runtime::TeammateSource::sensed);
  birth.robot_id = 0;
  birth.teammate_source = lcmt_robot_birth::TEAMMATES_REPORTED;
  f.bus.publish(std::string(lcmtypes::kBirthChannel), &birth);
  server->spin(0);
  CHECK(other->teammate_source(0) == runtime::TeammateSource::sensed);
}
