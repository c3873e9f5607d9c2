// The Hummer classes against the emulated stack and vehicle, in one process: Steer
// reaches its angle and refuses below 1 mph, the Brake moves, a Throttle pulse moves
// the servo as long as it lasts, and Speed holds 5, 10 and 20 mph on the flat, uphill
// and downhill, and stops the vehicle.
#include "cohort/hw/emulator/hummer_vehicle.hpp"
#include "cohort/hw/hummer/brake.hpp"
#include "cohort/hw/hummer/counter.hpp"
#include "cohort/hw/hummer/speed.hpp"
#include "cohort/hw/hummer/stack_map.hpp"
#include "cohort/hw/hummer/steer.hpp"
#include "cohort/hw/hummer/throttle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

using namespace cohort::hw;
using emulator::Actuator;

namespace {

constexpr double kMph = hummer::stack::kMpsPerMph;

struct Rig {
  explicit Rig(const emulator::HummerVehicleDef& def = {})
      : vehicle(def), brake(vehicle.bus()), throttle(vehicle.bus()), counter(vehicle.bus()),
        speed(brake, throttle, counter), steer(vehicle.bus(), speed) {
    REQUIRE(brake.initialize());
    REQUIRE(throttle.initialize());
    REQUIRE(steer.initialize());
  }
  // Runs `cycle` every `period_s` for `seconds`, the vehicle advancing between.
  void run(double seconds, const std::function<void()>& cycle = {}, double period_s = 0.1) {
    const double end = time_s + seconds - 1e-9;
    while (time_s < end) {
      if (cycle) cycle();
      vehicle.advance(period_s);
      time_s += period_s;
    }
  }
  emulator::HummerVehicle vehicle;
  hummer::Brake brake;
  hummer::Throttle throttle;
  hummer::Counter counter;
  hummer::Speed speed;
  hummer::Steer steer;
  double time_s = 0.0;
};

}  // namespace

TEST_CASE("the Brake moves the pedal to where it is set, and releases it") {
  Rig rig;
  REQUIRE(rig.brake.set_fraction(0.5));
  rig.run(1.0);
  double f = 0;
  REQUIRE(rig.brake.read_fraction(&f));
  CHECK(f == Approx(0.5).margin(0.01));
  CHECK(rig.vehicle.truth().brake_fraction == Approx(0.5).margin(0.01));
  REQUIRE(rig.brake.increase(0.2));
  rig.run(1.0);
  CHECK(rig.vehicle.truth().brake_fraction == Approx(0.7).margin(0.01));
  REQUIRE(rig.brake.decrease(0.4));
  rig.run(1.0);
  CHECK(rig.vehicle.truth().brake_fraction == Approx(0.3).margin(0.01));
  REQUIRE(rig.brake.release());
  rig.run(1.0);
  CHECK(rig.vehicle.truth().brake_fraction < 0.01);
}

TEST_CASE("a stuck brake is flagged by its chip's position error") {
  Rig rig;
  rig.vehicle.set_stuck(Actuator::brake, true);
  REQUIRE(rig.brake.set_fraction(0.8));
  rig.run(1.0);
  bool stalled = false;
  REQUIRE(rig.brake.stalled(&stalled));
  CHECK(stalled);
}

TEST_CASE("a Throttle pulse of t seconds moves the servo by t over its full travel time, and it then holds") {
  for (double t : {0.05, 0.3, 0.7}) {
    Rig rig;
    REQUIRE(rig.throttle.pulse(rig.time_s, t, true));
    rig.run(t + 0.5);
    CHECK(rig.vehicle.truth().throttle_fraction == Approx(t / hummer::stack::kThrottleFullTravelS).margin(0.002));
    CHECK(rig.throttle.estimate(rig.time_s) == Approx(t / hummer::stack::kThrottleFullTravelS).margin(1e-9));
    CHECK(rig.vehicle.chip(Actuator::throttle).motor_off());
    const double held = rig.vehicle.truth().throttle_fraction;
    rig.run(5.0);
    CHECK(rig.vehicle.truth().throttle_fraction == held);
  }
  Rig rig;
  REQUIRE(rig.throttle.pulse(0.0, 1.0, true));
  rig.run(1.5);
  REQUIRE(rig.throttle.pulse(rig.time_s, 0.2, false));
  rig.run(0.5);
  CHECK(rig.vehicle.truth().throttle_fraction == Approx(0.4).margin(0.002));
  REQUIRE(rig.throttle.close(rig.time_s));
  rig.run(1.5);
  CHECK(rig.vehicle.truth().throttle_fraction == 0.0);
}

