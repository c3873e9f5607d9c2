// nomad-emulator: Nomad 150 bases on ptys, answering their serial protocol as the
// bases would, in an overlay's scene (docs/hardware.md). One base for each --start;
// each prints the path a driver opens; with --vision each has a Cognachrome board on a
// second pty too. Lines on stdin throw the fault switches while it runs (a "-vision"
// verb for the board's line):
//
//   unplug I | plug I | freeze I | thaw I | drop I RATE | corrupt I RATE |
//   delay I SECONDS | clear I | unplug-vision I | plug-vision I | status | quit
//
// Exit status: 0 stopped (quit, SIGINT, SIGTERM), 1 an overlay with errors, 2 usage,
// or an overlay, pty or link that cannot be made.

#include "cohort/hw/emulator/emulator.hpp"
#include "cohort/hw/nomad/describe.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/odl/scene.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/stop_with_parent.hpp"

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::hw;
namespace cli = cohort::support::cli;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// "X,Y,HEADING_DEG" into a pose; false for anything else.
bool parse_pose(const std::string& text, runtime::Pose2* out) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    double x = 0;
    if (!support::parse_finite_number(part, &x)) return false;
    v.push_back(x);
  }
  if (v.size() != 3) return false;
  out->position_m = {v[0], v[1]};
  out->heading_rad = runtime::wrap_angle(runtime::deg_to_rad(v[2]));
  return true;
}

void print_status(emulator::Emulator& emu) {
  for (std::size_t i = 0; i < emu.size(); ++i) {
    const auto s = emu.snapshot(i);
    std::printf("nomad-emulator: base %zu %s at (%.3f, %.3f) heading %.1f deg, t=%.2f s; requests %llu, naks %llu, "
                "timeout stops %llu, blocked steps %llu; line in %llu out %llu bytes, dropped %llu, corrupted %llu, "
                "delayed %llu, unplugged %llu times; bad packets from the host %llu; vision frames %llu\n",
                i, s.plugged ? ("on " + s.path).c_str() : "unplugged", s.pose.position_m.x(), s.pose.position_m.y(),
                runtime::rad_to_deg(s.pose.heading_rad), s.time_s, static_cast<unsigned long long>(s.base.requests),
                static_cast<unsigned long long>(s.base.naks), static_cast<unsigned long long>(s.base.timeout_stops),
                static_cast<unsigned long long>(s.base.blocked_steps), static_cast<unsigned long long>(s.line.bytes_in),
                static_cast<unsigned long long>(s.line.bytes_out),
                static_cast<unsigned long long>(s.line.dropped_bytes),
                static_cast<unsigned long long>(s.line.corrupted_bytes),
                static_cast<unsigned long long>(s.line.delayed_sends), static_cast<unsigned long long>(s.line.unplugs),
                static_cast<unsigned long long>(s.decoder.dropped()), static_cast<unsigned long long>(s.frames));
  }
  std::fflush(stdout);
}

