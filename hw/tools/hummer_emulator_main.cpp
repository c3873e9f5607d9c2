// hummer-emulator: Hummers' PC104 stacks and the vehicles they drive (docs/hardware.md),
// each stack's register bus on a pty of its own (hummer/stream_bus.hpp's framing), in
// real time. One vehicle for each --start; each prints the path a robot opens with
// `--hw hummer:serial=PATH`. The chips run in this process, so a robot that dies
// mid-command leaves them to finish it, as the real chips would: a throttle pulse
// ends when its LPES error is reached. Lines on stdin throw the fault switches:
//
//   stuck I ACTUATOR | clutch I ACTUATOR on|off | slip I | lose-pulses I |
//   command-error I ACTUATOR | estop I on|off | clear I | slope S UPHILL_DEG | status | quit
//
// (ACTUATOR: brake, steer or throttle.) With --trace, every vehicle's state goes to a
// CSV file ten times a second. Exit status: 0 stopped (quit, SIGINT, SIGTERM), 2 usage,
// or a pty, link or trace file that cannot be made.

#include "cohort/hw/emulator/bus_server.hpp"
#include "cohort/hw/emulator/emulated_line.hpp"
#include "cohort/hw/emulator/hummer_vehicle.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/stop_with_parent.hpp"

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::hw;
namespace cli = cohort::support::cli;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

struct Hummer {
  std::unique_ptr<emulator::HummerVehicle> vehicle;
  std::unique_ptr<emulator::EmulatedLine> line;
  std::unique_ptr<emulator::BusServer> server;
};

bool parse_numbers(const std::string& text, std::size_t count, std::vector<double>* out) {
  std::stringstream in(text);
  std::string part;
  out->clear();
  while (std::getline(in, part, ',')) {
    double x = 0;
    if (!support::parse_finite_number(part, &x)) return false;
    out->push_back(x);
  }
  return out->size() == count;
}

void print_status(const std::vector<Hummer>& hummers) {
  for (std::size_t i = 0; i < hummers.size(); ++i) {
    const auto& t = hummers[i].vehicle->truth();
    std::printf("hummer-emulator: hummer %zu at (%.3f, %.3f) heading %.1f deg, speed %.3f m/s (%.2f mph), wheels "
                "%.2f deg, brake %.3f, throttle %.4f, t=%.2f s; bus requests %llu\n",
                i, t.x_m, t.y_m, runtime::rad_to_deg(t.heading_rad), t.speed_mps, t.speed_mps / 0.44704,
                t.wheel_angle_deg, t.brake_fraction, t.throttle_fraction, t.time_s,
                static_cast<unsigned long long>(hummers[i].server->requests()));
  }
  std::fflush(stdout);
}

bool parse_actuator(const std::string& word, emulator::Actuator* out) {
  if (word == "brake") *out = emulator::Actuator::brake;
  else if (word == "steer") *out = emulator::Actuator::steer;
  else if (word == "throttle") *out = emulator::Actuator::throttle;
  else return false;
  return true;
}