TEST_CASE("a Throttle pulse cut short by the next leaves the estimate where the servo is") {
  Rig rig;
  REQUIRE(rig.throttle.pulse(0.0, 1.0, true));
  rig.run(0.4);
  REQUIRE(rig.throttle.pulse(rig.time_s, 0.1, false));
  rig.run(0.5);
  CHECK(rig.throttle.estimate(rig.time_s) == Approx(0.15).margin(1e-9));
  CHECK(rig.vehicle.truth().throttle_fraction == Approx(0.15).margin(0.003));
}

TEST_CASE("a Throttle close cut short by the next pulse leaves the estimate where the servo is, not closed") {
  Rig rig;
  REQUIRE(rig.throttle.pulse(0.0, 1.2, true));
  rig.run(1.5);
  REQUIRE(rig.vehicle.truth().throttle_fraction == Approx(0.6).margin(0.003));
  REQUIRE(rig.throttle.close(rig.time_s));  // 1.2 s and a margin to close it
  rig.run(0.4);
  REQUIRE(rig.throttle.pulse(rig.time_s, 0.1, true));  // cut short: 0.2 closed
  rig.run(0.5);
  CHECK(rig.throttle.estimate(rig.time_s) == Approx(0.45).margin(1e-9));
  CHECK(rig.vehicle.truth().throttle_fraction == Approx(0.45).margin(0.005));
}

TEST_CASE("Steer refuses to turn the wheel below 1 mph") {
  Rig rig;
  CHECK_FALSE(rig.steer.can_turn());
  CHECK_FALSE(rig.steer.set_angle(20.0));
  CHECK(rig.steer.error() == "steer: not turned below 1 mph (at 0.0 mph)");
  rig.run(2.0);
  CHECK(rig.vehicle.truth().wheel_angle_deg == 0.0);
}

TEST_CASE("Steer reaches its angle within half a degree, either way, and clamps it at 32") {
  Rig rig;
  rig.speed.set_mph(5);
  rig.run(20.0, [&] { rig.speed.update(rig.time_s); });
  REQUIRE(rig.steer.can_turn());
  for (double angle : {20.0, -12.5, 40.0, 0.0}) {
    REQUIRE(rig.steer.set_angle(angle));
    rig.run(4.0, [&] { rig.speed.update(rig.time_s); });
    const double want = std::clamp(angle, -32.0, 32.0);
    CHECK(rig.vehicle.truth().wheel_angle_deg == Approx(want).margin(0.5));
    double read = 0;
    REQUIRE(rig.steer.read_angle(&read));
    CHECK(read == Approx(want).margin(0.5));
  }
}

