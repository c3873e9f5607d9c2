// simserver: the Cohort simulation server. See docs/simserver.md.
//
//   simserver --check world.ovl
//   simserver world.ovl --start PP-Charlie --goal PP-Delta [options]
//
// Exit status: 0 the run finished (every robot arrived, when a goal is given) or the
// overlay is valid; 1 the run did not finish or the overlay has errors; 2 usage or
// I/O errors.

#include "cohort/odl/check_overlay.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/render/render.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/sim/server/fault_events.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/reset.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "formation_robot.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::sim;
namespace cli = cohort::support::cli;

namespace {

std::atomic<bool> g_stop{false};

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
extern "C" void on_signal(int) { g_stop.store(true); }

// The command line.
struct Settings {
  std::string check_path;  // --check: only check this overlay
  std::string overlay_path;
  ScenarioOptions scenario;
  LcmServerConfig server;
  bool inproc = false, quiet = false;
  double max_time_s = 600.0, linger_s = 0.0;
  std::string picture, svg;
  std::vector<std::string> faults;  // --fault, read once the robots are known
  std::string team_key_path;             // --team-key
  runtime::lcm::TeamKey team_key;        // read from it
};

// A word of the command line read by `parse`, which throws CLI11's usage error for a
// word it refuses.
CLI::Option* add_word(CLI::App& app, const std::string& name, std::function<void(const std::string&)> parse,
                      const std::string& help, const std::string& type) {
  return app.add_option_function<std::string>(name, std::move(parse), help)->type_name(type);
}

void add_place_options(CLI::App& app, ScenarioOptions* o, const std::string& group) {
  app.add_option("--start", o->start, "The team's start point (required)")->type_name("KIND-name")->group(group);
  app.add_option("--goal", o->goal, "Where it goes (required)")->type_name("KIND-name")->group(group);
  add_word(app, "--start-offset", [o](const std::string& v) {
    const auto comma = v.find(',');
    double dx = 0, dy = 0;
    if (comma == std::string::npos || !support::parse_finite_number(v.substr(0, comma), &dx) ||
        !support::parse_finite_number(v.substr(comma + 1), &dy))
      throw CLI::ValidationError("--start-offset needs DX,DY");
    o->start_offset_m = Vec2(dx, dy);
  }, "Added to the start point (0,0)", "DX,DY")->group(group);
  cli::add_number(app, "--start-spacing", &o->start_spacing_m, "Robots start abreast this far apart (25)")
      ->type_name("M")->group(group);
  add_word(app, "--formation", [o](const std::string& v) {
    const auto f = runtime::parse_formation_shape(v);
    if (!f) throw CLI::ValidationError("unknown formation '" + v + "'");
    o->formation = *f;
  }, "line, column, diamond, wedge, ... (wedge)", "NAME")->group(group);
  add_word(app, "--reference", [o](const std::string& v) {
    const auto r = runtime::parse_formation_reference(v);
    if (!r) throw CLI::ValidationError("unknown formation reference '" + v + "'");
    o->reference = *r;
  }, "unit-center | leader | neighbor (unit-center)", "NAME")->group(group);
}

void add_team_options(CLI::App& app, ScenarioOptions* o) {
  const std::string group = "Team and mission";
  cli::add_number(app, "--robots", [o](double x) { o->robots = static_cast<int>(x); }, "Robots in the team (4)")
      ->type_name("N")->group(group);
  add_word(app, "--vehicle", [o](const std::string& v) {
    if (v == "holonomic") o->vehicle = VehicleKind::holonomic;
    else if (v == "synchro") o->vehicle = VehicleKind::synchro;
    else if (v == "ackermann") o->vehicle = VehicleKind::ackermann;
    else throw CLI::ValidationError("--vehicle must be holonomic, synchro or ackermann");
  }, "holonomic | synchro | ackermann (holonomic)", "KIND")->group(group);
  add_place_options(app, o, group);
  cli::add_number(app, "--obstacle-coverage", &o->obstacle_coverage_percent,
                  "Percent of the area in random obstacles (0)")->type_name("P")->group(group);
  cli::add_number(app, "--min-obstacle-radius", &o->min_obstacle_radius_m, "Random obstacles' smallest radius (3)")
      ->type_name("R")->group(group);
  cli::add_number(app, "--max-obstacle-radius", &o->max_obstacle_radius_m, "Random obstacles' largest radius (15)")
      ->type_name("R")->group(group);
  cli::add_number(app, "--obstacle-seed", [o](double x) { o->obstacle_seed = static_cast<std::uint64_t>(x); },
                  "The random obstacle field's seed (5052)")->type_name("N")->group(group);
  cli::add_number(app, "--seed", [o](double x) { o->seed = static_cast<std::uint64_t>(x); },
                  "Sensors' seed; in-process controllers get N + id (1)")->type_name("N")->group(group);
  cli::add_number(app, "--teammate-delay", &o->teammate_delay_s, "Position report latency (0)")
      ->type_name("S")->group(group);
  cli::add_number(app, "--teammate-drop", &o->teammate_drop_rate, "Share of position reports lost (0)")
      ->type_name("P")->group(group);
}

void add_running_options(CLI::App& app, Settings* s) {
  const std::string group = "Running";
  app.add_flag("--inproc", s->inproc, "Step formation robots inside this process (no LCM)")->group(group);
  app.add_option("--lcm-url", s->server.lcm_url, "LCM for robot processes (LCM's default)")
      ->type_name("URL")->group(group);
  app.add_flag_callback("--realtime", [s] { s->server.lockstep = false; },
                        "Tick on the wall clock instead of lockstep")->group(group);
  cli::add_number(app, "--speed-factor", &s->server.speed_factor,
                  "Real time: simulated seconds per wall second (1)")->type_name("F")->group(group);
  cli::add_number(app, "--command-timeout", &s->server.command_timeout_s,
                  "Lockstep: wait for a tick's commands (2)")->type_name("S")->group(group);
  cli::add_number(app, "--command-hold", &s->server.command_hold_s,
                  "Real time: stop a robot whose commands stop for this long (1)")->type_name("S")->group(group);
  cli::add_repeatable(app, "--fault", &s->faults,
                      "Put a fault in: loss=P, latency=T[,jitter=J], teammates-latency=T, clock-skew=ROBOT:S, "
                      "partition=ROBOT@T1..T2 (repeatable; robots by number; kill and freeze are mlab's)")
      ->type_name("SPEC")->group(group);
  cli::add_number(app, "--resend-after", &s->server.resend_after_s,
                  "Lockstep: perception again to a robot slow to answer (0.05; 0 never)")->type_name("S")->group(group);
  cli::add_number(app, "--wait-births", &s->server.wait_births_s,
                  "Wait for robot processes to announce themselves (30)")->type_name("S")->group(group);
  app.add_option("--team-key", s->team_key_path,
                 "Take mission steps, joysticks and controls only signed with this team key (docs/security.md)")
      ->type_name("FILE")->group(group);
  add_word(app, "--teammates", [s](const std::string& v) {
    const auto source = runtime::parse_teammate_source(v);
    if (!source) throw CLI::ValidationError("--teammates must be reported or sensed");
    s->server.teammate_source = *source;
  }, "Every robot's teammates from their reports or its own sensors, whatever its birth says", "reported|sensed")
      ->group(group);
  cli::add_number(app, "--rate", &s->scenario.control_rate_hz, "Control rate (10)")->type_name("HZ")->group(group);
  cli::add_number(app, "--physics-rate", &s->scenario.physics_rate_hz, "Physics rate (20)")
      ->type_name("HZ")->group(group);
  cli::add_number(app, "--max-time", &s->max_time_s, "Stop after this much simulated time (600)")
      ->type_name("S")->group(group);
  cli::add_number(app, "--linger", &s->linger_s, "Keep running this long after everyone arrived (0)")
      ->type_name("S")->group(group);
}

void add_options(CLI::App& app, Settings* s) {
  app.add_option("world.ovl", s->overlay_path, "The overlay (ODL) the run takes place in");
  app.add_option("--check", s->check_path, "Only check this overlay: print what it holds, or its errors")
      ->type_name("FILE.ovl");
  add_team_options(app, &s->scenario);
  add_running_options(app, s);
  const std::string group = "Output";
  app.add_option("--picture", s->picture, "Draw the run")->type_name("FILE.png")->group(group);
  app.add_option("--svg", s->svg, "Draw the run as SVG")->type_name("FILE.svg")->group(group);
  app.add_flag("--quiet", s->quiet, "No progress lines")->group(group);
  app.footer("Exit status: 0 every robot arrived (--check: the overlay is valid), 1 not (--check: it has errors),\n"
             "2 usage or I/O.");
}

// A run set up: the world, and the robots' host (in process, or robot processes on LCM).
struct Run {
  odl::Overlay overlay;
  SimulationConfig config;
  std::unique_ptr<Simulation> simulation;
  std::unique_ptr<InProcessTeam> team;
  std::unique_ptr<LcmServer> lcm_server;
};

// The --fault specs into the server's plan (robots by number, 0 .. --robots - 1); the
// status to exit with when one cannot be read or needs the robots' processes.
std::optional<int> read_faults(Settings* s) {
  const int robots = s->scenario.robots;
  const RobotNamed robot_named = [robots](std::string_view name) -> std::optional<std::int32_t> {
    double id = 0.0;
    if (!support::parse_finite_number(name, &id) || id < 0 || id >= robots || id != static_cast<int>(id))
      return std::nullopt;
    return static_cast<std::int32_t>(id);
  };
  for (const auto& spec : s->faults) {
    std::string why;
    if (!add_fault(spec, robot_named, &s->server.faults, &why)) {
      std::cerr << "simserver: " << why << "\n";
      return cli::kExitUsage;
    }
  }
  if (!s->server.faults.kills.empty() || !s->server.faults.freezes.empty()) {
    std::cerr << "simserver: --fault kill and freeze signal the robots' processes, which mlab starts: use mlab run "
                 "--fault\n";
    return cli::kExitUsage;
  }
  if (s->inproc && !s->server.faults.sensors_only()) {
    std::cerr << "simserver: --fault loss, latency, clock-skew and partition go into the robot processes' traffic: "
                 "not with --inproc (teammates-latency does)\n";
    return cli::kExitUsage;
  }
  s->scenario.teammate_delay_s = std::max(s->scenario.teammate_delay_s, s->server.faults.teammates_latency_s);
  s->server.fault_seed = s->scenario.seed;
  return std::nullopt;
}

// The overlay, the scenario on it and its simulation; the status to exit with when any fails.
std::optional<int> build_world(const Settings& s, Run* run) {
  support::Diagnostics diagnostics;
  bool unreadable = false;
  if (!odl::load_overlay(s.overlay_path, &run->overlay, diagnostics, &unreadable)) {
    std::cerr << diagnostics.render();
    return unreadable ? cli::kExitUsage : cli::kExitBadInput;
  }
  std::string error;
  auto config = make_scenario(run->overlay, s.scenario, &error);
  if (!config) {
    std::cerr << "simserver: " << error << "\n";
    return cli::kExitUsage;
  }
  run->config = *config;
  run->simulation = Simulation::create(run->overlay, run->config, &error);
  if (!run->simulation) {
    std::cerr << "simserver: " << error << "\n";
    return cli::kExitUsage;
  }
  return std::nullopt;
}

// The formation robots in process, or the LCM server once the robot processes have
// announced themselves; the status to exit with when the server cannot start.
std::optional<int> start_robots(const Settings& s, Run* run) {
  std::string error;
  Simulation& simulation = *run->simulation;
  if (s.inproc) {
    std::vector<std::unique_ptr<runtime::Controller>> controllers;
    // The formation robot compiled from robots/formation_robot.cnl: the same
    // controller the formation_robot executable runs, seeded as it would be.
    for (auto id : simulation.robot_ids())
      controllers.push_back(
          generated::formation_robot::make_controller(s.scenario.seed + static_cast<std::uint64_t>(id), &error));
    run->team = std::make_unique<InProcessTeam>(simulation, std::move(controllers));
    if (s.server.teammate_source)
      for (auto id : simulation.robot_ids()) simulation.set_teammate_source(id, *s.server.teammate_source);
    return std::nullopt;
  }
  run->lcm_server = LcmServer::create(simulation, s.server, &error);
  if (!run->lcm_server) {
    std::cerr << error << "\n";
    return cli::kExitUsage;
  }
  for (const auto& planned : planned_fault_events(s.server.faults, s.server.fault_seed, utime_now()))
    run->lcm_server->bus().publish(std::string(lcmtypes::kFaultChannel), &planned);
  if (!s.quiet) std::cout << "simserver: waiting for " << simulation.robot_ids().size() << " robots\n" << std::flush;
  if (!run->lcm_server->wait_for_births(g_stop))
    for (const auto& [id, why] : run->lcm_server->lost()) std::cerr << "simserver: robot " << id << " lost: " << why << "\n";
  return std::nullopt;
}

// Robots the LCM server lost since the last call (`*reported` of them already told).
void report_losses(const Run& run, std::size_t* reported) {
  const auto& lost = run.lcm_server->lost();
  for (; *reported < lost.size(); ++*reported) {
    const auto& [id, why] = lost[*reported];
    const RobotBody* body = run.simulation->world().robot(id);
    std::cerr << "simserver: robot " << id << " lost at t=" << run.simulation->metrics().time_s << " s: " << why;
    if (body) std::cerr << " (last at " << body->pose.position_m.x() << ", " << body->pose.position_m.y() << ")";
    std::cerr << "\n";
  }
}

// Ticks until the time is up, everyone arrived (and lingered), every robot is lost,
// the console quits or a signal comes; a RESET starts the scenario again.
void run_loop(const Settings& s, Run* run) {
  std::size_t reported_lost = 0;
  while (!g_stop.load()) {
    const auto& m = run->simulation->metrics();
    if (m.time_s >= s.max_time_s) break;
    if (m.first_all_arrived_s >= 0 && m.time_s >= m.first_all_arrived_s + s.linger_s) break;
    if (m.robots_alive == 0) break;
    if (run->team) {
      run->team->tick();
    } else if (run->lcm_server->reset_requested()) {
      // RESET: the same scenario from its start; robots already lost stay out.
      std::string error;
      if (!apply_reset(*run->lcm_server, run->overlay, run->config, run->simulation, &error)) {
        std::cerr << "simserver: reset failed: " << error << "\n";
        break;
      }
      if (!s.quiet) std::cout << "simserver: reset\n";
    } else if (run->lcm_server->tick()) {
      report_losses(*run, &reported_lost);
    } else {
      if (run->lcm_server->quit_requested()) break;
      run->lcm_server->spin(50);  // paused
    }
  }
}

void print_lcm_stats(const LcmServer& server, const SimulationMetrics& m, double wall_s, bool keyed) {
  const auto& s = server.stats();
  std::printf("simserver: lcm: %llu perceptions, %llu commands, %llu late, %llu malformed, %llu missed, "
              "%llu mission steps (%llu for unknown robots), %llu resent, %llu duplicate\n",
              static_cast<unsigned long long>(s.perceptions_sent), static_cast<unsigned long long>(s.commands),
              static_cast<unsigned long long>(s.late_commands), static_cast<unsigned long long>(s.malformed),
              static_cast<unsigned long long>(s.missed_commands), static_cast<unsigned long long>(s.missions),
              static_cast<unsigned long long>(s.unknown_missions),
              static_cast<unsigned long long>(s.perceptions_resent),
              static_cast<unsigned long long>(s.duplicate_commands));
  if (keyed)
    std::printf("simserver: team key: %llu commands taken, refused %llu unsigned, %llu forged, %llu replayed\n",
                static_cast<unsigned long long>(s.auth.accepted),
                static_cast<unsigned long long>(s.auth.unsigned_refused),
                static_cast<unsigned long long>(s.auth.forged), static_cast<unsigned long long>(s.auth.replayed));
  if (s.latencies_us.empty()) return;
  std::vector<float> l = s.latencies_us;
  auto at = [&](double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(l.size() - 1));
    std::nth_element(l.begin(), l.begin() + static_cast<std::ptrdiff_t>(k), l.end());
    return l[k];
  };
  std::printf("simserver: lockstep %.0f ticks/s; perception-to-command latency p50 %.0f us, p99 %.0f us\n",
              static_cast<double>(m.ticks) / wall_s, at(0.5), at(0.99));
}

