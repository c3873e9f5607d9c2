// simserver: the Cohort simulation server. See docs/simserver.md.
//
//   simserver --check world.ovl
//   simserver world.ovl --start PP-Charlie --goal PP-Delta [options]
//
// Exit status: 0 the run finished (every robot arrived, when a goal is given) or the
// overlay is valid; 1 the run did not finish or the overlay has errors; 2 usage or
// I/O errors.

#include "cohort/runtime/diagnostic.hpp"
#include "cohort/runtime/parse_number.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/render/render.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/reset.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/odl/check_overlay.hpp"
#include "formation_robot.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

using namespace cohort;
using namespace cohort::sim;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

constexpr const char* kUsage = R"(usage: simserver --check world.ovl
       simserver world.ovl --start KIND-name --goal KIND-name [options]
team and mission:
  --robots N              robots in the team (4)
  --vehicle KIND          holonomic | synchro | ackermann (holonomic)
  --start-offset DX,DY    added to the start point (0,0)
  --start-spacing M       robots start abreast this far apart (25)
  --formation NAME        line, column, diamond, wedge, ... (wedge)
  --reference NAME        unit-center | leader | neighbor (unit-center)
  --obstacle-coverage P   percent of the area in random obstacles (0)
  --min-obstacle-radius R --max-obstacle-radius R --obstacle-seed N
  --seed N                sensors' seed; in-process controllers get N + id (1)
  --teammate-delay S      position report latency (0)   --teammate-drop P (0)
running:
  --inproc                step formation robots inside this process (no LCM)
  --lcm-url URL           LCM for robot processes (LCM's default)
  --realtime              tick on the wall clock instead of lockstep
  --speed-factor F        real time: simulated seconds per wall second (1)
  --command-timeout S     lockstep: wait for a tick's commands (2)
  --resend-after S        lockstep: perception again to a robot slow to answer (0.05; 0 never)
  --wait-births S         wait for robot processes to announce themselves (30)
  --rate HZ               control rate (10)   --physics-rate HZ (20)
  --max-time S            stop after this much simulated time (600)
  --linger S              keep running this long after everyone arrived (0)
output:
  --picture FILE.png      --svg FILE.svg      --quiet
)";