// One control line from stdin; prints what it did, or why it did nothing.
void control(emulator::Emulator& emu, const std::string& line, std::vector<emulator::LineFaults>& faults) {
  std::stringstream in(line);
  std::string verb;
  in >> verb;
  emulator::Line which = emulator::Line::base;
  if (const auto dash = verb.find("-vision"); dash != std::string::npos && dash + 7 == verb.size()) {
    which = emulator::Line::vision;
    verb.erase(dash);
  }
  const char* what = which == emulator::Line::base ? "base" : "vision";
  if (verb.empty()) return;
  if (verb == "quit") return void(g_stop.store(true));
  if (verb == "status") return print_status(emu);
  long long i = -1;
  std::string index, value;
  in >> index >> value;
  if (!support::parse_whole_number(index, &i) || i < 0 || static_cast<std::size_t>(i) >= emu.size()) {
    std::printf("nomad-emulator: '%s': which base? (0 to %zu)\n", line.c_str(), emu.size() - 1);
    std::fflush(stdout);
    return;
  }
  const auto k = static_cast<std::size_t>(i);
  emulator::LineFaults& f = faults[k];
  double x = 0;
  const bool number = support::parse_finite_number(value, &x) && x >= 0;
  if (verb == "unplug") {
    emu.unplug(k, which);
    std::printf("nomad-emulator: %s %zu unplugged\n", what, k);
  } else if (verb == "plug") {
    std::string error;
    if (emu.plug(k, &error, which)) std::printf("nomad-emulator: %s %zu on %s\n", what, k, emu.path(k, which).c_str());
    else std::printf("nomad-emulator: %s %zu: %s\n", what, k, error.c_str());
  } else if (which == emulator::Line::vision) {
    std::printf("nomad-emulator: '%s': the vision line takes unplug-vision and plug-vision\n", line.c_str());
  } else if (verb == "freeze" || verb == "thaw") {
    f.frozen = verb == "freeze";
    emu.set_faults(k, f);
    std::printf("nomad-emulator: base %zu %s\n", k, f.frozen ? "frozen" : "thawed");
  } else if ((verb == "drop" || verb == "corrupt") && number && x <= 1.0) {
    (verb == "drop" ? f.drop_rate : f.corrupt_rate) = x;
    emu.set_faults(k, f);
    std::printf("nomad-emulator: base %zu %s rate %g\n", k, verb.c_str(), x);
  } else if (verb == "delay" && number) {
    f.delay_s = x;
    emu.set_faults(k, f);
    std::printf("nomad-emulator: base %zu replies %g s late\n", k, x);
  } else if (verb == "clear") {
    f = {};
    emu.set_faults(k, f);
    std::printf("nomad-emulator: base %zu faults cleared\n", k);
  } else {
    std::printf("nomad-emulator: '%s': not a control (unplug, plug, freeze, thaw, drop, corrupt, delay, clear, "
                "status, quit)\n",
                line.c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Nomad 150 bases on ptys, answering their serial protocol in an overlay's scene (docs/hardware.md)"};
  cli::set_up(app, "nomad-emulator");
  std::string overlay_path, link_dir;
  std::vector<std::string> starts;
  std::uint64_t seed = 1;
  bool solid_boundaries = false;
  bool vision = false;
  std::vector<std::string> tapes, channels;
  double fov_deg = 60.0;
  emulator::LineFaults initial;
  app.add_option("--overlay", overlay_path, "The ODL overlay the bases are in (none: an empty plane)")->type_name("FILE");
  cli::add_repeatable(app, "--start", &starts, "X,Y,HEADING_DEG: a base, where it is switched on (repeat for more)")
      ->required();
  app.add_option("--link-dir", link_dir, "Keep links DIR/nomad0, nomad1, ... to the bases' ptys")->type_name("DIR");
  app.add_option("--seed", seed, "Seeds the line faults (1)")->type_name("N");
  app.add_flag("--solid-boundaries", solid_boundaries, "The overlay's BOUNDARY lines are walls");
  app.add_flag("--vision", vision, "A Cognachrome board on every base's turret, each on a pty of its own");
  cli::add_repeatable(app, "--tape", &tapes, "I=COLOUR: base I wears tape of this colour (for the others' cameras)");
  cli::add_repeatable(app, "--channel", &channels, "C=COLOUR: the boards' channel C (a, b, c) is trained on it "
                      "(a=red, b=green, c=blue)");
  cli::add_number(app, "--fov", &fov_deg, "The cameras' horizontal field of view, degrees (60)");
  cli::add_number(app, "--drop", &initial.drop_rate, "Every line: bytes lost at this rate, 0..1 (0)");
  cli::add_number(app, "--corrupt", &initial.corrupt_rate, "Every line: bytes corrupted at this rate, 0..1 (0)");
  cli::add_number(app, "--delay", &initial.delay_s, "Every line: replies this many seconds late (0)");
  app.footer("Controls on stdin, one a line: unplug I, plug I, freeze I, thaw I, drop I RATE, corrupt I RATE, "
             "delay I SECONDS, clear I, unplug-vision I, plug-vision I, status, quit.\nExit status: 0 stopped, 1 an overlay with errors, 2 usage or an "
             "overlay, pty or link that cannot be made.");
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  if (initial.drop_rate < 0 || initial.drop_rate > 1 || initial.corrupt_rate < 0 || initial.corrupt_rate > 1 ||
      initial.delay_s < 0)
    return cli::usage_error(app, "--drop and --corrupt take a rate in 0..1, --delay seconds >= 0");

  emulator::EmulatorConfig config;
  config.seed = seed;
  if (!overlay_path.empty()) {
    odl::Overlay overlay;
    support::Diagnostics diagnostics;
    bool unreadable = false;
    if (!odl::load_overlay(overlay_path, &overlay, diagnostics, &unreadable)) {
      std::fprintf(stderr, "%s", diagnostics.render().c_str());
      return unreadable ? cli::kExitUsage : cli::kExitBadInput;
    }
    odl::SceneOptions options;
    options.solid_boundaries = solid_boundaries;
    std::string error;
    if (!odl::build_overlay_scene(overlay, options, &config.scene, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return cli::kExitBadInput;
    }
  }
  if (!(fov_deg > 0 && fov_deg < 180)) return cli::usage_error(app, "--fov needs degrees between 0 and 180");
  config.camera.fov_rad = runtime::deg_to_rad(fov_deg);
  for (const auto& c : channels) {
    if (c.size() < 3 || c[1] != '=' || c[0] < 'a' || c[0] > 'c')
      return cli::usage_error(app, "--channel needs C=COLOUR with C one of a, b, c, got '" + c + "'");
    config.camera.channel_colours[static_cast<std::size_t>(c[0] - 'a')] = runtime::Label(c.substr(2));
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    emulator::EmulatedRobotConfig r;
    if (!parse_pose(starts[i], &r.base.start))
      return cli::usage_error(app, "--start needs X,Y,HEADING_DEG, got '" + starts[i] + "'");
    if (!link_dir.empty()) r.link_path = link_dir + "/nomad" + std::to_string(i);
    r.vision = vision;
    if (vision && !link_dir.empty()) r.vision_link_path = link_dir + "/vision" + std::to_string(i);
    config.robots.push_back(r);
  }
  for (const auto& t : tapes) {
    const auto eq = t.find('=');
    long long i = -1;
    if (eq == std::string::npos || !support::parse_whole_number(t.substr(0, eq), &i) || i < 0 ||
        static_cast<std::size_t>(i) >= config.robots.size() || eq + 1 == t.size())
      return cli::usage_error(app, "--tape needs I=COLOUR with I a base, got '" + t + "'");
    config.robots[static_cast<std::size_t>(i)].tape = runtime::Label(t.substr(eq + 1));
  }
  std::string error;
  auto emu = emulator::Emulator::create(std::move(config), &error);
  if (!emu) {
    std::fprintf(stderr, "nomad-emulator: %s\n", error.c_str());
    return cli::kExitUsage;
  }
  std::vector<emulator::LineFaults> faults(emu->size(), initial);
  for (std::size_t i = 0; i < emu->size(); ++i) {
    emu->set_faults(i, initial);
    std::printf("nomad-emulator: base %zu on %s\n", i, emu->path(i).c_str());
    if (vision) std::printf("nomad-emulator: vision %zu on %s\n", i, emu->path(i, emulator::Line::vision).c_str());
  }
  std::fflush(stdout);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  cohort::support::stop_with_parent(SIGTERM);  // started by mlab --emulate: stop with it
  bool stdin_open = true;
  std::string pending;
  while (!g_stop.load()) {
    emu->serve(20);
    if (!stdin_open) continue;
    pollfd p{0, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) continue;
    char buffer[256];
    const ssize_t n = ::read(0, buffer, sizeof buffer);
    if (n <= 0) {
      stdin_open = false;  // no more controls; the bases run on
      continue;
    }
    pending.append(buffer, static_cast<std::size_t>(n));
    for (auto nl = pending.find('\n'); nl != std::string::npos; nl = pending.find('\n')) {
      control(*emu, pending.substr(0, nl), faults);
      pending.erase(0, nl + 1);
    }
  }
  print_status(*emu);
  return cli::kExitOk;
}
