// mlab: the Cohort console. See docs/mlab.md.
//
//   mlab check MISSION
//   mlab run [options] MISSION
//   mlab replay LOG --picture FILE.png [--svg FILE.svg]
//
// Exit status: check: 0 the script is valid, 1 it has errors; run: 0 the mission
// completed, 1 it did not (or the script has errors); replay: 0 drawn; 2 for usage or
// I/O errors in every command.

#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/replay.hpp"
#include "cohort/mlab/run/robots_run.hpp"
#include "cohort/mlab/run/sim_run.hpp"
#include "cohort/mlab/tools/check_mission.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "scouts.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

using namespace cohort;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

constexpr const char* kUsage = R"(usage: mlab check MISSION
       mlab run [options] MISSION
       mlab replay LOG [--picture FILE.png] [--svg FILE.svg] [--overlay FILE.ovl]
commands:
  check   parse a CMDL script and its overlay, print the plan
  run     carry the mission out in the embedded simulator (or with robots: --robots)
  replay  draw a run again from its LCM log
run options:
  --inproc                 step the robots inside mlab instead of one process each
  --robots                 no simulator: command robots that announce themselves on LCM
  --robot NAME=EXECUTABLE  run NEW-ROBOT NAME (or an executable the script names) with
                           EXECUTABLE; =ROBOT for the default robot (repeatable)
  --default-robot PATH     the default robot's executable (the built scouts robot)
  --lcm-url URL            LCM for robot processes (LCM's default)
  --seed N                 sensors' seed; robot n gets N + n (1)
  --param KEY=NUMBER       give every robot this parameter, over NEW-ROBOT's (repeatable)
  --picture FILE.png       --svg FILE.svg       --log FILE (an lcm-logger log)
  --max-time S             stop after this much mission time (7200)
  --step-timeout S         a step not done in this much mission time fails (3600)
  --stop-on-loss           stop when a unit has lost all its robots (else go on)
  --command-timeout S      lockstep: wait for a tick's commands (2)
  --wait-births S          wait for robots to announce themselves (30)
  --lost-after S           --robots: silence after which a robot is lost (3)
  --solid-boundaries       BOUNDARY lines are walls (MissionLab only drew them)
  --quiet                  no progress lines, only the summary
)";

int usage(const std::string& why) {
  std::cerr << "mlab: " << why << "\n" << kUsage;
  return 2;
}

// --param: every robot kind of the plan gets KEY = value, replacing its own.
void set_parameter(mlab::Plan* plan, const std::string& key, double value) {
  for (auto& kind : plan->kinds) {
    bool found = false;
    for (auto& [k, v] : kind.parameters)
      if (k == key) {
        v = value;
        found = true;
      }
    if (!found) kind.parameters.emplace_back(key, value);
  }
}

std::string default_robot_path() {
  if (const char* env = std::getenv("COHORT_DEFAULT_ROBOT"); env != nullptr && *env != '\0') return env;
  return COHORT_DEFAULT_ROBOT;
}

