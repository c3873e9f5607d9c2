// The Nomad body (body/body.hpp's interface) against the emulated base, over a real
// pty: commands move the base and its pose comes back, sonars become obstacles where
// the walls are, conf_tm stops the base when the host stops commanding, bad packets
// are counted and survived, and a line pulled out is a fault until it is back.
#include "emulator_fixture.hpp"

#include "cohort/hw/nomad/nomad_body.hpp"
#include "cohort/hw/nomad/nomad_spec.hpp"
#include "cohort/hw/nomad/units.hpp"
#include "cohort/hw/serial_port_stream.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

using namespace cohort;
using namespace cohort::hw;
using cohort::hw::test::eventually;
using cohort::hw::test::RunningEmulator;

namespace {

emulator::EmulatorConfig base_at(double x_m, double y_m, double heading_deg, double room_half_m = 20.0) {
  emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(room_half_m);
  emulator::EmulatedRobotConfig r;
  r.base.start.position_m = {x_m, y_m};
  r.base.start.heading_rad = runtime::deg_to_rad(heading_deg);
  c.robots.push_back(r);
  return c;
}

std::unique_ptr<nomad::NomadBody> connect(RunningEmulator& emu, nomad::NomadBodyConfig config = {}) {
  config.device = emu->path(0);
  std::string error;
  auto body = nomad::NomadBody::connect(config, &error);
  INFO(error);
  REQUIRE(body);
  return body;
}

runtime::Command velocity(double vx, double vy) {
  runtime::Command c;
  c.mode = runtime::CommandMode::velocity;
  c.velocity_mps = {vx, vy};
  return c;
}

}  // namespace

TEST_CASE("a velocity command moves the emulated base, and its pose comes back in the perception") {
  RunningEmulator emu(base_at(2.0, 3.0, 0.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.has_start_pose = true;
  config.start_pose.position_m = {2.0, 3.0};
  auto body = connect(emu, config);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  CHECK(p.pose.position_m.x() == Approx(2.0));
  CHECK(p.pose.position_m.y() == Approx(3.0));
  // North at 0.3 m/s: the base steers round to it and drives.
  REQUIRE(eventually([&] {
    body->act(0.0, velocity(0.0, 0.3));
    p = runtime::Perception{};
    return body->sense(0.0, p) && p.pose.position_m.y() > 4.0;
  }));
  body->safe_stop(0.0);
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    return body->sense(0.0, p) && p.speed_mps == 0.0;
  }));
  const auto truth = emu->snapshot(0).pose;
  CHECK(p.pose.position_m.x() == Approx(truth.position_m.x()).margin(0.01));
  CHECK(p.pose.position_m.y() == Approx(truth.position_m.y()).margin(0.01));
  CHECK(runtime::wrap_angle(p.pose.heading_rad - truth.heading_rad) == Approx(0.0).margin(0.01));
  CHECK(runtime::wrap_angle(p.pose.heading_rad - runtime::kPi / 2) == Approx(0.0).margin(0.2));
  CHECK(body->stats().connects == 1);
}

TEST_CASE("the pose is followed across the base's 16-bit position counters' wrap") {
  RunningEmulator emu(base_at(160.0, 0.0, 0.0, 200.0));
  REQUIRE(emu.ok());
  {
    // The odometry defined just short of the counters' top (32767 tenths of an inch).
    std::string error;
    auto line = SerialPortStream::open(emu->path(0), 38400, &error);
    REQUIRE(line);
    nomad::Client client(*line);
    nomad::State s;
    REQUIRE(client.send(nomad::dp(32600, 0), &s) == nomad::Reply::state);
  }
  nomad::NomadBodyConfig config;
  config.has_start_pose = true;
  config.start_pose.position_m = {160.0, 0.0};
  auto body = connect(emu, config);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  REQUIRE(eventually([&] {
    body->act(0.0, velocity(0.6, 0.0));
    p = runtime::Perception{};
    return body->sense(0.0, p) && p.pose.position_m.x() > 161.0;
  }));
  CHECK(body->last_state().x_tenth_in < 0);  // the counter went over
  body->safe_stop(0.0);
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    return body->sense(0.0, p) && p.speed_mps == 0.0;
  }));
  CHECK(p.pose.position_m.x() == Approx(emu->snapshot(0).pose.position_m.x()).margin(0.01));
  CHECK(p.pose.position_m.y() == Approx(0.0).margin(0.01));
}

