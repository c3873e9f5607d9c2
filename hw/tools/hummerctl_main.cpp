// hummerctl: the report's actuator test program for the Hummer (docs/hardware.md). One
// command to the PC104 stack's classes, then what the stack says: each actuator's
// position, the chips' status bytes, the speed and the compass.
//
//   hummerctl [--emulate | --serial DEVICE | --port DEVICE] steer DEG | brake PERCENT% |
//             release | throttle SECONDS s | speed MPH mph | estop | status
//
// estop stops the vehicle as the robot's body does on its emergency stop: the throttle
// closed and the brake pressed to a steady stop, held until it stands. status also
// says whether the e-stop's loop is closed (run) or open (stop).
//
// --emulate runs the classes against the emulated stack and vehicle in this process, in
// simulated time. Exit status: 0 done; 1 the command not carried out: a device error
// ("hummerctl: device error: ..."), or a request the vehicle's state makes unsafe,
// refused by the classes' own rule ("hummerctl: refused: ...": Steer at a standstill);
// 2 usage or a bus that cannot be opened.

#include "cohort/hw/emulator/hummer_vehicle.hpp"
#include "cohort/hw/hummer/hummer_stack.hpp"
#include "cohort/hw/hummer/port_io_bus.hpp"
#include "cohort/hw/hummer/stack_map.hpp"
#include "cohort/hw/hummer/stream_bus.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/parse_number.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace cohort;
using namespace cohort::hw;
namespace cli = cohort::support::cli;
namespace stack = cohort::hw::hummer::stack;

