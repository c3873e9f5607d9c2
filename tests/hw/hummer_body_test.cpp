// The Hummer as a robot's body against the emulated stack and vehicle, in one process:
// steer-and-speed and heading-and-speed commands, the command timeout braking it to a
// stop through the body server, and the faults (a chip's command error, a slipping
// belt, lost counter pulses) each detected, reported and ending in a safe stop.
#include "cohort/body/body_server.hpp"
#include "cohort/hw/emulator/hummer_vehicle.hpp"
#include "cohort/hw/hummer/hummer_body.hpp"
#include "cohort/hw/hummer/stack_map.hpp"
#include "cohort/lcmt_command.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/exec/manual_clock.hpp"
#include "cohort/runtime/lcm/convert.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <functional>

using namespace cohort;
using namespace cohort::hw;
using emulator::Actuator;

namespace {

constexpr double kMph = hummer::stack::kMpsPerMph;

struct Rig {
  explicit Rig(const emulator::HummerVehicleDef& def = {}) : vehicle(def) {
    std::string error;
    auto stack = hummer::HummerStack::open(vehicle.bus(), &error);
    INFO(error);
    REQUIRE(stack);
    hummer::HummerBodyConfig config;
    config.start_position_m = {def.x_m, def.y_m};
    body = hummer::HummerBody::create(std::move(stack), config, &error);
    REQUIRE(body);
  }
  // The server's cycle at 10 Hz for `seconds`, `each` first.
  void run(double seconds, const std::function<void()>& each = {}) {
    const double end = time_s + seconds - 1e-9;
    while (time_s < end) {
      if (each) each();
      runtime::Perception p;
      sensed = body->sense(time_s, p);
      if (sensed) last = p;
      vehicle.advance(0.1);
      time_s += 0.1;
    }
  }
  const emulator::HummerTruth& truth() const { return vehicle.truth(); }
  emulator::HummerVehicle vehicle;
  std::unique_ptr<hummer::HummerBody> body;
  runtime::Perception last;
  bool sensed = false;
  double time_s = 0.0;
};

runtime::Command steer_speed(double steer_deg, double speed_mps) {
  runtime::Command c;
  c.mode = runtime::CommandMode::steer_speed;
  c.steer_rad = runtime::deg_to_rad(steer_deg);
  c.speed_mps = speed_mps;
  return c;
}

std::string fault_of(const hummer::HummerBody& body) {
  std::string why;
  body.faulted(&why);
  return why;
}

// Drives at 10 mph straight ahead for 20 s.
void get_going(Rig& rig) {
  rig.body->act(rig.time_s, steer_speed(0.0, 10 * kMph));
  rig.run(20.0);
  REQUIRE(rig.sensed);
  REQUIRE(rig.truth().speed_mps == Approx(10 * kMph).margin(1 * kMph));
}

}  // namespace

TEST_CASE("a steer-and-speed command drives the Hummer at its speed on its wheels' angle, its pose reckoned") {
  Rig rig({.x_m = 5.0, .y_m = -3.0});
  rig.body->act(0.0, steer_speed(12.0, 4.0));
  rig.run(30.0, [&] { rig.body->act(rig.time_s, steer_speed(12.0, 4.0)); });
  REQUIRE(rig.sensed);
  CHECK(rig.truth().speed_mps == Approx(4.0).margin(0.45));
  CHECK(rig.truth().wheel_angle_deg == Approx(12.0).margin(0.5));
  CHECK(runtime::rad_to_deg(rig.last.steer_rad) == Approx(12.0).margin(0.5));
  CHECK(rig.last.speed_mps == Approx(rig.truth().speed_mps).margin(0.2));
  // Dead reckoning from the compass and the pulses follows the vehicle round its circles.
  CHECK(rig.last.pose.position_m.x() == Approx(rig.truth().x_m).margin(1.0));
  CHECK(rig.last.pose.position_m.y() == Approx(rig.truth().y_m).margin(1.0));
  // (The perception is 0.1 s older than the truth: 1.5 degrees of the turn.)
  CHECK(runtime::wrap_angle(rig.last.pose.heading_rad - rig.truth().heading_rad) == Approx(-0.026).margin(0.01));
}

TEST_CASE("a velocity command (the operator's compass heading and speed) is held by the heading loop") {
  Rig rig;  // facing east
  runtime::Command north;
  north.velocity_mps = {0.0, 5 * kMph};
  rig.body->act(0.0, north);
  rig.run(40.0);
  REQUIRE(rig.sensed);
  CHECK(runtime::rad_to_deg(runtime::wrap_angle(rig.truth().heading_rad - runtime::kPi / 2)) == Approx(0.0).margin(3.0));
  CHECK(rig.truth().speed_mps == Approx(5 * kMph).margin(1 * kMph));
}