TEST_CASE("the sonars see an overlay's wall at its distance, within an inch") {
  // 1.5 m from the east wall, facing it; the room's other walls farther off.
  RunningEmulator emu(base_at(3.5, 0.0, 0.0, 5.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.has_start_pose = true;
  config.start_pose.position_m = {3.5, 0.0};
  auto body = connect(emu, config);
  runtime::Perception p;
  // Once the forward sonar has fired, an obstacle lies ahead at the wall.
  const runtime::ObstacleReading* ahead = nullptr;
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    if (!body->sense(0.0, p)) return false;
    ahead = nullptr;
    for (const auto& o : p.obstacles)
      if (std::abs(o.offset_m.y()) < 0.01 && o.offset_m.x() > 0) ahead = &o;
    return ahead != nullptr;
  }));
  CHECK(ahead->offset_m.x() == Approx(1.5).margin(nomad::kMetresPerInch));
  CHECK(ahead->radius_m == 0.0);
  CHECK(body->last_state().sonar_in[0] == 50);  // (1.5 m - the 9-inch rim) in whole inches
}

TEST_CASE("a base whose host stops commanding stops by itself within conf_tm") {
  RunningEmulator emu(base_at(0.0, 0.0, 0.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.command_timeout_s = 2;
  auto body = connect(emu, config);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  body->act(0.0, velocity(0.4, 0.0));
  REQUIRE(eventually([&] { return emu->snapshot(0).state.translation_tenth_in_s > 0; }));
  body.reset();  // the host dies: nothing more comes down the line
  REQUIRE(eventually([&] { return emu->snapshot(0).base.timeout_stops == 1; }));
  REQUIRE(eventually([&] { return emu->snapshot(0).state.translation_tenth_in_s == 0; }));
  const auto snap = emu->snapshot(0);
  CHECK(snap.last_timeout_stop_s - snap.last_command_s >= 2.0);
}

TEST_CASE("corrupted, dropped and delayed packets are counted, and the body drives on through them") {
  RunningEmulator emu(base_at(0.0, 0.0, 0.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.client.reply_timeout_ms = 300;
  config.fault_after_s = 3.0;
  auto body = connect(emu, config);
  emulator::LineFaults faults;
  faults.corrupt_rate = 0.01;
  faults.drop_rate = 0.005;
  faults.delay_s = 0.1;  // late, but within the reply timeout
  emu->set_faults(0, faults);
  runtime::Perception p;
  int perceptions = 0;
  REQUIRE(eventually([&] {
    body->act(0.0, velocity(0.5, 0.0));
    p = runtime::Perception{};
    if (body->sense(0.0, p)) ++perceptions;
    return p.pose.position_m.x() > 2.0;
  }, 60.0));
  const auto stats = body->stats();
  INFO("failed " << stats.failed_commands << ", stale " << stats.stale_senses << ", dropped " << stats.client.dropped
                 << ", timeouts " << stats.client.timeouts);
  CHECK(stats.failed_commands > 0);
  CHECK(stats.client.dropped + stats.client.timeouts + stats.client.naks == stats.failed_commands);
  CHECK(stats.decoder.dropped() > 0);
  CHECK(emu->snapshot(0).line.delayed_sends > 0);
  CHECK_FALSE(body->faulted(nullptr));
  CHECK(perceptions > 0);
}

TEST_CASE("a line pulled out is a fault that names the device, and a new connection is whole") {
  RunningEmulator emu(base_at(0.0, 0.0, 0.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.reconnect_period_s = 0.2;
  auto body = connect(emu, config);
  const std::string device = emu->path(0);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  emu->unplug(0);
  std::string why;
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    return !body->sense(0.0, p) && body->faulted(&why);
  }));
  CHECK(why == "nomad150 on " + device + ": the line is gone");
  body->act(0.0, velocity(0.3, 0.0));  // nothing to send it on: no harm
  std::string error;
  REQUIRE(emu->plug(0, &error));
  // The body reopens the device (here the pty's new path: a test without a link) ...
  config.device = emu->path(0);
  auto again = nomad::NomadBody::connect(config, &error);
  REQUIRE(again);
  CHECK_FALSE(again->faulted(nullptr));
}

TEST_CASE("a body reopens its device where it was, and the fault clears") {
  const std::string link = std::filesystem::temp_directory_path() / ("cohort_nomad_link_" + std::to_string(getpid()));
  auto c = base_at(0.0, 0.0, 0.0);
  c.robots[0].link_path = link;
  RunningEmulator emu(c);
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.reconnect_period_s = 0.2;
  auto body = connect(emu, config);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  emu->unplug(0);
  REQUIRE(eventually([&] { return !body->sense(0.0, p) && body->faulted(nullptr); }));
  std::string error;
  REQUIRE(emu->plug(0, &error));
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    return body->sense(0.0, p);
  }));
  CHECK_FALSE(body->faulted(nullptr));
  CHECK(body->stats().connects == 2);
  CHECK(body->stats().lost_lines == 1);
  // Set up again: the command timeout is back on the new connection.
  CHECK(emu->snapshot(0).base.requests > 8);
}