int usage(const std::string& why) {
  std::cerr << "simserver: " << why << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  ScenarioOptions options;
  std::string overlay_path, picture, svg, lcm_url;
  bool inproc = false, quiet = false;
  LcmServerConfig server;
  double max_time_s = 600.0, linger_s = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto next = [&]() -> std::string_view { return i + 1 < argc ? std::string_view(argv[++i]) : std::string_view(); };
    auto number = [&](double* out) {
      const auto v = next();
      if (!cohort::runtime::parse_finite_number(v, out)) {
        usage(std::string(a) + " needs a number, got '" + std::string(v) + "'");
        std::exit(2);
      }
    };
    double x = 0;
    if (a == "--check") {
      const auto path = next();
      if (path.empty()) return usage("--check needs an overlay file");
      return odl::check_overlay(std::string(path), std::cout, std::cerr);
    } else if (a == "--robots") {
      number(&x);
      options.robots = static_cast<int>(x);
    } else if (a == "--vehicle") {
      const auto v = next();
      if (v == "holonomic") options.vehicle = VehicleKind::holonomic;
      else if (v == "synchro") options.vehicle = VehicleKind::synchro;
      else if (v == "ackermann") options.vehicle = VehicleKind::ackermann;
      else return usage("--vehicle must be holonomic, synchro or ackermann");
    } else if (a == "--start") {
      options.start = std::string(next());
    } else if (a == "--goal") {
      options.goal = std::string(next());
    } else if (a == "--start-spacing") {
      number(&options.start_spacing_m);
    } else if (a == "--start-offset") {
      const std::string v(next());
      const auto comma = v.find(',');
      double dx = 0, dy = 0;
      if (comma == std::string::npos || !cohort::runtime::parse_finite_number(v.substr(0, comma), &dx) || !cohort::runtime::parse_finite_number(v.substr(comma + 1), &dy))
        return usage("--start-offset needs DX,DY");
      options.start_offset_m = Vec2(dx, dy);
    } else if (a == "--formation") {
      const auto f = runtime::parse_formation_shape(next());
      if (!f) return usage("unknown formation '" + std::string(argv[i]) + "'");
      options.formation = *f;
    } else if (a == "--reference") {
      const auto r = runtime::parse_formation_reference(next());
      if (!r) return usage("unknown formation reference '" + std::string(argv[i]) + "'");
      options.reference = *r;
    } else if (a == "--obstacle-coverage") {
      number(&options.obstacle_coverage_percent);
    } else if (a == "--min-obstacle-radius") {
      number(&options.min_obstacle_radius_m);
    } else if (a == "--max-obstacle-radius") {
      number(&options.max_obstacle_radius_m);
    } else if (a == "--obstacle-seed") {
      number(&x);
      options.obstacle_seed = static_cast<std::uint64_t>(x);
    } else if (a == "--seed") {
      number(&x);
      options.seed = static_cast<std::uint64_t>(x);
    } else if (a == "--teammate-delay") {
      number(&options.teammate_delay_s);
    } else if (a == "--teammate-drop") {
      number(&options.teammate_drop_rate);
    } else if (a == "--inproc") {
      inproc = true;
    } else if (a == "--lcm-url") {
      server.lcm_url = std::string(next());
    } else if (a == "--realtime") {
      server.lockstep = false;
    } else if (a == "--speed-factor") {
      number(&server.speed_factor);
    } else if (a == "--command-timeout") {
      number(&server.command_timeout_s);
    } else if (a == "--resend-after") {
      number(&server.resend_after_s);
    } else if (a == "--wait-births") {
      number(&server.wait_births_s);
    } else if (a == "--rate") {
      number(&options.control_rate_hz);
    } else if (a == "--physics-rate") {
      number(&options.physics_rate_hz);
    } else if (a == "--max-time") {
      number(&max_time_s);
    } else if (a == "--linger") {
      number(&linger_s);
    } else if (a == "--picture") {
      picture = std::string(next());
    } else if (a == "--svg") {
      svg = std::string(next());
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + std::string(a) + "'");
    } else if (overlay_path.empty()) {
      overlay_path = std::string(a);
    } else {
      return usage("one overlay only");
    }
  }
  if (overlay_path.empty()) return usage("no overlay given");
  if (options.start.empty() || options.goal.empty()) return usage("--start and --goal are required");

  runtime::Diagnostics diagnostics;
  odl::Overlay overlay;
  bool unreadable = false;
  if (!odl::load_overlay(overlay_path, &overlay, diagnostics, &unreadable)) {
    std::cerr << diagnostics.render();
    return unreadable ? 2 : 1;
  }
  std::string error;
  const auto config = make_scenario(overlay, options, &error);
  if (!config) {
    std::cerr << "simserver: " << error << "\n";
    return 2;
  }
  auto simulation = Simulation::create(overlay, *config, &error);
  if (!simulation) {
    std::cerr << "simserver: " << error << "\n";
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  std::unique_ptr<InProcessTeam> team;
  std::unique_ptr<LcmServer> lcm_server;
  if (inproc) {
    std::vector<std::unique_ptr<runtime::Controller>> controllers;
    // The formation robot compiled from robots/formation_robot.cnl: the same
    // controller the formation_robot executable runs, seeded as it would be.
    for (auto id : simulation->robot_ids())
      controllers.push_back(generated::formation_robot::make_controller(options.seed + static_cast<std::uint64_t>(id), &error));
    team = std::make_unique<InProcessTeam>(*simulation, std::move(controllers));
  } else {
    lcm_server = LcmServer::create(*simulation, server, &error);
    if (!lcm_server) {
      std::cerr << error << "\n";
      return 2;
    }
    if (!quiet) std::cout << "simserver: waiting for " << simulation->robot_ids().size() << " robots\n" << std::flush;
    if (!lcm_server->wait_for_births(g_stop))
      for (const auto& [id, why] : lcm_server->lost()) std::cerr << "simserver: robot " << id << " lost: " << why << "\n";
  }

  // Wall time counts the run itself, not the wait for robot processes to start.
  const auto wall_start = std::chrono::steady_clock::now();
  double arrived_at = -1;
  std::size_t reported_lost = 0;
  while (!g_stop.load()) {
    const auto& m = simulation->metrics();
    if (m.time_s >= max_time_s) break;
    if (m.first_all_arrived_s >= 0 && m.time_s >= m.first_all_arrived_s + linger_s) break;
    if (m.robots_alive == 0) break;
    if (team) {
      team->tick();
    } else if (lcm_server->reset_requested()) {
      // RESET: the same scenario from its start; robots already lost stay out.
      if (!apply_reset(*lcm_server, overlay, *config, simulation, &error)) {
        std::cerr << "simserver: reset failed: " << error << "\n";
        break;
      }
      if (!quiet) std::cout << "simserver: reset\n";
    } else {
      if (!lcm_server->tick()) {
        if (lcm_server->quit_requested()) break;
        lcm_server->spin(50);  // paused
        continue;
      }
      for (; reported_lost < lcm_server->lost().size(); ++reported_lost) {
        const auto& [id, why] = lcm_server->lost()[reported_lost];
        const RobotBody* body = simulation->world().robot(id);
        std::cerr << "simserver: robot " << id << " lost at t=" << m.time_s << " s: " << why;
        if (body) std::cerr << " (last at " << body->pose.position_m.x() << ", " << body->pose.position_m.y() << ")";
        std::cerr << "\n";
      }
    }
    if (arrived_at < 0 && simulation->metrics().first_all_arrived_s >= 0) arrived_at = simulation->metrics().time_s;
  }
  if (lcm_server) lcm_server->publish_quit();
  simulation->finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const auto& m = simulation->metrics();
  std::printf("simserver: t=%.1f s (%llu ticks) in %.2f s wall; %zu of %zu robots alive, %zu arrived%s\n", m.time_s,
              static_cast<unsigned long long>(m.ticks), wall_s, m.robots_alive, simulation->robot_ids().size(),
              m.robots_arrived, m.first_all_arrived_s >= 0 ? "" : " (not all)");
  std::printf("simserver: collisions robot-obstacle %llu, robot-robot %llu; formation error mean %.2f m, max %.2f m\n",
              static_cast<unsigned long long>(m.obstacle_collisions),
              static_cast<unsigned long long>(m.robot_collisions), m.mean_formation_error_m,
              m.max_formation_error_m);
  std::printf("simserver: trajectory hash %016llx\n", static_cast<unsigned long long>(m.trajectory_hash));
  if (lcm_server) {
    const auto& s = lcm_server->stats();
    std::printf("simserver: lcm: %llu perceptions, %llu commands, %llu late, %llu malformed, %llu missed, "
                "%llu mission steps (%llu for unknown robots), %llu resent, %llu duplicate\n",
                static_cast<unsigned long long>(s.perceptions_sent), static_cast<unsigned long long>(s.commands),
                static_cast<unsigned long long>(s.late_commands), static_cast<unsigned long long>(s.malformed),
                static_cast<unsigned long long>(s.missed_commands), static_cast<unsigned long long>(s.missions),
                static_cast<unsigned long long>(s.unknown_missions),
                static_cast<unsigned long long>(s.perceptions_resent),
                static_cast<unsigned long long>(s.duplicate_commands));
    if (!s.latencies_us.empty()) {
      std::vector<float> l = s.latencies_us;
      auto at = [&](double q) {
        const auto k = static_cast<std::size_t>(q * static_cast<double>(l.size() - 1));
        std::nth_element(l.begin(), l.begin() + static_cast<std::ptrdiff_t>(k), l.end());
        return l[k];
      };
      std::printf("simserver: lockstep %.0f ticks/s; perception-to-command latency p50 %.0f us, p99 %.0f us\n",
                  static_cast<double>(m.ticks) / wall_s, at(0.5), at(0.99));
    }
  }
  render::RenderOptions render_options;
  render_options.title = overlay.scenario;
  if (!picture.empty() && !render::render_png(simulation->record(), render_options, picture, &error))
    std::cerr << "simserver: " << error << "\n";
  if (!svg.empty() && !render::render_svg(simulation->record(), render_options, svg, &error))
    std::cerr << "simserver: " << error << "\n";
  return m.first_all_arrived_s >= 0 ? 0 : 1;
}
