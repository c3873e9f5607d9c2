// scripted_body: serves test bodies (no simulator, no hardware) to robot executables
// over LCM, as a hardware driver would; see docs/scripted_body.md.
#include "cohort/body/body_server.hpp"
#include "cohort/body/pose_script.hpp"
#include "cohort/body/scripted_body.hpp"
#include "cohort/runtime/exec/steady_clock.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/read_file.hpp"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::vector<std::int32_t> ids;
  std::vector<std::string> scripts;
  std::vector<double> start;
  double spacing_m = 5.0;
  cohort::body::BodyServerConfig server;
};

// One body per id: the script of the same position, or the start pose (bodies
// side by side, `spacing_m` apart along y) following the commands. Returns the exit
// status: 0, 1 for a script that is wrong, 2 for one that cannot be read.
int make_bodies(const Options& o, std::vector<std::unique_ptr<cohort::body::ScriptedBody>>* bodies) {
  using namespace cohort;
  for (std::size_t i = 0; i < o.ids.size(); ++i) {
    body::ScriptedBodyConfig c;
    if (o.start.size() >= 2) c.start.position_m = runtime::Vec2(o.start[0], o.start[1] + o.spacing_m * static_cast<double>(i));
    if (o.start.size() >= 3) c.start.heading_rad = runtime::wrap_angle(o.start[2] * runtime::kPi / 180.0);
    if (i < o.scripts.size()) {
      std::string text, reason;
      if (!support::read_file(o.scripts[i], &text, &reason)) {
        std::cerr << o.scripts[i] << ": error: cannot read '" << o.scripts[i] << "': " << reason << "\n";
        return 2;
      }
      support::Diagnostics diagnostics;
      if (!body::parse_pose_script(o.scripts[i], text, &c.script, diagnostics)) {
        std::cerr << diagnostics.render();
        return 1;
      }
    }
    bodies->push_back(std::make_unique<body::ScriptedBody>(c));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  namespace cli = cohort::support::cli;
  CLI::App app{"Test bodies (no simulator, no hardware) served to robot executables over LCM, as a driver would"};
  cli::set_up(app, "scripted_body");
  app.add_option("--id", o.ids, "Robot id a body serves (repeat for several)")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli::add_repeatable(app, "--script", &o.scripts,
                      "Pose script of the body of the same position (at TIME_S X_M Y_M [HEADING_DEG])");
  app.add_option("--start", o.start, "X_M Y_M [HEADING_DEG]: where a body with no script starts")
      ->expected(2, 3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli::add_number(app, "--spacing", &o.spacing_m, "Metres between bodies with no script, along y (5)");
  app.add_option("--lcm-url", o.server.lcm_url, "LCM URL (default: LCM's own)");
  cli::add_number(app, "--rate", &o.server.rate_hz, "Perceptions per second (10)");
  cli::add_number(app, "--command-timeout", &o.server.command_timeout_s,
                  "Seconds without a command before a body's safe state (1)");
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  if (o.scripts.size() > o.ids.size())
    return cli::usage_error(app, std::to_string(o.scripts.size()) + " scripts for " + std::to_string(o.ids.size()) + " ids");
  std::vector<std::unique_ptr<cohort::body::ScriptedBody>> bodies;
  if (const int status = make_bodies(o, &bodies); status != 0) return status;
  std::vector<cohort::body::BoundBody> bound;
  for (std::size_t i = 0; i < bodies.size(); ++i) bound.push_back({o.ids[i], bodies[i].get()});
  cohort::runtime::exec::SteadyClock clock;
  std::string error;
  auto server = cohort::body::BodyServer::create(bound, o.server, clock, &error);
  if (!server) {
    std::cerr << "scripted_body: " << error << "\n";
    return cli::kExitUsage;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  server->run(g_stop);
  // Where each body ended, and what it was told.
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& pose = bodies[i]->pose();
    std::printf("scripted_body: robot %d at (%.2f, %.2f), %llu commands, %llu safe stops\n", o.ids[i],
                pose.position_m.x(), pose.position_m.y(), static_cast<unsigned long long>(bodies[i]->commands()),
                static_cast<unsigned long long>(bodies[i]->safe_stops()));
  }
  return 0;
}