TEST_CASE("no command for 250 ms puts the Hummer in its safe state: throttle closed, braked to a stop") {
  emulator::HummerVehicle vehicle({});
  std::string error;
  auto stack = hummer::HummerStack::open(vehicle.bus(), &error);
  REQUIRE(stack);
  auto body = hummer::HummerBody::create(std::move(stack), {}, &error);
  REQUIRE(body);
  ::lcm::LCM bus{"memq://"};
  runtime::exec::ManualClock clock{1'000'000'000};
  body::BodyServerConfig config;
  config.shared_lcm = &bus;
  config.rate_hz = 10.0;
  config.command_timeout_s = hummer::kCommandTimeoutS;
  auto server = body::BodyServer::create({{0, body.get()}}, config, clock, &error);
  REQUIRE(server);
  auto run = [&](double seconds, bool commanding) {
    for (int i = 0; i < static_cast<int>(seconds * 100 + 0.5); ++i) {
      if (commanding && i % 10 == 0) {
        lcmt_command m;
        runtime::lcm::to_message(steer_speed(0.0, 10 * kMph), 0, 0.0, 0, m);
        bus.publish(lcmtypes::robot_channel(0, lcmtypes::RobotChannel::command), &m);
      }
      clock.advance(10'000'000);
      server->spin_once(0);
      vehicle.advance(0.01);
    }
  };
  run(25.0, true);
  REQUIRE(vehicle.truth().speed_mps == Approx(10 * kMph).margin(1 * kMph));
  CHECK_FALSE(server->safe(0));
  run(0.1, false);                // 0.2 s since the last command
  CHECK_FALSE(server->safe(0));
  run(0.1, false);
  CHECK(server->safe(0));
  run(10.0, false);
  CHECK(vehicle.truth().speed_mps == 0.0);
  CHECK(vehicle.truth().throttle_fraction == 0.0);
  CHECK(vehicle.truth().brake_fraction > 0.4);
}

TEST_CASE("a chip's command error is detected, reported and ends in a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.chip(Actuator::steer).inject_command_error();
  rig.run(0.2);
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body).rfind("hummer: steer: command error after ", 0) == 0);
  rig.run(10.0, [&] { rig.body->act(rig.time_s, steer_speed(0.0, 10 * kMph)); });  // latched: commands change nothing
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().throttle_fraction == 0.0);
  CHECK(rig.truth().brake_fraction > 0.4);
}

TEST_CASE("a slipping steering belt is detected from the compass, reported and ends in a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_belt_slipping(true);
  rig.body->act(rig.time_s, steer_speed(15.0, 10 * kMph));
  rig.run(5.0);
  CHECK_FALSE(rig.sensed);
  CHECK(rig.truth().wheel_angle_deg == Approx(7.5).margin(0.5));  // half of what the encoder says
  CHECK(fault_of(*rig.body).rfind("hummer: steer: the belt slips", 0) == 0);
  rig.run(10.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().throttle_fraction == 0.0);
}

TEST_CASE("a steady turn with a sound belt is no fault") {
  Rig rig;
  get_going(rig);
  rig.body->act(rig.time_s, steer_speed(15.0, 10 * kMph));
  rig.run(20.0);
  CHECK(rig.sensed);
  CHECK_FALSE(rig.body->faulted(nullptr));
}

TEST_CASE("lost counter pulses are detected, reported and end in a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_pulses_lost(true);
  rig.run(0.5);
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body).rfind("hummer: counter: no distance pulse", 0) == 0);
  rig.run(10.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().throttle_fraction == 0.0);
}

TEST_CASE("a turn of the wheels still running when the vehicle stops is stopped where they are: the belt does not slip") {
  Rig rig;
  rig.body->act(rig.time_s, steer_speed(0.0, 3 * kMph));
  rig.run(15.0);
  REQUIRE(rig.truth().speed_mps > 1.5 * kMph);
  // A full turn takes the wheels over 1.5 s; the stop comes 0.3 s into it.
  rig.body->act(rig.time_s, steer_speed(30.0, 3 * kMph));
  rig.run(0.3);
  rig.body->act(rig.time_s, steer_speed(30.0, 0.0));
  rig.run(10.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().wheel_angle_deg > 2.0);
  CHECK(rig.truth().wheel_angle_deg < 20.0);
  CHECK(std::fabs(rig.truth().belt_slip_deg) < 0.5);
  CHECK(std::fabs(rig.last.steer_rad - runtime::deg_to_rad(rig.truth().wheel_angle_deg)) < runtime::deg_to_rad(0.5));
  CHECK_FALSE(rig.body->faulted(nullptr));
}