int run_command(int argc, char** argv) {
  std::string mission;
  bool robots = false;
  mlab::SimRunOptions sim;
  mlab::RobotsRunOptions real;
  mlab::ExecutableOptions executables;
  executables.default_robot = default_robot_path();
  std::string picture, svg, log;
  double max_time_s = 7200, step_timeout_s = 3600, command_timeout_s = 2, wait_births_s = 30, lost_after_s = 3;
  bool stop_on_loss = false, quiet = false;
  std::string lcm_url;
  double seed = 1;
  std::vector<std::pair<std::string, double>> overrides;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto next = [&]() -> std::string_view { return i + 1 < argc ? std::string_view(argv[++i]) : std::string_view(); };
    auto number = [&](double* out) {
      const auto v = next();
      if (!cohort::support::parse_finite_number(v, out)) {
        usage(std::string(a) + " needs a number, got '" + std::string(v) + "'");
        std::exit(2);
      }
    };
    if (a == "--inproc") sim.inproc = true;
    else if (a == "--robots") robots = true;
    else if (a == "--robot") {
      const std::string v(next());
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == v.size()) return usage("--robot needs NAME=EXECUTABLE");
      executables.mappings.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--param") {
      const std::string v(next());
      const auto eq = v.find('=');
      double value = 0;
      if (eq == std::string::npos || eq == 0 || !cohort::support::parse_finite_number(std::string_view(v).substr(eq + 1), &value))
        return usage("--param needs KEY=NUMBER, got '" + v + "'");
      overrides.emplace_back(v.substr(0, eq), value);
    } else if (a == "--default-robot") executables.default_robot = std::string(next());
    else if (a == "--lcm-url") lcm_url = std::string(next());
    else if (a == "--seed") {
      number(&seed);
      if (seed < 0 || seed != std::floor(seed)) return usage("--seed needs a whole number >= 0");
    } else if (a == "--picture") picture = std::string(next());
    else if (a == "--svg") svg = std::string(next());
    else if (a == "--log") log = std::string(next());
    else if (a == "--max-time") number(&max_time_s);
    else if (a == "--step-timeout") number(&step_timeout_s);
    else if (a == "--stop-on-loss") stop_on_loss = true;
    else if (a == "--command-timeout") number(&command_timeout_s);
    else if (a == "--wait-births") number(&wait_births_s);
    else if (a == "--lost-after") number(&lost_after_s);
    else if (a == "--quiet") quiet = true;
    else if (a == "--solid-boundaries") sim.world.solid_boundaries = true;
    else if (!a.empty() && a[0] == '-') return usage("unknown option '" + std::string(a) + "'");
    else if (mission.empty()) mission = std::string(a);
    else return usage("one mission only");
  }
  if (mission.empty()) return usage("run needs a mission file");
  if (robots && sim.inproc) return usage("--robots and --inproc exclude each other");
  if (robots && !overrides.empty())
    return usage("--param sets the parameters of robots mlab starts; with --robots give them to the robots");

  support::Diagnostics diagnostics;
  mlab::Plan plan;
  bool unreadable = false;
  const bool ok = mlab::load_plan(mission, &plan, diagnostics, &unreadable);
  std::cerr << diagnostics.render();
  if (!ok) return unreadable ? 2 : 1;
  for (const auto& [key, value] : overrides) set_parameter(&plan, key, value);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  mlab::ExecutorConfig executor;
  executor.step_timeout_s = step_timeout_s;
  executor.stop_on_loss = stop_on_loss;
  std::string error;
  mlab::RunResult result;
  if (robots) {
    real.lcm_url = lcm_url;
    real.wait_births_s = wait_births_s;
    real.lost_after_s = lost_after_s;
    real.max_time_s = max_time_s;
    real.executor = executor;
    real.log_path = log;
    real.picture_png = picture;
    real.picture_svg = svg;
    real.quiet = quiet;
    if (!mlab::run_with_robots(plan, real, g_stop, std::cout, std::cerr, &result, &error)) {
      std::cerr << "mlab: " << error << "\n";
      return 2;
    }
  } else {
    std::vector<std::string> notes;
    if (!mlab::resolve_executables(plan, executables, &sim.kinds, &notes, &error)) {
      std::cerr << "mlab: " << error << "\n";
      return 2;
    }
    for (const auto& n : notes) std::cerr << "mlab: note: " << n << "\n";
    sim.lcm_url = lcm_url;
    sim.command_timeout_s = command_timeout_s;
    sim.wait_births_s = wait_births_s;
    sim.max_time_s = max_time_s;
    sim.seed = static_cast<std::uint64_t>(seed);
    sim.world.seed = sim.seed;
    sim.executor = executor;
    sim.default_controller = &generated::scout::make_controller;
    sim.log_path = log;
    sim.picture_png = picture;
    sim.picture_svg = svg;
    sim.quiet = quiet;
    if (!mlab::run_in_simulator(plan, sim, g_stop, std::cout, std::cerr, &result, &error)) {
      std::cerr << "mlab: " << error << "\n";
      return 2;
    }
  }
  mlab::print_summary(plan, result, std::cout);
  if (!log.empty()) std::cout << "mlab: log " << log << " (" << result.log_events << " events)\n";
  if (!picture.empty()) std::cout << "mlab: picture " << picture << "\n";
  return result.completed ? 0 : 1;
}

int replay_command(int argc, char** argv) {
  std::string log;
  mlab::ReplayOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--picture") options.picture_png = next();
    else if (a == "--svg") options.picture_svg = next();
    else if (a == "--overlay") options.overlay_path = next();
    else if (!a.empty() && a[0] == '-') return usage("unknown option '" + std::string(a) + "'");
    else if (log.empty()) log = std::string(a);
    else return usage("one log only");
  }
  if (log.empty()) return usage("replay needs a log file");
  if (options.picture_png.empty() && options.picture_svg.empty()) return usage("replay needs --picture or --svg");
  mlab::ReplayResult result;
  std::string error;
  if (!mlab::replay_log(log, options, std::cout, &result, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return 2;
  }
  std::cout << "mlab: replayed " << result.events << " events, " << result.states << " states of " << result.robots
            << " robots; mission " << (result.completed ? "completed" : "not completed") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no command given");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "check") {
    if (argc != 3) return usage("check takes one mission file");
    return mlab::tools::check_mission(argv[2], std::cout, std::cerr);
  }
  if (command == "run") return run_command(argc, argv);
  if (command == "replay") return replay_command(argc, argv);
  return usage("unknown command '" + std::string(command) + "'");
}