TEST_CASE("a base that stops answering is a fault once fault_after_s has passed, and clears when it answers") {
  RunningEmulator emu(base_at(0.0, 0.0, 0.0));
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.client.reply_timeout_ms = 200;
  config.fault_after_s = 0.5;
  auto body = connect(emu, config);
  runtime::Perception p;
  REQUIRE(body->sense(0.0, p));
  emulator::LineFaults frozen;
  frozen.frozen = true;
  emu->set_faults(0, frozen);
  std::string why;
  REQUIRE(eventually([&] { return !body->sense(0.0, p) && body->faulted(&why); }));
  CHECK(why.find("no good reply for") != std::string::npos);
  emu->set_faults(0, {});
  REQUIRE(eventually([&] { return body->sense(0.0, p); }));
  CHECK_FALSE(body->faulted(nullptr));
}

TEST_CASE("the --hw nomad150 spec: the device, then its settings") {
  nomad::NomadSpec s;
  std::string error;
  REQUIRE(nomad::parse_nomad_spec("/dev/ttyS0", &s, &error));
  CHECK(s.body.device == "/dev/ttyS0");
  CHECK(s.body.baud == 38400);
  CHECK_FALSE(s.body.has_start_pose);
  CHECK(s.teammates_from_status);
  REQUIRE(nomad::parse_nomad_spec("/dev/pts/3,baud=9600,timeout=3,max_speed=0.4,x=3.4,y=1.84,heading=90,teammates=vision,vision=/dev/pts/4",
                                  &s, &error));
  CHECK(s.body.baud == 9600);
  CHECK(s.body.command_timeout_s == 3);
  CHECK(s.body.max_speed_mps == 0.4);
  CHECK(s.body.has_start_pose);
  CHECK(s.body.start_pose.position_m.x() == 3.4);
  CHECK(s.body.start_pose.heading_rad == Approx(runtime::kPi / 2));
  CHECK_FALSE(s.body.start_heading_from_compass);
  CHECK_FALSE(s.teammates_from_status);
  REQUIRE(nomad::parse_nomad_spec("/dev/pts/3,x=1,y=2", &s, &error));
  CHECK(s.body.start_heading_from_compass);
  CHECK_FALSE(nomad::parse_nomad_spec("", &s, &error));
  CHECK(error == "needs the base's device first (nomad150:DEVICE[,KEY=VALUE...])");
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,baud=1234", &s, &error));
  CHECK(error == "baud=1234: needs a baud rate a serial line takes (4800, 9600, 19200, 38400, ...)");
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,x=1", &s, &error));
  CHECK(error == "x= without y=");
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,timeout=0", &s, &error));
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,frob=1", &s, &error));
  CHECK(error.find("'frob': no such setting (baud, timeout,") == 0);
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,teammates=vision", &s, &error));
  CHECK(error == "teammates=vision without vision=");
  REQUIRE(nomad::parse_nomad_spec("/dev/x,vision=/dev/y,fov=90,a=orange,a_robot=0,b_size=40,teammates=vision", &s, &error));
  CHECK(s.body.has_vision);
  CHECK(s.body.vision.device == "/dev/y");
  CHECK(s.body.calibration.fov_rad == Approx(runtime::kPi / 2));
  CHECK(s.body.calibration.channels[0].colour == runtime::Label("orange"));
  CHECK(s.body.calibration.channels[0].robot_id == 0);
  CHECK(s.body.calibration.channels[0].size_at_1m == Approx(cognachrome::blob_size_at_1m(0.4572, runtime::kPi / 2)));
  CHECK(s.body.calibration.channels[1].size_at_1m == 40.0);
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,vision=/dev/y,d=red", &s, &error));
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,vision=/dev/y,a_frob=1", &s, &error));
  CHECK(error.find("'a_frob': no such setting") == 0);
  CHECK_FALSE(nomad::parse_nomad_spec("/dev/x,speed", &s, &error));
  CHECK(error == "'speed': needs KEY=VALUE");
}