// One control line from stdin; prints what it did, or why it did nothing.
void control(std::vector<Hummer>& hummers, const std::string& line) {
  std::stringstream in(line);
  std::string verb, index, word, extra;
  in >> verb >> index >> word >> extra;
  if (verb.empty()) return;
  if (verb == "quit") return void(g_stop.store(true));
  if (verb == "status") return print_status(hummers);
  if (verb == "slope") {
    double s = 0, deg = 0;
    if (support::parse_finite_number(index, &s) && s >= 0 && support::parse_finite_number(word, &deg)) {
      for (auto& h : hummers) h.vehicle->set_slope(s, runtime::deg_to_rad(deg));
      std::printf("hummer-emulator: the ground rises %g toward %g deg\n", s, deg);
    } else {
      std::printf("hummer-emulator: '%s': slope S UPHILL_DEG\n", line.c_str());
    }
    std::fflush(stdout);
    return;
  }
  long long i = -1;
  if (!support::parse_whole_number(index, &i) || i < 0 || static_cast<std::size_t>(i) >= hummers.size()) {
    std::printf("hummer-emulator: '%s': which hummer? (0 to %zu)\n", line.c_str(), hummers.size() - 1);
    std::fflush(stdout);
    return;
  }
  emulator::HummerVehicle& v = *hummers[static_cast<std::size_t>(i)].vehicle;
  emulator::Actuator a = emulator::Actuator::brake;
  const bool actuator = parse_actuator(word, &a);
  if (verb == "stuck" && actuator) {
    v.set_stuck(a, true);
    std::printf("hummer-emulator: hummer %lld %s stuck\n", i, word.c_str());
  } else if (verb == "clutch" && actuator && (extra == "on" || extra == "off")) {
    v.set_clutch_engaged(a, extra == "on");
    std::printf("hummer-emulator: hummer %lld %s clutch %s\n", i, word.c_str(), extra.c_str());
  } else if (verb == "slip") {
    v.set_belt_slipping(true);
    std::printf("hummer-emulator: hummer %lld steering belt slipping\n", i);
  } else if (verb == "lose-pulses") {
    v.set_pulses_lost(true);
    std::printf("hummer-emulator: hummer %lld distance pulses lost\n", i);
  } else if (verb == "command-error" && actuator) {
    v.chip(a).inject_command_error();
    std::printf("hummer-emulator: hummer %lld %s chip: the next command an error\n", i, word.c_str());
  } else if (verb == "estop" && (word == "on" || word == "off")) {
    v.set_emergency_stop(word == "on");
    std::printf("hummer-emulator: hummer %lld emergency stop %s\n", i, word == "on" ? "pressed" : "released");
  } else if (verb == "clear") {
    for (auto each : {emulator::Actuator::brake, emulator::Actuator::steer, emulator::Actuator::throttle}) {
      v.set_stuck(each, false);
      v.set_clutch_engaged(each, true);
    }
    v.set_belt_slipping(false);
    v.set_pulses_lost(false);
    std::printf("hummer-emulator: hummer %lld faults cleared\n", i);
  } else {
    std::printf("hummer-emulator: '%s': not a control (stuck, clutch, slip, lose-pulses, command-error, estop, clear, slope, "
                "status, quit)\n",
                line.c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Hummers' PC104 stacks and vehicles, each stack's register bus on a pty (docs/hardware.md)"};
  cli::set_up(app, "hummer-emulator");
  std::vector<std::string> starts;
  std::string link_dir, trace_path;
  double slope = 0.0, uphill_deg = 0.0;
  cli::add_repeatable(app, "--start", &starts, "X,Y,HEADING_DEG: a vehicle, where it stands (repeat for more)")
      ->required();
  app.add_option("--link-dir", link_dir, "Keep links DIR/hummer0, hummer1, ... to the stacks' ptys")->type_name("DIR");
  cli::add_number(app, "--slope", &slope, "The ground's rise over run, >= 0 (0: flat)");
  cli::add_number(app, "--uphill", &uphill_deg, "Where the ground rises, degrees counter-clockwise from +x (0)");
  app.add_option("--trace", trace_path, "Write every vehicle's state to this CSV file, 10 times a second")
      ->type_name("FILE");
  app.footer("Controls on stdin, one a line: stuck I ACTUATOR, clutch I ACTUATOR on|off, slip I, lose-pulses I, "
             "command-error I ACTUATOR, estop I on|off, clear I, slope S UPHILL_DEG, status, quit.\nExit status: 0 stopped, 2 usage "
             "or a pty, link or trace file that cannot be made.");
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  if (!(slope >= 0)) return cli::usage_error(app, "--slope needs a rise over run >= 0");

  std::vector<Hummer> hummers;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    std::vector<double> v;
    if (!parse_numbers(starts[i], 3, &v))
      return cli::usage_error(app, "--start needs X,Y,HEADING_DEG, got '" + starts[i] + "'");
    Hummer h;
    h.vehicle = std::make_unique<emulator::HummerVehicle>(emulator::HummerVehicleDef{
        .x_m = v[0],
        .y_m = v[1],
        .heading_rad = runtime::wrap_angle(runtime::deg_to_rad(v[2])),
        .slope = slope,
        .uphill_heading_rad = runtime::deg_to_rad(uphill_deg)});
    h.line = std::make_unique<emulator::EmulatedLine>(link_dir.empty() ? "" : link_dir + "/hummer" + std::to_string(i),
                                                      i + 1);
    std::string error;
    if (!h.line->plug(&error)) {
      std::fprintf(stderr, "hummer-emulator: hummer %zu: %s\n", i, error.c_str());
      return cli::kExitUsage;
    }
    h.server = std::make_unique<emulator::BusServer>(h.vehicle->bus());
    std::printf("hummer-emulator: hummer %zu on %s\n", i, h.line->path().c_str());
    hummers.push_back(std::move(h));
  }
  std::FILE* trace = nullptr;
  if (!trace_path.empty()) {
    trace = std::fopen(trace_path.c_str(), "w");
    if (!trace) {
      std::fprintf(stderr, "hummer-emulator: cannot write %s\n", trace_path.c_str());
      return cli::kExitUsage;
    }
    std::fprintf(trace, "time_s,hummer,x_m,y_m,heading_deg,speed_mps,wheel_deg,brake,throttle,belt_slip_deg\n");
  }
  std::fflush(stdout);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  cohort::support::stop_with_parent(SIGTERM);  // started by mlab --emulate: stop with it
  bool stdin_open = true;
  std::string pending;
  std::vector<pollfd> fds;
  std::vector<std::uint8_t> replies;
  auto last = std::chrono::steady_clock::now();
  double next_trace_s = 0.0;
  while (!g_stop.load()) {
    fds.clear();
    for (const auto& h : hummers) fds.push_back({h.line->fd(), POLLIN, 0});
    if (stdin_open) fds.push_back({0, POLLIN, 0});
    ::poll(fds.data(), fds.size(), 1);
    // The vehicles run in real time, between the requests.
    const auto now = std::chrono::steady_clock::now();
    const double elapsed_s = std::chrono::duration<double>(now - last).count();
    last = now;
    for (auto& h : hummers) {
      h.vehicle->advance(elapsed_s);
      replies.clear();
      const std::vector<std::uint8_t> got = h.line->receive(0);
      h.server->take(got, &replies);
      if (!replies.empty()) h.line->send(replies, h.vehicle->truth().time_s);
    }
    if (trace && hummers[0].vehicle->truth().time_s >= next_trace_s) {
      next_trace_s += 0.1;
      for (std::size_t i = 0; i < hummers.size(); ++i) {
        const auto& t = hummers[i].vehicle->truth();
        std::fprintf(trace, "%.2f,%zu,%.3f,%.3f,%.2f,%.4f,%.3f,%.4f,%.4f,%.3f\n", t.time_s, i, t.x_m, t.y_m,
                     runtime::rad_to_deg(t.heading_rad), t.speed_mps, t.wheel_angle_deg, t.brake_fraction,
                     t.throttle_fraction, t.belt_slip_deg);
      }
      std::fflush(trace);
    }
    if (!stdin_open || (fds.back().revents & (POLLIN | POLLHUP)) == 0) continue;
    char buffer[256];
    const ssize_t n = ::read(0, buffer, sizeof buffer);
    if (n <= 0) {
      stdin_open = false;  // no more controls; the vehicles run on
      continue;
    }
    pending.append(buffer, static_cast<std::size_t>(n));
    for (auto nl = pending.find('\n'); nl != std::string::npos; nl = pending.find('\n')) {
      control(hummers, pending.substr(0, nl));
      pending.erase(0, nl + 1);
    }
  }
  print_status(hummers);
  if (trace) std::fclose(trace);
  return cli::kExitOk;
}