TEST_CASE("Speed holds 5, 10 and 20 mph within 1 mph on the flat, uphill and downhill after settling") {
  for (double slope : {0.0, 0.06, -0.06}) {
    for (double mph : {5.0, 10.0, 20.0}) {
      CAPTURE(slope, mph);
      // Heading east; the ground rises east (uphill) or west (downhill).
      Rig rig({.slope = std::fabs(slope), .uphill_heading_rad = slope < 0 ? std::numbers::pi : 0.0});
      rig.speed.set_mph(mph);
      rig.run(40.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
      double low = 1e9, high = 0;
      rig.run(20.0, [&] {
        REQUIRE(rig.speed.update(rig.time_s));
        low = std::min(low, rig.vehicle.truth().speed_mps);
        high = std::max(high, rig.vehicle.truth().speed_mps);
      });
      CHECK(low > (mph - 1) * kMph);
      CHECK(high < (mph + 1) * kMph);
    }
  }
}

TEST_CASE("Speed stops the vehicle on a stop, and holds it stopped downhill") {
  Rig rig({.slope = 0.06, .uphill_heading_rad = std::numbers::pi});
  rig.speed.set_mph(20);
  rig.run(30.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  REQUIRE(rig.vehicle.truth().speed_mps > 15 * kMph);
  rig.run(10.0, [&] {
    const bool ok = rig.speed.stop(rig.time_s);
    INFO(rig.speed.error());
    REQUIRE(ok);
  });
  CHECK(rig.vehicle.truth().speed_mps == 0.0);
  CHECK(rig.vehicle.truth().throttle_fraction == 0.0);
  CHECK(rig.vehicle.truth().brake_fraction == Approx(0.5).margin(0.02));
  const double x = rig.vehicle.truth().x_m;
  rig.run(10.0, [&] { REQUIRE(rig.speed.stop(rig.time_s)); });
  CHECK(rig.vehicle.truth().x_m == x);
  // A set speed of 0 does the same.
  rig.speed.set_mph(10);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  REQUIRE(rig.vehicle.truth().speed_mps > 8 * kMph);
  rig.speed.set_mph(0);
  rig.run(10.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  CHECK(rig.vehicle.truth().speed_mps == 0.0);
}

TEST_CASE("Speed finds lost distance pulses and stops the vehicle") {
  Rig rig;
  rig.speed.set_mph(10);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  rig.vehicle.set_pulses_lost(true);
  bool failed = false;
  rig.run(0.5, [&] { failed = !rig.speed.update(rig.time_s) || failed; });
  CHECK(failed);
  CHECK(rig.speed.pulses_lost());
  CHECK(rig.speed.error().find("the pulses are lost") != std::string::npos);
  rig.run(10.0, [&] { rig.speed.update(rig.time_s); });
  CHECK(rig.vehicle.truth().speed_mps == 0.0);
  CHECK(rig.vehicle.truth().throttle_fraction == 0.0);
}

TEST_CASE("Speed takes a cycle held up by a stall of the line, and the empty one after it, for no lost pulses") {
  Rig rig;
  rig.speed.set_mph(10);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  // A cycle stamped on time whose readings come half a second late (the vehicle went
  // on meanwhile), and the next cycle, stamped when it really began, straight after:
  // its counter reading is the same as the late one's.
  rig.vehicle.advance(0.5);
  REQUIRE(rig.speed.update(rig.time_s));
  rig.time_s += 0.5;
  const bool after_stall = rig.speed.update(rig.time_s);
  INFO(rig.speed.error());
  CHECK(after_stall);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  CHECK_FALSE(rig.speed.pulses_lost());
  CHECK(rig.vehicle.truth().speed_mps == Approx(10 * kMph).margin(1 * kMph));
}

TEST_CASE("the Counter reads the compass's heading and the A/D's volts") {
  Rig rig({.heading_rad = std::numbers::pi / 6});  // 30 degrees left of east: compass 60
  double compass = 0;
  REQUIRE(rig.counter.read_compass_deg(&compass));
  CHECK(compass == Approx(60.0).margin(0.2));
  double tpi = 0;
  REQUIRE(rig.counter.read_volts(hummer::stack::kAdThrottlePosition, &tpi));
  CHECK(tpi == Approx(0.5).margin(0.01));
}

TEST_CASE("a stop right after a cycle, with no pulse between them, is no lost pulse") {
  Rig rig;
  rig.speed.set_mph(10);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  REQUIRE(rig.speed.update(rig.time_s));
  CHECK(rig.speed.stop(rig.time_s + 1e-4));  // the body server's safe stop in the same spin
  CHECK_FALSE(rig.speed.pulses_lost());
}

TEST_CASE("a stall of the stack or the host is a missed cycle, not lost pulses") {
  Rig rig;
  rig.speed.set_mph(10);
  rig.run(20.0, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  // The stack stalls 14 s, then counts them all in one cycle of the host.
  REQUIRE(rig.brake.set_fraction(0.05));
  rig.vehicle.advance(14.0);
  rig.run(0.1, [&] { REQUIRE(rig.speed.update(rig.time_s)); });
  REQUIRE(rig.brake.set_fraction(1.0));
  rig.vehicle.advance(14.0);
  REQUIRE(rig.vehicle.truth().speed_mps == 0.0);
  int missed = 1;
  SECTION("the host's next cycle is on time") {}
  SECTION("the host stalls as long, the vehicle stopped meanwhile (the note's 14.22 s at 956.7 mph)") {
    rig.time_s += 14.22;
    missed = 2;
  }
  bool ok = true;
  rig.run(1.0, [&] { ok = rig.speed.update(rig.time_s) && ok; });
  INFO(rig.speed.error());
  CHECK(ok);
  CHECK_FALSE(rig.speed.pulses_lost());
  CHECK(rig.speed.missed_cycles() == static_cast<std::uint64_t>(missed));
  CHECK(rig.speed.mps() < 0.1);  // measured afresh: the vehicle stands
}
