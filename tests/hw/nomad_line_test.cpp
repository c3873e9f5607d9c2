// The host's side of the Nomad line against the emulated base, over a real pty: the
// reference's host timing (stale input flushed, a 1 s reply timeout, no retransmit),
// NAKs for what an N150 refuses, drops counted and survived, conf_tm's stop.
#include "emulator_fixture.hpp"

#include "cohort/hw/nomad/client.hpp"
#include "cohort/hw/nomad/units.hpp"
#include "cohort/hw/serial_port_stream.hpp"

#include <catch2/catch.hpp>

using namespace cohort::hw;
using namespace cohort::hw::nomad;
using cohort::hw::test::eventually;
using cohort::hw::test::RunningEmulator;

namespace {

emulator::EmulatorConfig one_base(double x_m = 0.0, double y_m = 0.0, double heading_rad = 0.0) {
  emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(20.0);
  emulator::EmulatedRobotConfig r;
  r.base.start.position_m = {x_m, y_m};
  r.base.start.heading_rad = heading_rad;
  c.robots.push_back(r);
  return c;
}

std::unique_ptr<SerialPortStream> open_line(RunningEmulator& emu) {
  std::string error;
  auto port = SerialPortStream::open(emu->path(0), 38400, &error);
  INFO(error);
  REQUIRE(port);
  return port;
}

}  // namespace

TEST_CASE("a gs over a pty is answered with the base's State") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  REQUIRE(client.send(simple(Code::gs), &s) == Reply::state);
  CHECK(s.x_tenth_in == 0);
  CHECK(s.y_tenth_in == 0);
  CHECK(s.translation_tenth_in_s == 0);
  CHECK(s.voltage_tenth_v[0] == 130);
  CHECK(client.stats().states == 1);
  CHECK(client.decoder_stats().dropped() == 0);
}

TEST_CASE("a vm moves the emulated base along its steering and the odometry comes back") {
  RunningEmulator emu(one_base(1.0, 2.0, cohort::runtime::deg_to_rad(90.0)));
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  REQUIRE(client.send(vm(100, 0, 0), &s) == Reply::state);  // 10 in/s ahead
  REQUIRE(eventually([&] { return client.send(simple(Code::gs), &s) == Reply::state && s.x_tenth_in > 200; }));
  REQUIRE(client.send(simple(Code::st), &s) == Reply::state);
  REQUIRE(eventually([&] { return client.send(simple(Code::gs), &s) == Reply::state && s.translation_tenth_in_s == 0; }));
  // Odometry runs along the base's own x (its steering at power-up); in the world it
  // went north from (1, 2).
  const auto snap = emu->snapshot(0);
  CHECK(std::abs(s.y_tenth_in) <= 1);
  CHECK(snap.pose.position_m.x() == Approx(1.0).margin(1e-3));
  CHECK(snap.pose.position_m.y() - 2.0 == Approx(tenth_in_to_m(s.x_tenth_in)).margin(0.003));
  CHECK(s.compass_tenth_deg == 900);
}

TEST_CASE("what an N150 lacks or cannot take is NAKed") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  Request r;
  std::string error;
  const std::vector<std::int32_t> ir{2, 0, 1};
  REQUIRE(make_request(Code::conf_ir, ir, "", &r, &error));
  CHECK(client.send(r, &s) == Reply::nak);  // no infrared ring
  REQUIRE(make_request(Code::tk, {}, "hello", &r, &error));
  CHECK(client.send(r, &s) == Reply::nak);  // no speech board
  const std::vector<std::int32_t> mask{1, 1};
  REQUIRE(make_request(Code::ct, mask, "", &r, &error));
  CHECK(client.send(r, &s) == Reply::nak);  // its sensor mask is fixed
  CHECK(client.send(simple(Code::ct), &s) == Reply::state);
  CHECK(client.send(ac(0, 300, 300), &s) == Reply::nak);
  CHECK(client.send(sp(5000, 450, 450), &s) == Reply::nak);  // faster than it goes
  CHECK(client.send(simple(Code::get_ls), &s) == Reply::nak);
  CHECK(client.send(simple(Code::get_bp), &s) == Reply::state);
  CHECK(client.stats().naks == 6);
  CHECK(emu->snapshot(0).base.naks == 6);
}

TEST_CASE("a reply delayed past the timeout times out, and its late bytes are flushed before the next command") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port, {300, 20});
  State s;
  emulator::LineFaults slow;
  slow.delay_s = 0.6;
  emu->set_faults(0, slow);
  CHECK(client.send(simple(Code::gs), &s) == Reply::timeout);
  emu->set_faults(0, {});
  // The late State arrives while no command waits; the next command flushes it first,
  // so its own reply is the one it takes (a vm State, not the stale gs one).
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(client.send(vm(0, 0, 0), &s) == Reply::state);
  CHECK(client.stats().timeouts == 1);
  CHECK(client.stats().wrong_type == 0);
  CHECK(client.stats().states == 1);
}