TEST_CASE("a stuck throttle is detected by its TPI, reported and ends in a safe stop, the brake holding the engine") {
  Rig rig;
  get_going(rig);
  rig.body->act(rig.time_s, steer_speed(0.0, 20 * kMph));  // the Speed opens it to gather speed
  rig.run(1.0);
  const double stuck_at = rig.truth().throttle_fraction;
  REQUIRE(stuck_at > 0.2);
  rig.vehicle.set_stuck(Actuator::throttle, true);
  rig.body->act(rig.time_s, steer_speed(0.0, 3 * kMph));  // the Speed closes it: the servo stays
  rig.run(5.0);
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body).rfind("hummer: throttle: the servo does not follow its pulses", 0) == 0);
  CHECK(fault_of(*rig.body).find("(stuck, or the clutch is out)") != std::string::npos);
  rig.run(15.0);
  CHECK(rig.truth().throttle_fraction == Approx(stuck_at).margin(1e-9));
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().brake_fraction > 0.4);
}

TEST_CASE("the throttle's clutch out is detected by its TPI, reported and ends in a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_clutch_engaged(Actuator::throttle, false);
  rig.body->act(rig.time_s, steer_speed(0.0, 18 * kMph));  // the pulses open it: the servo stays
  rig.run(5.0);
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body).rfind("hummer: throttle: the servo does not follow its pulses", 0) == 0);
  rig.run(15.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().brake_fraction > 0.4);
}

TEST_CASE("the brake's clutch out is detected by its potentiometer, reported, and the vehicle rolls to a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_clutch_engaged(Actuator::brake, false);
  rig.body->act(rig.time_s, steer_speed(0.0, 0.0));  // a stop: the brake is pressed, the pedal does not move
  rig.run(5.0);
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body).rfind("hummer: brake: the pedal stands at 0% (potentiometer)", 0) == 0);
  CHECK(fault_of(*rig.body).find("(the clutch is out)") != std::string::npos);
  rig.run(60.0);  // no brake: the throttle closed, it rolls to a stop
  CHECK(rig.truth().throttle_fraction == 0.0);
  CHECK(rig.truth().speed_mps == 0.0);
}

TEST_CASE("the steering's clutch out is detected from the compass, reported and ends in a safe stop") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_clutch_engaged(Actuator::steer, false);
  rig.body->act(rig.time_s, steer_speed(15.0, 10 * kMph));
  rig.run(5.0);
  CHECK_FALSE(rig.sensed);
  CHECK(rig.truth().wheel_angle_deg == Approx(0.0).margin(0.1));
  CHECK(fault_of(*rig.body).rfind("hummer: steer: the belt slips or the clutch is out", 0) == 0);
  rig.run(10.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().throttle_fraction == 0.0);
}

TEST_CASE("the emergency stop brakes the Hummer to a stop, throttle closed, reported, and no command moves it after") {
  Rig rig;
  get_going(rig);
  rig.vehicle.set_emergency_stop(true);
  rig.run(0.2);  // the loop's volts are read in the next cycle
  CHECK_FALSE(rig.sensed);
  CHECK(fault_of(*rig.body) == "hummer: emergency stop: the e-stop's loop is open (0.0 V)");
  rig.run(10.0);
  CHECK(rig.truth().speed_mps == 0.0);
  CHECK(rig.truth().throttle_fraction == 0.0);
  CHECK(rig.truth().brake_fraction > 0.4);
  // Released, it stays stopped: the robot is restarted to drive again.
  rig.vehicle.set_emergency_stop(false);
  const double x = rig.truth().x_m;
  rig.run(5.0, [&] { rig.body->act(rig.time_s, steer_speed(0.0, 10 * kMph)); });
  CHECK_FALSE(rig.sensed);
  CHECK(rig.truth().x_m == x);
}

TEST_CASE("a throttle estimate drifted off the servo (pulses' timing over a slow bus) is corrected to the TPI, no fault") {
  Rig rig;
  get_going(rig);
  rig.body->stack().throttle.correct(rig.time_s, rig.truth().throttle_fraction + 0.5);
  rig.run(3.0);
  CHECK(rig.sensed);
  CHECK_FALSE(rig.body->faulted(nullptr));
  CHECK(rig.body->stack().throttle.estimate(rig.time_s) == Approx(rig.truth().throttle_fraction).margin(0.02));
  CHECK(rig.truth().speed_mps == Approx(10 * kMph).margin(1 * kMph));
}
