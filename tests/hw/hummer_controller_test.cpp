// The LM629 emulator and the Controller class: the command set over the register bus,
// a trajectory followed by the PID on an encoder, command errors detected and reported,
// and LPES turning a stalled motor off.
#include "cohort/hw/emulator/emulated_bus.hpp"
#include "cohort/hw/emulator/lm629_chip.hpp"
#include "cohort/hw/hummer/controller.hpp"
#include "cohort/hw/hummer/lm629.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace cohort::hw;
namespace lm = cohort::hw::hummer::lm629;

namespace {

constexpr std::uint16_t kBase = 0x300;

// A chip on a bus driving a DC motor with an encoder: full drive turns it at
// `full_speed_counts_s`, with a 20 ms lag.
struct Rig {
  emulator::EmulatedBus bus;
  emulator::Lm629Chip chip;
  hummer::Controller controller{bus, kBase, "brake"};
  double position_counts = 0.0;
  double speed_counts_s = 0.0;
  double full_speed_counts_s = 8000.0;
  bool stalled = false;

  Rig() { REQUIRE(bus.map(kBase, 2, &chip)); }
  void run(double seconds) {
    const int samples = static_cast<int>(std::lround(seconds / lm::kSamplePeriodS));
    for (int i = 0; i < samples; ++i) {
      chip.set_encoder(static_cast<std::int32_t>(std::lround(position_counts)));
      chip.sample();
      const double want = stalled ? 0.0 : chip.drive() * full_speed_counts_s;
      speed_counts_s += (want - speed_counts_s) * lm::kSamplePeriodS / 0.02;
      position_counts += speed_counts_s * lm::kSamplePeriodS;
    }
  }
};

const hummer::FilterGains kGains{.kp = 200, .ki = 20, .kd = 800, .integration_limit = 400};

}  // namespace

TEST_CASE("after RESET the chip reads motor off and trajectory complete, and takes gains on UDF") {
  Rig rig;
  REQUIRE(rig.controller.reset());
  hummer::ChipStatus status;
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.motor_off());
  CHECK(status.trajectory_complete());
  REQUIRE(rig.controller.set_filter(kGains));
  REQUIRE(rig.controller.error().empty());
}

TEST_CASE("a position-mode trajectory takes the motor to the position and says it is complete") {
  Rig rig;
  REQUIRE(rig.controller.reset());
  REQUIRE(rig.controller.set_filter(kGains));
  REQUIRE(rig.controller.move({.acceleration_counts_s2 = 20000, .velocity_counts_s = 4000, .position_counts = 2000}));
  hummer::ChipStatus status;
  REQUIRE(rig.controller.read_status(&status));
  CHECK_FALSE(status.motor_off());
  CHECK_FALSE(status.trajectory_complete());
  rig.run(0.3);
  std::int32_t desired = 0;
  REQUIRE(rig.controller.read_desired_position(&desired));
  CHECK(desired > 500);
  CHECK(desired < 2000);
  double velocity = 0;
  REQUIRE(rig.controller.read_desired_velocity(&velocity));
  CHECK(velocity == Approx(4000).margin(50));
  rig.run(1.0);
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.trajectory_complete());
  std::int32_t real = 0;
  REQUIRE(rig.controller.read_real_position(&real));
  CHECK(std::abs(real - 2000) <= 3);
  // Relative to the last target: back by 500.
  REQUIRE(rig.controller.move({.acceleration_counts_s2 = 20000, .velocity_counts_s = 4000, .position_counts = -500,
                               .position_relative = true}));
  rig.run(1.0);
  REQUIRE(rig.controller.read_real_position(&real));
  CHECK(std::abs(real - 1500) <= 3);
}

TEST_CASE("a velocity-mode trajectory runs the motor at the velocity, backward when asked, and stops smoothly") {
  Rig rig;
  REQUIRE(rig.controller.reset());
  REQUIRE(rig.controller.set_filter(kGains));
  REQUIRE(rig.controller.move(
      {.velocity_mode = true, .forward = false, .acceleration_counts_s2 = 20000, .velocity_counts_s = 3000}));
  rig.run(0.5);
  double velocity = 0;
  REQUIRE(rig.controller.read_real_velocity(&velocity));
  CHECK(velocity == Approx(-3000).margin(300));
  REQUIRE(rig.controller.stop_smoothly());
  rig.run(0.5);
  hummer::ChipStatus status;
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.trajectory_complete());
  REQUIRE(rig.controller.read_real_velocity(&velocity));
  CHECK(std::fabs(velocity) < 100);
}

TEST_CASE("a chip's command error is detected, reported with the command, counted and cleared") {
  Rig rig;
  REQUIRE(rig.controller.reset());
  rig.chip.inject_command_error();
  CHECK_FALSE(rig.controller.set_filter(kGains));
  CHECK(rig.controller.error() == "brake: command error after LFIL");
  CHECK(rig.controller.command_errors() == 1);
  hummer::ChipStatus status;
  REQUIRE(rig.controller.read_status(&status));
  CHECK_FALSE(status.command_error());
  CHECK(rig.controller.set_filter(kGains));  // the next command is its own
  // An opcode the chip has not.
  REQUIRE(rig.bus.write(kBase, 0x55));
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.command_error());
}

TEST_CASE("gains loaded by LFIL act only after UDF") {
  Rig rig;
  REQUIRE(rig.controller.reset());
  REQUIRE(rig.controller.move({.acceleration_counts_s2 = 20000, .velocity_counts_s = 4000, .position_counts = 1000}));
  // LFIL by hand, without UDF: no gains, no drive.
  REQUIRE(rig.bus.write(kBase, lm::kLfil));
  for (int b : {0x00, 0x08, 0x00, 0xC8}) REQUIRE(rig.bus.write(kBase + 1, static_cast<std::uint8_t>(b)));
  rig.run(0.2);
  CHECK(rig.chip.drive() == 0.0);
  CHECK(rig.position_counts == 0.0);
  REQUIRE(rig.bus.write(kBase, lm::kUdf));
  rig.run(0.5);
  CHECK(rig.position_counts > 500);
}

TEST_CASE("LPES turns a stalled motor off when the error passes the limit, LPEI only flags it") {
  Rig rig;
  rig.stalled = true;
  REQUIRE(rig.controller.reset());
  REQUIRE(rig.controller.set_filter(kGains));
  REQUIRE(rig.controller.set_position_error_flag(200));
  REQUIRE(rig.controller.move(
      {.velocity_mode = true, .forward = true, .acceleration_counts_s2 = 1e7, .velocity_counts_s = 1000}));
  rig.run(0.3);
  hummer::ChipStatus status;
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.position_error());
  CHECK_FALSE(status.motor_off());
  CHECK(rig.chip.drive() > 0.5);
  // LPES: 1000 counts/s against 400 counts of error: off after 0.4 s.
  REQUIRE(rig.controller.reset());
  REQUIRE(rig.controller.set_filter(kGains));
  REQUIRE(rig.controller.set_position_error_stop(400));
  REQUIRE(rig.controller.move(
      {.velocity_mode = true, .forward = true, .acceleration_counts_s2 = 1e7, .velocity_counts_s = 1000}));
  rig.run(0.38);
  CHECK(rig.chip.drive() > 0.5);
  rig.run(0.04);
  CHECK(rig.chip.drive() == 0.0);
  REQUIRE(rig.controller.read_status(&status));
  CHECK(status.motor_off());
  CHECK(status.position_error());
  CHECK(rig.chip.stats().position_error_stops == 1);
  rig.run(1.0);
  CHECK(rig.chip.drive() == 0.0);  // stays off until the next STT
}