// What happened, and the pictures of it; the exit status: 0 when everyone arrived.
int report(const Settings& s, const Run& run, double wall_s) {
  const Simulation& simulation = *run.simulation;
  const auto& m = simulation.metrics();
  std::printf("simserver: t=%.1f s (%llu ticks) in %.2f s wall; %zu of %zu robots alive, %zu arrived%s\n", m.time_s,
              static_cast<unsigned long long>(m.ticks), wall_s, m.robots_alive, simulation.robot_ids().size(),
              m.robots_arrived, m.first_all_arrived_s >= 0 ? "" : " (not all)");
  std::printf("simserver: collisions robot-obstacle %llu, robot-robot %llu; formation error mean %.2f m, max %.2f m\n",
              static_cast<unsigned long long>(m.obstacle_collisions),
              static_cast<unsigned long long>(m.robot_collisions), m.mean_formation_error_m,
              m.max_formation_error_m);
  std::printf("simserver: trajectory hash %016llx\n", static_cast<unsigned long long>(m.trajectory_hash));
  if (run.lcm_server) print_lcm_stats(*run.lcm_server, m, wall_s, s.server.team_key != nullptr);
  if (run.lcm_server && !s.server.faults.empty()) {
    const std::string tally = fault_tally(run.lcm_server->stats());
    std::printf("simserver: faults: %s\n", tally.c_str());
    const auto m_tally = fault_event(lcmt_fault_event::EVENT_TALLY, m.time_s, -1, s.server.fault_seed, tally, utime_now());
    run.lcm_server->bus().publish(std::string(lcmtypes::kFaultChannel), &m_tally);
  }
  render::RenderOptions render_options;
  render_options.title = run.overlay.scenario;
  std::string error;
  if (!s.picture.empty() && !render::render_png(simulation.record(), render_options, s.picture, &error))
    std::cerr << "simserver: " << error << "\n";
  if (!s.svg.empty() && !render::render_svg(simulation.record(), render_options, s.svg, &error))
    std::cerr << "simserver: " << error << "\n";
  return m.first_all_arrived_s >= 0 ? cli::kExitOk : cli::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"simserver: the Cohort simulation server (docs/simserver.md).\n"
               "  simserver --check world.ovl\n"
               "  simserver world.ovl --start KIND-name --goal KIND-name [options]"};
  cli::set_up(app, "simserver");
  Settings settings;
  add_options(app, &settings);
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  if (!settings.check_path.empty()) return odl::check_overlay(settings.check_path, std::cout, std::cerr);
  if (settings.overlay_path.empty()) return cli::usage_error(app, "no overlay given");
  if (settings.scenario.start.empty() || settings.scenario.goal.empty())
    return cli::usage_error(app, "--start and --goal are required");

  if (!settings.team_key_path.empty()) {
    std::string error;
    const auto why = runtime::lcm::read_team_key(settings.team_key_path, &settings.team_key, &error);
    if (why != runtime::lcm::TeamKeyError::none) {
      std::cerr << "simserver: --team-key: " << error << "\n";
      return why == runtime::lcm::TeamKeyError::io ? cli::kExitUsage : cli::kExitBadInput;
    }
    settings.server.team_key = &settings.team_key;
    settings.server.auth_log = [](const std::string& line) { std::cerr << "simserver: team key: " << line << "\n"; };
  }
  if (const auto status = read_faults(&settings)) return *status;
  Run run;
  if (const auto status = build_world(settings, &run)) return *status;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (const auto status = start_robots(settings, &run)) return *status;
  // Wall time counts the run itself, not the wait for robot processes to start.
  const auto wall_start = std::chrono::steady_clock::now();
  run_loop(settings, &run);
  if (run.lcm_server) run.lcm_server->publish_quit();
  run.simulation->finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return report(settings, run, wall_s);
}