namespace {

// Time as the program sees it: the emulator's, advanced by waiting, or the wall's.
class Time {
 public:
  explicit Time(emulator::HummerVehicle* vehicle) : vehicle_(vehicle), start_(std::chrono::steady_clock::now()) {}
  double now_s() const {
    if (vehicle_) return vehicle_->truth().time_s;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void wait(double seconds) const {
    if (vehicle_) vehicle_->advance(seconds);
    else std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  }

 private:
  emulator::HummerVehicle* vehicle_;
  std::chrono::steady_clock::time_point start_;
};

// "50%", "50 %", "0.3s", "5mph": the number of `words` with `unit` after it or on it.
bool number_with_unit(const std::vector<std::string>& words, const std::string& unit, double* out) {
  std::string joined;
  for (const auto& w : words) joined += w;
  if (joined.size() > unit.size() && joined.compare(joined.size() - unit.size(), unit.size(), unit) == 0) {
    joined.erase(joined.size() - unit.size());
  }
  return support::parse_finite_number(joined, out);
}

// What the stack says, from its chips and the counter board.
bool print_status(hummer::RegisterBus& bus, const Time& time, const hummer::Throttle* throttle) {
  hummer::Controller brake(bus, stack::kBrakePort, "brake");
  hummer::Controller steer(bus, stack::kSteerPort, "steer");
  hummer::Controller throttle_chip(bus, stack::kThrottlePort, "throttle");
  hummer::Counter counter(bus);
  hummer::ChipStatus b, s, t;
  std::int32_t brake_counts = 0, steer_counts = 0;
  std::uint32_t pulses0 = 0, pulses1 = 0;
  double compass = 0, tpi = 0, estop_v = 0;
  const double t0 = time.now_s();
  if (!brake.read_status(&b) || !steer.read_status(&s) || !throttle_chip.read_status(&t) ||
      !brake.read_real_position(&brake_counts) || !steer.read_real_position(&steer_counts)) {
    const std::string& e = !brake.error().empty() ? brake.error() : !steer.error().empty() ? steer.error()
                                                                                           : throttle_chip.error();
    std::fprintf(stderr, "hummerctl: device error: %s\n", e.c_str());
    return false;
  }
  if (!counter.read_pulses(&pulses0) || !counter.read_compass_deg(&compass) ||
      !counter.read_volts(stack::kAdThrottlePosition, &tpi) || !counter.read_volts(stack::kAdEmergencyStop, &estop_v)) {
    std::fprintf(stderr, "hummerctl: device error: %s\n", counter.error().c_str());
    return false;
  }
  time.wait(0.5);
  if (!counter.read_pulses(&pulses1)) {
    std::fprintf(stderr, "hummerctl: device error: %s\n", counter.error().c_str());
    return false;
  }
  const double mps = (pulses1 - pulses0) / stack::kDistancePulsesPerM / std::max(time.now_s() - t0, 1e-3);
  std::printf("hummerctl: brake %.1f%% (encoder %d counts)  chip 0x%02X\n",
              100.0 * brake_counts / stack::kBrakeFullCounts, brake_counts, b.byte);
  std::printf("hummerctl: steer %.2f deg (encoder %d counts)  chip 0x%02X\n", steer_counts / stack::kSteerCountsPerDeg,
              steer_counts, s.byte);
  if (throttle) {
    std::printf("hummerctl: throttle %.1f%% (from the pulses; TPI %.2f V)  chip 0x%02X\n",
                100.0 * throttle->estimate(time.now_s()), tpi, t.byte);
  } else {
    std::printf("hummerctl: throttle not known (no encoder; TPI %.2f V)  chip 0x%02X\n", tpi, t.byte);
  }
  std::printf("hummerctl: speed %.2f mph (%.3f m/s), compass %.1f deg, %u distance pulses\n", mps / stack::kMpsPerMph,
              mps, compass, pulses1);
  std::printf("hummerctl: e-stop loop %s (%.1f V)\n",
              estop_v >= stack::kEmergencyStopThresholdV ? "closed: run" : "OPEN: stop", estop_v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The Hummer's actuator test program: one command to its PC104 stack, then its state (docs/hardware.md)"};
  cli::set_up(app, "hummerctl");
  bool emulate = false;
  std::string serial, port = "/dev/port";
  double seconds = 10.0;
  std::string command;
  std::vector<std::string> words;
  app.add_flag("--emulate", emulate, "Against the emulated stack and vehicle, in this process");
  app.add_option("--serial", serial, "The stack's register bus over this line (hummer-emulator's pty)")
      ->type_name("DEVICE");
  app.add_option("--port", port, "Port I/O through this device (/dev/port)")->type_name("DEVICE");
  cli::add_number(app, "--seconds", &seconds, "speed: how long to hold it before stopping (10)");
  app.add_option("command", command, "steer, brake, release, throttle, speed, estop or status")->required();
  app.add_option("value", words, "steer DEG (-32..32, + left), brake PERCENT%, throttle SECONDS s (< 0 closes), "
                                 "speed MPH mph");
  app.footer("Exit status: 0 done; 1 not carried out: a device error, or refused by the classes' safety rule "
             "(steer standing: Steer turns the wheels at 1 mph or more); 2 usage or a bus that cannot be opened.");
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  if (emulate && !serial.empty()) return cli::usage_error(app, "--emulate or --serial, not both");
  if (!(seconds > 0)) return cli::usage_error(app, "--seconds needs a time > 0");

  double value = 0;
  const bool needs_value = command == "steer" || command == "brake" || command == "throttle" || command == "speed";
  if (command != "release" && command != "status" && command != "estop" && !needs_value)
    return cli::usage_error(app, "no such command: '" + command + "'");
  if (!needs_value && !words.empty()) return cli::usage_error(app, command + " takes no value");
  if (command == "steer" && !number_with_unit(words, "deg", &value))
    return cli::usage_error(app, "steer needs an angle in degrees");
  if (command == "brake" && (!number_with_unit(words, "%", &value) || value < 0 || value > 100))
    return cli::usage_error(app, "brake needs a percentage, 0% to 100%");
  if (command == "throttle" && (!number_with_unit(words, "s", &value) || value == 0 ||
                                std::fabs(value) > hummer::Throttle::kMaxPulseS))
    return cli::usage_error(app, "throttle needs seconds (0 < |S| <= 2.5; < 0 closes), as 0.3s");
  if (command == "speed" && (!number_with_unit(words, "mph", &value) || value < 0 || value > 20))
    return cli::usage_error(app, "speed needs miles per hour, 0 to 20, as 5mph");

  std::unique_ptr<emulator::HummerVehicle> vehicle;
  std::unique_ptr<hummer::RegisterBus> owned;
  hummer::RegisterBus* bus = nullptr;
  std::string error;
  if (emulate) {
    vehicle = std::make_unique<emulator::HummerVehicle>(emulator::HummerVehicleDef{});
    bus = &vehicle->bus();
  } else if (!serial.empty()) {
    owned = hummer::StreamBus::open(serial, 1000, &error);
  } else {
    owned = hummer::PortIoBus::open(port, &error);
  }
  if (owned) bus = owned.get();
  if (!bus) {
    std::fprintf(stderr, "hummerctl: %s\n", error.c_str());
    return cli::kExitUsage;
  }
  const Time time(vehicle.get());
  if (command == "status") return print_status(*bus, time, nullptr) ? cli::kExitOk : cli::kExitBadInput;

  auto s = hummer::HummerStack::open(*bus, &error);
  if (!s) {
    std::fprintf(stderr, "hummerctl: device error: %s\n", error.c_str());
    return cli::kExitBadInput;
  }
  time.wait(2.5);  // the set-up's closing pulse
  auto failed = [&](const std::string& why) {
    std::fprintf(stderr, "hummerctl: device error: %s\n", why.c_str());
    print_status(*bus, time, &s->throttle);
    return cli::kExitBadInput;
  };
  if (command == "steer") {
    // The Steer class's rule, not a fault: the wheels are not turned standing.
    if (!s->steer.can_turn()) {
      std::fprintf(stderr,
                   "hummerctl: refused: steer %g deg: the wheels are not turned below %.0f mph (the Steer class's "
                   "safety rule: standing, the belt would slip); the vehicle goes %.1f mph. The stack is sound: "
                   "drive first (speed), or steer from a robot executable, which turns them once it goes.\n",
                   value, hummer::Steer::kMinSpeedMph, s->speed.mph());
      print_status(*bus, time, &s->throttle);
      return cli::kExitBadInput;
    }
    if (!s->steer.set_angle(value)) return failed(s->steer.error());
    time.wait(3.0);
  } else if (command == "brake" || command == "release") {
    if (!s->brake.set_fraction(command == "brake" ? value / 100.0 : 0.0)) return failed(s->brake.error());
    time.wait(1.0);
  } else if (command == "throttle") {
    if (!s->throttle.pulse(time.now_s(), std::fabs(value), value > 0)) return failed(s->throttle.error());
    time.wait(std::fabs(value) + 0.3);
  } else if (command == "estop") {
    const double give_up = time.now_s() + 30.0;
    do {
      if (!s->speed.stop(time.now_s())) return failed(s->speed.error());
      time.wait(0.1);
    } while ((s->speed.mps() > 0.0 || s->brake.commanded_fraction() < 0.5) && time.now_s() < give_up);
    std::printf("hummerctl: emergency stop: throttle closed, brake on, stopped at t=%.1f s\n", time.now_s());
  } else if (command == "speed") {
    s->speed.set_mph(value);
    const double until = time.now_s() + seconds;
    double next_print = time.now_s();
    while (time.now_s() < until) {
      if (!s->speed.update(time.now_s())) return failed(s->speed.error());
      if (time.now_s() >= next_print) {
        std::printf("hummerctl: t=%.1f s  speed %.2f mph  throttle %.1f%%  brake %.1f%%\n", time.now_s(),
                    s->speed.mph(), 100.0 * s->throttle.estimate(time.now_s()),
                    100.0 * s->brake.commanded_fraction());
        next_print += 1.0;
      }
      time.wait(0.1);
    }
    // Then a stop, held until the vehicle stands.
    const double give_up = time.now_s() + 30.0;
    do {
      if (!s->speed.stop(time.now_s())) return failed(s->speed.error());
      time.wait(0.1);
    } while (s->speed.mps() > 0.0 && time.now_s() < give_up);
    std::printf("hummerctl: stopped at t=%.1f s\n", time.now_s());
  }
  return print_status(*bus, time, &s->throttle) ? cli::kExitOk : cli::kExitBadInput;
}