TEST_CASE("corrupted and dropped bytes are counted, and the line goes on answering") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port, {300, 20});
  State s;
  emulator::LineFaults noisy;
  noisy.corrupt_rate = 0.02;
  noisy.drop_rate = 0.01;
  emu->set_faults(0, noisy);
  int states = 0;
  for (int i = 0; i < 150; ++i)
    if (client.send(simple(Code::gs), &s) == Reply::state) ++states;
  const ClientStats& c = client.stats();
  INFO("states " << c.states << ", dropped " << c.dropped << ", timeouts " << c.timeouts << ", naks " << c.naks);
  // Both sides saw bad packets: the host dropped bad replies, the base bad commands
  // (which go unanswered, or NAKed when the damage left a packet of another command).
  CHECK(c.dropped > 0);
  CHECK(c.dropped + c.timeouts + c.naks > 0);
  const auto snap = emu->snapshot(0);
  CHECK(snap.line.corrupted_bytes > 0);
  CHECK(snap.line.dropped_bytes > 0);
  CHECK(states == static_cast<int>(c.states));
  CHECK(c.states + c.dropped + c.timeouts + c.naks == 150);
  // Clean again, every command is answered.
  emu->set_faults(0, {});
  for (int i = 0; i < 10; ++i) CHECK(client.send(simple(Code::gs), &s) == Reply::state);
}

TEST_CASE("a frozen base times out, and answers again once it thaws") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port, {200, 20});
  State s;
  emulator::LineFaults frozen;
  frozen.frozen = true;
  emu->set_faults(0, frozen);
  CHECK(client.send(simple(Code::gs), &s) == Reply::timeout);
  emu->set_faults(0, {});
  CHECK(client.send(simple(Code::gs), &s) == Reply::state);
  CHECK(emu->snapshot(0).line.frozen_bytes > 0);
}

TEST_CASE("conf_tm stops the base by itself when commands stop coming") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  REQUIRE(client.send(conf_tm(1), &s) == Reply::state);
  REQUIRE(client.send(vm(120, 0, 0), &s) == Reply::state);
  // No command from here on: the base stops once a second has passed since the last.
  REQUIRE(eventually([&] { return emu->snapshot(0).base.timeout_stops == 1; }));
  REQUIRE(eventually([&] { return emu->snapshot(0).state.translation_tenth_in_s == 0; }));
  const auto snap = emu->snapshot(0);
  CHECK(snap.last_timeout_stop_s - snap.last_command_s >= 1.0);
  CHECK(snap.pose.position_m.x() > 0.0);
}

TEST_CASE("ws is answered once the base has come to rest") {
  RunningEmulator emu(one_base());
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  Request r;
  std::string error;
  const std::vector<std::int32_t> move{100, 0, 0};
  REQUIRE(make_request(Code::pr, move, "", &r, &error));  // 10 inches ahead
  REQUIRE(client.send(r, &s) == Reply::state);
  const std::vector<std::int32_t> wait{1, 1, 1, 10};
  REQUIRE(make_request(Code::ws, wait, "", &r, &error));
  REQUIRE(client.send(r, &s) == Reply::state);
  CHECK(s.translation_tenth_in_s == 0);
  CHECK(s.x_tenth_in == Approx(100).margin(1));
}

TEST_CASE("the sixteen sonars range the room's walls from the turret's rim") {
  // 2 m from the east wall, 4 m from the north one, 6 from the south, 8 from the west;
  // facing east.
  emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(5.0);
  emulator::EmulatedRobotConfig r;
  r.base.start.position_m = {3.0, 1.0};
  c.robots.push_back(r);
  RunningEmulator emu(c);
  REQUIRE(emu.ok());
  auto port = open_line(emu);
  Client client(*port);
  State s;
  // They fire in order 0 to 15: once 12 (south) has, so has 8 (west).
  REQUIRE(eventually([&] {
    return client.send(simple(Code::gs), &s) == Reply::state && s.sonar_in[0] != 255 && s.sonar_in[4] != 255 &&
           s.sonar_in[12] != 255;
  }));
  const double rim_m = 0.2286;
  CHECK(inches_to_m(s.sonar_in[0]) == Approx(2.0 - rim_m).margin(0.0254));   // east
  CHECK(inches_to_m(s.sonar_in[4]) == Approx(4.0 - rim_m).margin(0.0254));   // north
  CHECK(inches_to_m(s.sonar_in[12]) == Approx(6.0 - rim_m).margin(0.0254));   // south
  CHECK(s.sonar_in[8] == 255);  // west, 8 m off: beyond the sonars' 255 inches
}
