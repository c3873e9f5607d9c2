// mlab: the Cohort console. See docs/mlab.md.
//
//   mlab check MISSION [--operator FILE] [--personality FILE]
//   mlab advise MISSION [--rules FILE] [--apply OUT] [--json]
//   mlab run [options] MISSION
//   mlab replay LOG --picture FILE.png [--svg FILE.svg]
//   mlab score LOG [--csv] | --list
//   mlab experiment SPEC.toml --out DIR [--jobs N]
//   mlab experiment --compare DIR CELL_A CELL_B --metric M
//   mlab send ACTION ...
//   mlab keygen FILE [--force]
//   mlab watch [ADDR:]PORT [options]
//
// Exit status: check: 0 the script is valid, 1 it has errors; advise: 0 advised, 1 the
// script or the rules have errors; run: 0 the mission
// completed, 1 it did not (or the script has errors); replay, score: 0 done; experiment: 0 every run has its row, 1 a spec with
// errors; send: 0 the
// run carried the action out, 1 it refused it or none answered; watch: 0 when
// stopped (Ctrl-C); 2 for usage or I/O errors in every command.

#include "cohort/console/run_console.hpp"
#include "cohort/console/serve_request.hpp"
#include "cohort/console/watch.hpp"
#include "cohort/mlab/experiment/experiment_report.hpp"
#include "cohort/mlab/experiment/experiment_runner.hpp"
#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/mlab/experiment/run_trace.hpp"
#include "cohort/mlab/experiment/score_table.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/emulated_run.hpp"
#include "cohort/mlab/run/own_lcm_url.hpp"
#include "cohort/mlab/operator/check_operator.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/operator/personality_file.hpp"
#include "cohort/mlab/run/send_action.hpp"
#include "cohort/mlab/run/replay.hpp"
#include "cohort/mlab/run/robots_run.hpp"
#include "cohort/mlab/run/sim_run.hpp"
#include "cohort/cnl/tool_support.hpp"
#include "cohort/mlab/tools/advise_mission.hpp"
#include "cohort/mlab/tools/check_mission.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"
#include "scouts.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>

using namespace cohort;
namespace cli = cohort::support::cli;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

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

std::string nomad_emulator_path() {
  if (const char* env = std::getenv("COHORT_NOMAD_EMULATOR"); env != nullptr && *env != '\0') return env;
  return COHORT_NOMAD_EMULATOR;
}

// The shipped rule base: beside an installed mlab (<prefix>/share/cohort/rules), else
// the source tree's.
std::string default_rules_path() {
  return cohort::cnl::installed_library_dir("rules", "formation.rules", COHORT_MLAB_RULES_DIR) + "/formation.rules";
}

std::string hummer_emulator_path() {
  if (const char* env = std::getenv("COHORT_HUMMER_EMULATOR"); env != nullptr && *env != '\0') return env;
  return COHORT_HUMMER_EMULATOR;
}

// `mlab run`'s command line.
struct RunSettings {
  std::string mission;
  bool robots = false;
  std::string emulate;   // --emulate KIND: "nomad150" or "hummer"
  std::string emulator;  // the emulator's path ("": the built one for the kind)
  mlab::SimRunOptions sim;
  mlab::ExecutableOptions executables;
  std::string picture, svg, log;
  double max_time_s = 7200, step_timeout_s = 3600, command_timeout_s = 2, wait_births_s = 30, lost_after_s = 3;
  bool stop_on_loss = false, quiet = false;
  runtime::FormationReference reference = runtime::FormationReference::unit_center;  // --formation-reference
  std::optional<runtime::FormationShape> formation;                                  // --formation
  std::string lcm_url;
  double seed = 1;
  std::vector<std::pair<std::string, double>> overrides;  // --param
  std::vector<std::string> faults;                        // --fault, read once the plan names the robots
  std::string operator_script, personality;
  bool listen = false;
  console::ServeRequest serve;              // --serve, --token, --public-view
  std::optional<double> realtime;           // --realtime [FACTOR]
  bool keep_serving = false;
  std::string team_key_path;                // --team-key
};

// --robot NAME=EXECUTABLE and --param KEY=NUMBER.
void add_mapping_options(CLI::App& run, RunSettings* r) {
  cli::add_repeatable(run, "--robot", [r](const std::string& v) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
      throw CLI::ValidationError("--robot needs NAME=EXECUTABLE");
    r->executables.mappings.emplace_back(v.substr(0, eq), v.substr(eq + 1));
  }, "Run NEW-ROBOT NAME (or an executable the script names) with EXECUTABLE; =ROBOT for the default robot "
     "(repeatable)")->type_name("NAME=EXECUTABLE");
  cli::add_repeatable(run, "--fault", [r](const std::string& v) { r->faults.push_back(v); },
                      "Put a fault in: loss=P, latency=T[,jitter=J], teammates-latency=T, clock-skew=ROBOT:S, "
                      "partition=ROBOT@T1..T2, kill=ROBOT@T, freeze=ROBOT@T1..T2 (mission seconds; repeatable; "
                      "docs/mlab.md)")
      ->type_name("SPEC");
  cli::add_repeatable(run, "--param", [r](const std::string& v) {
    const auto eq = v.find('=');
    double value = 0;
    if (eq == std::string::npos || eq == 0 ||
        !support::parse_finite_number(std::string_view(v).substr(eq + 1), &value))
      throw CLI::ValidationError("--param needs KEY=NUMBER, got '" + v + "'");
    r->overrides.emplace_back(v.substr(0, eq), value);
  }, "Give every robot this parameter, over NEW-ROBOT's (repeatable)")->type_name("KEY=NUMBER");
}

// The web console (--serve ...) and the run's pace (--realtime).
void add_console_options(CLI::App& run, RunSettings* r) {
  run.add_option("--serve", r->serve.endpoint, "Serve the web console here while the mission runs (docs/console.md)")
      ->type_name("[ADDR:]PORT");
  run.add_option("--token", r->serve.token, "What every control must carry (one is made when ADDR is not loopback)")
      ->type_name("T");
  run.add_option("--public-view", r->serve.public_view, "Also serve a read-only view here, without the token")
      ->type_name("[ADDR:]PORT");
  run.add_flag("--keep-serving", r->keep_serving, "After the run, serve its last state until Ctrl-C");
  run.add_option_function<std::string>("--realtime", [r](const std::string& text) {
    double x = 0;
    if (!support::parse_finite_number(text, &x) || x < 0)
      throw CLI::ValidationError("--realtime takes a factor >= 0 (mission seconds a wall second), got '" + text +
                                 "'; write --realtime=FACTOR before the mission");
    r->realtime = x;
  }, "Keep mission time to the wall clock times FACTOR (1; 0 as fast as it goes; 1 with --serve)")
      ->expected(0, 1)->default_str("1")->type_name("[FACTOR]");
}

void add_run_options(CLI::App& run, RunSettings* r) {
  run.add_option("MISSION", r->mission, "The CMDL script")->required();
  run.add_flag("--inproc", r->sim.inproc, "Step the robots inside mlab instead of one process each");
  run.add_flag("--robots", r->robots, "No simulator: command robots that announce themselves on LCM");
  run.add_option("--emulate", r->emulate,
                 "Each robot an emulated vehicle on a pty, driven by its executable with --hw (nomad150, hummer)")
      ->type_name("KIND")
      ->check(CLI::IsMember({"nomad150", "hummer"}));
  run.add_option("--emulator", r->emulator,
                 "The emulator's path (the built nomad-emulator or hummer-emulator; also COHORT_NOMAD_EMULATOR, "
                 "COHORT_HUMMER_EMULATOR)")
      ->type_name("PATH");
  add_mapping_options(run, r);
  run.add_option("--default-robot", r->executables.default_robot,
                 "The default robot's executable (the built scouts robot)")->type_name("PATH");
  run.add_option("--lcm-url", r->lcm_url, "LCM for robot processes (the run's own; LCM's default with --robots or --listen)")->type_name("URL");
  cli::add_number(run, "--seed", [r](double x) {
    if (x < 0 || x != std::floor(x)) throw CLI::ValidationError("--seed needs a whole number >= 0");
    r->seed = x;
  }, "Sensors' seed; robot n gets N + n (1)")->type_name("N");
  run.add_option("--picture", r->picture, "Draw the run")->type_name("FILE.png");
  run.add_option("--svg", r->svg, "Draw the run as SVG")->type_name("FILE.svg");
  run.add_option("--log", r->log, "Write an lcm-logger log of the run")->type_name("FILE");
  cli::add_number(run, "--max-time", &r->max_time_s, "Stop after this much mission time (7200)")->type_name("S");
  cli::add_number(run, "--step-timeout", &r->step_timeout_s, "A step not done in this much mission time fails (3600)")
      ->type_name("S");
  run.add_option_function<std::string>("--formation", [r](const std::string& v) {
    const auto shape = runtime::parse_formation_shape(v);
    if (!shape || *shape == runtime::FormationShape::none)
      throw CLI::ValidationError("--formation must be a formation: line, column, diamond, wedge, ...");
    r->formation = *shape;
  }, "Every step that keeps a formation keeps this one instead of the script's")
      ->type_name("NAME");
  run.add_option_function<std::string>("--formation-reference", [r](const std::string& v) {
    const auto reference = runtime::parse_formation_reference(v);
    if (!reference) throw CLI::ValidationError("--formation-reference must be unit-center, leader or neighbor");
    r->reference = *reference;
  }, "How every step's robots find their formation stations: unit-center, leader or neighbor (unit-center)")
      ->type_name("NAME");
  run.add_flag("--stop-on-loss", r->stop_on_loss, "Stop when a unit has lost all its robots (else go on)");
  cli::add_number(run, "--command-timeout", &r->command_timeout_s, "Lockstep: wait for a tick's commands (2)")
      ->type_name("S");
  cli::add_number(run, "--resend-after", &r->sim.resend_after_s,
                  "Lockstep: send a perception again to a robot that has not answered in this long (0.05; 0 never)")
      ->type_name("S");
  cli::add_number(run, "--wait-births", &r->wait_births_s, "Wait for robots to announce themselves (30)")
      ->type_name("S");
  cli::add_number(run, "--lost-after", &r->lost_after_s, "--robots: silence after which a robot is lost (3)")
      ->type_name("S");
  run.add_option_function<std::string>("--teammates", [r](const std::string& v) {
    const auto source = runtime::parse_teammate_source(v);
    if (!source) throw CLI::ValidationError("--teammates must be reported or sensed");
    r->sim.teammate_source = *source;
  }, "Every robot's teammates from their position reports or its own sensors, whatever its configuration says")
      ->type_name("reported|sensed");
  cli::add_number(run, "--sensor-range", &r->sim.world.sensor_range_m,
                  "How far the simulated sensors see obstacles, objects and sensed teammates (60)")->type_name("M");
  cli::add_number(run, "--sensor-noise", &r->sim.world.position_noise_m,
                  "Sigma of the noise on sensed positions: obstacles, objects, teammates (0)")->type_name("M");
  run.add_flag("--solid-boundaries", r->sim.world.solid_boundaries,
               "BOUNDARY lines are walls (MissionLab only drew them)");
  run.add_flag("--quiet", r->quiet, "No progress lines, only the summary");
  run.add_option("--operator", r->operator_script, "A scripted operator: 'at T ACTION' lines (docs/operator.md)")
      ->type_name("FILE");
  run.add_flag("--listen", r->listen, "Take operator actions from mlab send over LCM");
  run.add_option("--personality", r->personality,
                 "The personality the operator's sliders move (personality_file beside the mission)")
      ->type_name("FILE");
  run.add_option("--team-key", r->team_key_path,
                 "Sign what mlab commands with this team key, take only mlab send's signed with it, and give it to "
                 "the robots mlab starts (mlab keygen; docs/security.md)")
      ->type_name("FILE");
  add_console_options(run, r);
  run.footer("Exit status: 0 the mission completed, 1 it did not (or the script has errors), 2 usage or I/O.");
}

// What mlab knows of the robots before the run, when every robot of the plan is the
// default robot: its parameter keys and the traits it declares; empty otherwise.
struct KnownRobots {
  std::vector<std::string> keys;
  std::vector<std::string> traits;
};
KnownRobots known_robots(const mlab::Plan& plan, const mlab::ExecutableOptions& executables) {
  for (const auto& kind : plan.kinds) {
    if (!mlab::is_default_robot_name(kind.executable)) return {};
    for (const auto& [name, executable] : executables.mappings)
      if (name == kind.name || name == kind.executable) return {};
  }
  std::string error;
  auto controller = generated::scout::make_controller(1, &error);
  if (!controller) return {};
  KnownRobots known;
  for (const auto& p : controller->parameters().parameters()) known.keys.push_back(p.key);
  for (const auto& slider : controller->personality().sliders) known.traits.push_back(slider.title);
  return known;
}

// Reads the team key file `path` into `*key`; the exit status to stop with when it is
// no key (1) or cannot be read (2), the reason printed.
std::optional<int> load_team_key(const std::string& path, runtime::lcm::TeamKey* key) {
  std::string error;
  const auto why = runtime::lcm::read_team_key(path, key, &error);
  if (why == runtime::lcm::TeamKeyError::none) return std::nullopt;
  std::cerr << "mlab: --team-key: " << error << "\n";
  return why == runtime::lcm::TeamKeyError::io ? cli::kExitUsage : cli::kExitBadInput;
}

// The run's operator: its script (checked against the plan before anything starts),
// mlab send, the personality. Returns the exit status to stop with, or nothing.
std::optional<int> set_up_operator(const mlab::Plan& plan, const RunSettings& r, mlab::RunOperator* op,
                                   std::unique_ptr<mlab::ScriptedOperator>* script) {
  if (r.operator_script.empty() && !r.listen && r.personality.empty() && r.serve.endpoint.empty()) return std::nullopt;
  std::string error;
  bool no_file = false;
  if (!mlab::load_run_personality(r.personality, r.mission, &op->personality_path, &op->personality, &error,
                                  &no_file)) {
    if (no_file) std::cerr << "mlab: " << error << "\n";
    else std::cerr << error;
    return no_file ? cli::kExitUsage : cli::kExitBadInput;
  }
  if (!op->personality_path.empty() && !r.quiet)
    std::cout << "mlab: personality " << op->personality_path << " (" << op->personality->sliders.size()
              << " traits)\n";
  if (!r.robots) {
    auto known = known_robots(plan, r.executables);
    op->parameter_keys = std::move(known.keys);
    op->robot_traits = std::move(known.traits);
  }
  op->listen = r.listen;
  if (r.operator_script.empty()) return std::nullopt;
  support::Diagnostics diagnostics;
  mlab::OperatorScript parsed;
  bool unreadable = false;
  bool ok = mlab::load_operator_script(r.operator_script, &parsed, diagnostics, &unreadable);
  if (ok) ok = mlab::check_operator_script(parsed, mlab::operator_context(plan, *op), diagnostics);
  std::cerr << diagnostics.render();
  if (!ok) return unreadable ? cli::kExitUsage : cli::kExitBadInput;
  *script = std::make_unique<mlab::ScriptedOperator>(std::move(parsed));
  op->inputs.push_back(script->get());
  return std::nullopt;
}

// The LCM of the robot processes the run starts itself: --lcm-url, else one of the
// run's own (said at the start), so that runs on one machine do not hear each other.
// With --listen and no --lcm-url, LCM's default, where `mlab send` looks.
std::string own_robots_lcm_url(const RunSettings& r, const mlab::Plan& plan) {
  if (!r.lcm_url.empty() || r.listen) return r.lcm_url;
  const std::string url = mlab::own_lcm_url(static_cast<long>(getpid()), static_cast<int>(plan.robots.size()));
  if (!r.quiet) std::cout << "mlab: the robots are on LCM " << url << " (--lcm-url to choose one)\n";
  return url;
}

// What a run over robot processes out there (--robots, --emulate) takes from the
// command line, on LCM `lcm_url`.
mlab::RobotsRunOptions robots_options(const RunSettings& r, std::string lcm_url, const mlab::ExecutorConfig& executor,
                                      const mlab::RunOperator& op, const mlab::TeamKeySetup& team_key,
                                      mlab::RunObserver* observer) {
  mlab::RobotsRunOptions real;
  real.lcm_url = std::move(lcm_url);
  real.wait_births_s = r.wait_births_s;
  real.lost_after_s = r.lost_after_s;
  real.max_time_s = r.max_time_s;
  real.executor = executor;
  real.log_path = r.log;
  real.picture_png = r.picture;
  real.picture_svg = r.svg;
  real.quiet = r.quiet;
  real.operator_setup = op;
  real.observer = observer;
  real.team_key = team_key;
  return real;
}

// The mission with robots that run on their own; false when it could not run.
bool run_with_robots(const mlab::Plan& plan, const RunSettings& r, const mlab::ExecutorConfig& executor,
                     const mlab::RunOperator& op, const mlab::TeamKeySetup& team_key, mlab::RunObserver* observer,
                     mlab::RunResult* result, std::string* error) {
  const mlab::RobotsRunOptions real = robots_options(r, r.lcm_url, executor, op, team_key, observer);
  return mlab::run_with_robots(plan, real, g_stop, std::cout, std::cerr, result, error);
}

// The mission on emulated bases, each robot's executable driving its own; false when
// it could not run.
bool run_emulated(const mlab::Plan& plan, const RunSettings& r, const mlab::ExecutorConfig& executor,
                  const mlab::RunOperator& op, const mlab::TeamKeySetup& team_key, mlab::RunObserver* observer,
                  mlab::RunResult* result, std::string* error) {
  mlab::EmulatedRunOptions emulated;
  std::vector<std::string> notes;
  if (!mlab::resolve_executables(plan, r.executables, &emulated.kinds, &notes, error)) return false;
  for (const auto& n : notes) std::cerr << "mlab: note: " << n << "\n";
  emulated.kind = r.emulate;
  emulated.emulator = !r.emulator.empty() ? r.emulator : r.emulate == "hummer" ? hummer_emulator_path()
                                                                               : nomad_emulator_path();
  emulated.seed = static_cast<std::uint64_t>(r.seed);
  emulated.world = r.sim.world;
  emulated.world.seed = emulated.seed;
  emulated.robots = robots_options(r, own_robots_lcm_url(r, plan), executor, op, team_key, observer);
  return mlab::run_emulated(plan, emulated, g_stop, std::cout, std::cerr, result, error);
}

// The mission in the embedded simulator; false when it could not run.
bool run_in_simulator(const mlab::Plan& plan, const RunSettings& r, const sim::FaultPlan& faults,
                      const mlab::ExecutorConfig& executor, const mlab::RunOperator& op,
                      const mlab::TeamKeySetup& team_key, mlab::RunObserver* observer, mlab::RunPacer* pacer,
                      mlab::RunResult* result, std::string* error) {
  mlab::SimRunOptions sim = r.sim;
  sim.faults = faults;
  // Late teammate reports are the sensors' (in process too); the rest, the traffic's.
  sim.world.teammate_delay_s = faults.teammates_latency_s;
  std::vector<std::string> notes;
  if (!mlab::resolve_executables(plan, r.executables, &sim.kinds, &notes, error)) return false;
  for (const auto& n : notes) std::cerr << "mlab: note: " << n << "\n";
  sim.lcm_url = sim.inproc ? r.lcm_url : own_robots_lcm_url(r, plan);
  sim.command_timeout_s = r.command_timeout_s;
  sim.wait_births_s = r.wait_births_s;
  sim.max_time_s = r.max_time_s;
  sim.seed = static_cast<std::uint64_t>(r.seed);
  sim.world.seed = sim.seed;
  sim.executor = executor;
  sim.default_controller = &generated::scout::make_controller;
  sim.log_path = r.log;
  sim.picture_png = r.picture;
  sim.picture_svg = r.svg;
  sim.quiet = r.quiet;
  sim.operator_setup = op;
  sim.observer = observer;
  sim.pacer = pacer;
  sim.team_key = team_key;
  return mlab::run_in_simulator(plan, sim, g_stop, std::cout, std::cerr, result, error);
}

// The web console of the run (--serve); the exit status to stop with when it cannot listen.
std::optional<int> serve_console(const RunSettings& r, mlab::RunPacer* pacer, std::unique_ptr<console::RunConsole>* web) {
  console::RunConsoleOptions options;
  options.pacer = pacer;
  bool made_token = false;
  std::string error;
  if (!console::make_server_config(r.serve, &options.server, &made_token, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  *web = console::RunConsole::create(options, [](const std::string& line) {
    std::cerr << "mlab: " << line << "\n" << std::flush;
  }, &error);
  if (!*web) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  if (made_token) std::cout << "mlab: the console's token is " << options.server.token << "\n";
  std::cout << "mlab: console at " << (*web)->url() << "\n";
  if (const auto view = (*web)->public_view_url()) std::cout << "mlab: public view at " << *view << "\n";
  std::cout << std::flush;
  return std::nullopt;
}

int run_mission(const RunSettings& r) {
  runtime::lcm::TeamKey team_key_bytes;
  mlab::TeamKeySetup team_key;
  if (!r.team_key_path.empty()) {
    if (const auto status = load_team_key(r.team_key_path, &team_key_bytes)) return *status;
    // The robots mlab starts read the same file, wherever they run from.
    team_key.path = std::filesystem::absolute(r.team_key_path).string();
    team_key.key = &team_key_bytes;
    team_key.log = [](const std::string& line) { std::cerr << "mlab: team key: " << line << "\n" << std::flush; };
  }
  support::Diagnostics diagnostics;
  mlab::Plan plan;
  bool unreadable = false;
  // With an operator, the commands that wait for one (TELOP) are carried out.
  mlab::PlanOptions plan_options;
  plan_options.with_operator = !r.operator_script.empty() || r.listen || !r.serve.endpoint.empty();
  const bool ok = mlab::load_plan(r.mission, &plan, diagnostics, &unreadable, plan_options);
  std::cerr << diagnostics.render();
  if (!ok) return unreadable ? cli::kExitUsage : cli::kExitBadInput;
  for (const auto& [key, value] : r.overrides) set_parameter(&plan, key, value);
  mlab::SimRunOptions with_faults;
  const sim::RobotNamed robot_named = [&plan](std::string_view name) -> std::optional<std::int32_t> {
    for (const auto& robot : plan.robots)
      if (robot.name == name || std::to_string(robot.id) == name) return robot.id;
    return std::nullopt;
  };
  for (const auto& spec : r.faults) {
    std::string why;
    if (!sim::add_fault(spec, robot_named, &with_faults.faults, &why)) {
      std::cerr << "mlab: " << why << "\n";
      return cli::kExitUsage;
    }
  }
  if (r.sim.inproc && !with_faults.faults.sensors_only()) {
    std::cerr << "mlab: --fault loss, partition, kill and freeze go into the robot processes' traffic: not with "
                 "--inproc (teammates-latency does)\n";
    return cli::kExitUsage;
  }
  mlab::RunOperator op;
  std::unique_ptr<mlab::ScriptedOperator> script;
  if (const auto status = set_up_operator(plan, r, &op, &script)) return *status;

  // The pace of a simulated run (--realtime, and the pause of the console or of
  // mlab send): watched, a run goes in real time unless told otherwise.
  std::unique_ptr<mlab::RunPacer> pacer;
  if (!r.robots && (r.realtime || !r.serve.endpoint.empty() || r.listen))
    pacer = std::make_unique<mlab::RunPacer>(r.realtime.value_or(r.serve.endpoint.empty() ? 0.0 : 1.0));
  if (pacer) op.pacing = [p = pacer.get()](const mlab::OperatorAction& a, std::string* why) { return p->apply(a, why); };
  else if (r.robots)
    op.pacing = [](const mlab::OperatorAction& a, std::string* why) {
      *why = "the robots run on their own clocks (--robots): mlab cannot " + mlab::format_operator_action(a) + " them";
      return false;
    };
  std::unique_ptr<console::RunConsole> web;
  if (!r.serve.endpoint.empty()) {
    if (const auto status = serve_console(r, pacer.get(), &web)) return *status;
    op.inputs.push_back(&web->input());
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  mlab::ExecutorConfig executor;
  executor.step_timeout_s = r.step_timeout_s;
  executor.stop_on_loss = r.stop_on_loss;
  executor.reference = r.reference;
  executor.formation = r.formation;
  executor.operator_attached = mlab::attached(op);
  std::string error;
  mlab::RunResult result;
  const bool ran = !r.emulate.empty() ? run_emulated(plan, r, executor, op, team_key, web.get(), &result, &error)
                   : r.robots ? run_with_robots(plan, r, executor, op, team_key, web.get(), &result, &error)
                              : run_in_simulator(plan, r, with_faults.faults, executor, op, team_key, web.get(),
                                                 pacer.get(), &result, &error);
  if (!ran) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  mlab::print_summary(plan, result, std::cout);
  if (!r.log.empty()) std::cout << "mlab: log " << r.log << " (" << result.log_events << " events)\n";
  if (!r.picture.empty()) std::cout << "mlab: picture " << r.picture << "\n";
  if (web && r.keep_serving) {
    std::cout << "mlab: the run is over; the console serves its last state at " << web->url() << " until Ctrl-C\n"
              << std::flush;
    web->serve_until(g_stop);
  }
  return result.completed ? cli::kExitOk : cli::kExitBadInput;
}

// `mlab replay`'s command line.
struct ReplaySettings {
  std::string log;
  mlab::ReplayOptions options;
};

void add_replay_options(CLI::App& replay, ReplaySettings* r) {
  replay.add_option("LOG", r->log, "The LCM log of a run (mlab run --log)")->required();
  replay.add_option("--picture", r->options.picture_png, "Draw the run")->type_name("FILE.png");
  replay.add_option("--svg", r->options.picture_svg, "Draw the run as SVG")->type_name("FILE.svg");
  replay.add_option("--overlay", r->options.overlay_path, "The overlay, instead of the one the log names")
      ->type_name("FILE.ovl");
  replay.add_option("--operator-script", r->options.operator_script,
                    "Write the operator's actions as an operator script (mlab run --operator)")
      ->type_name("FILE.op");
  replay.footer("Exit status: 0 drawn, 2 usage or I/O.");
}

int replay_run(const ReplaySettings& r) {
  mlab::ReplayResult result;
  std::string error;
  if (!mlab::replay_log(r.log, r.options, std::cout, &result, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  std::cout << "mlab: replayed " << result.events << " events, " << result.states << " states of " << result.robots
            << " robots";
  if (result.operator_actions > 0) std::cout << ", " << result.operator_actions << " operator actions";
  std::cout << "; mission " << (result.completed ? "completed" : "not completed") << "\n";
  return cli::kExitOk;
}

// `mlab score LOG [--csv]`: the metrics of a logged run; `mlab score --list`: the metrics.
int score_run(const std::string& log, bool csv, bool list) {
  if (list) {
    for (const auto& m : mlab::all_metrics())
      std::cout << m.name << " (" << m.unit << (m.scope == mlab::MetricScope::per_robot ? ", per robot" : "")
                << "): " << m.definition << "\n";
    return cli::kExitOk;
  }
  mlab::RunTrace trace;
  std::string error;
  if (!mlab::trace_log(log, &trace, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  if (csv) mlab::write_score_csv(trace, std::cout);
  else mlab::write_score_table(trace, std::cout);
  return cli::kExitOk;
}

std::string ugv_robot_path() {
  if (const char* env = std::getenv("COHORT_UGV_ROBOT"); env != nullptr && *env != '\0') return env;
  return COHORT_UGV_ROBOT;
}

// `mlab experiment`'s command line.
struct ExperimentSettings {
  std::string spec;
  mlab::ExperimentOptions options;
  std::vector<std::string> compare;  // DIR CELL_A CELL_B
  std::string metric;
};

// The progress bar on stderr, redrawn in place: runs done, not completed, the ETA.
void show_progress(const mlab::ExperimentProgress& p) {
  constexpr int width = 30;
  const int filled = p.total > 0 ? static_cast<int>(width * p.done / p.total) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::string eta = "--";
  if (p.eta_s >= 0) {
    const long s = std::lround(p.eta_s);
    eta = (s >= 60 ? std::to_string(s / 60) + "m" : "") + std::to_string(s % 60) + "s";
  }
  std::cerr << "\rmlab: [" << bar << "] " << p.done << "/" << p.total << " runs";
  if (p.resumed > 0) std::cerr << " (" << p.resumed << " resumed)";
  std::cerr << ", " << p.not_completed << " not completed, ETA " << eta << "   " << std::flush;
}

int run_experiment(const ExperimentSettings& e) {
  if (!e.compare.empty()) {
    std::string error;
    const std::string runs = (std::filesystem::path(e.compare[0]) / "runs.csv").string();
    if (!mlab::compare_cells(runs, e.compare[1], e.compare[2], e.metric, std::cout, &error)) {
      std::cerr << "mlab: " << error << "\n";
      return cli::kExitUsage;
    }
    return cli::kExitOk;
  }
  mlab::ExperimentSpec spec;
  std::string error;
  bool unreadable = false;
  if (!mlab::read_experiment_spec(e.spec, &spec, &error, &unreadable)) {
    std::cerr << error;
    return unreadable ? cli::kExitUsage : cli::kExitBadInput;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  mlab::ExperimentOutcome outcome;
  const bool ok = mlab::run_experiment(spec, e.options, g_stop, show_progress, &outcome, &error);
  std::cerr << "\n";
  if (!ok) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  if (outcome.interrupted) {
    std::cerr << "mlab: interrupted after " << outcome.rows.size() << " runs; run the same command again to resume\n";
    return cli::kExitUsage;
  }
  const auto cells = mlab::experiment_cells(spec);
  const auto summary = mlab::summarize_cells(spec, cells, outcome.rows);
  const std::filesystem::path dir(e.options.out_dir);
  if (!mlab::write_summary((dir / "summary.csv").string(), spec, cells, summary, &error) ||
      !mlab::write_report(spec, outcome, summary, e.options.out_dir, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  std::cout << "mlab: experiment \"" << spec.name << "\": " << outcome.rows.size() << " runs (" << outcome.ran
            << " run now, " << outcome.resumed << " resumed) in " << cells.size() << " cells, "
            << support::rounded_number(std::round(outcome.wall_s * 10) / 10) << " s wall; " << (dir / "runs.csv").string() << ", "
            << (dir / "summary.csv").string() << ", " << (dir / "report.md").string() << "\n";
  return cli::kExitOk;
}

// `mlab watch`'s command line.
struct WatchSettings {
  console::ServeRequest serve;
  console::WatchOptions options;
  std::string team_key_path;  // --team-key
};

void add_watch_options(CLI::App& watch, WatchSettings* w) {
  watch.add_option("ADDRESS", w->serve.endpoint, "Where the console listens: [ADDR:]PORT (ADDR 127.0.0.1)")
      ->required()->type_name("[ADDR:]PORT");
  watch.add_option("--token", w->serve.token, "What every control must carry (one is made when ADDR is not loopback)")
      ->type_name("T");
  watch.add_option("--public-view", w->serve.public_view, "Also serve a read-only view here, without the token")
      ->type_name("[ADDR:]PORT");
  watch.add_option("--lcm-url", w->options.lcm_url, "The team's LCM (LCM's default)")->type_name("URL");
  watch.add_option("--mission", w->options.mission_path, "The mission, for its steps before the run announces itself")
      ->type_name("MISSION");
  cli::add_number(watch, "--lost-after", &w->options.lost_after_s, "Silence after which a robot is shown lost (3)")
      ->type_name("S");
  watch.add_option("--team-key", w->team_key_path,
                   "Sign the pages' actions with this team key, for a run started with it (docs/security.md)")
      ->type_name("FILE");
  watch.footer("Serves until Ctrl-C. Exit status: 0 stopped, 1 the team key is no key, 2 usage or I/O.");
}

int watch_team(WatchSettings& w) {
  runtime::lcm::TeamKey key;
  if (!w.team_key_path.empty()) {
    if (const auto status = load_team_key(w.team_key_path, &key)) return *status;
    w.options.team_key = &key;
  }
  bool made_token = false;
  std::string error;
  if (!console::make_server_config(w.serve, &w.options.server, &made_token, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  if (made_token) std::cout << "mlab: the console's token is " << w.options.server.token << "\n";
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!console::watch_team(w.options, g_stop, std::cout, std::cerr, &error)) {
    std::cerr << "mlab: " << error << "\n";
    return cli::kExitUsage;
  }
  return cli::kExitOk;
}

// `mlab keygen FILE`: a new random team key, written where nothing is yet (or over it
// with --force), readable by its owner only.
int write_new_team_key(const std::string& path, bool force) {
  runtime::lcm::TeamKey key;
  std::string error;
  if (!runtime::lcm::generate_team_key(&key, &error) ||
      runtime::lcm::write_team_key(path, key, force, &error) != runtime::lcm::TeamKeyError::none) {
    std::cerr << "mlab: keygen: " << error << "\n";
    return cli::kExitUsage;
  }
  std::cout << "mlab: a new team key in " << path << " (mode 0600): give it to every process of the team with "
            << "--team-key\n";
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mlab: the Cohort console (docs/mlab.md)."};
  cli::set_up(app, "mlab");
  app.require_subcommand(1);
  std::string check_mission;
  mlab::tools::CheckOptions check_options;
  auto* check = app.add_subcommand("check", "Parse a CMDL script and its overlay, print the plan");
  check->add_option("MISSION", check_mission, "The CMDL script")->required();
  check->add_option("--operator", check_options.operator_path, "Check this operator script against the plan too")
      ->type_name("FILE");
  check->add_option("--personality", check_options.personality_path,
                    "The operator's personality (personality_file beside the mission)")
      ->type_name("FILE");
  check->footer("Exit status: 0 the script is valid, 1 it has errors, 2 usage or I/O.");
  std::string advise_mission;
  mlab::tools::AdviseOptions advise_options;
  advise_options.rules_path = default_rules_path();
  auto* advise = app.add_subcommand("advise", "Recommend each leg's formation, spacing and zones from a rule base "
                                              "(the Formation Expert, docs/advise.md)");
  advise->add_option("MISSION", advise_mission, "The CMDL script")->required();
  advise->add_option("--rules", advise_options.rules_path, "The rule base (the shipped formation.rules)")
      ->type_name("FILE");
  advise->add_option("--apply", advise_options.apply_path,
                     "Write the mission with the advice in FORMATION clauses and NEW-ROBOT parameters")
      ->type_name("OUT");
  advise->add_flag("--json", advise_options.json, "Print the advice as JSON");
  advise->footer("Exit status: 0 advised, 1 the script or the rules have errors, 2 usage or I/O.");
  RunSettings run_settings;
  run_settings.executables.default_robot = default_robot_path();
  auto* run = app.add_subcommand("run", "Carry the mission out in the embedded simulator (or with robots: --robots)");
  add_run_options(*run, &run_settings);
  ReplaySettings replay_settings;
  auto* replay = app.add_subcommand("replay", "Draw a run again from its LCM log");
  add_replay_options(*replay, &replay_settings);
  std::string score_log;
  bool score_csv = false, score_list = false;
  auto* score = app.add_subcommand("score", "The metrics of a logged run (mlab run --log), per run and per robot");
  score->add_option("LOG", score_log, "The LCM log of a simulated run");
  score->add_flag("--csv", score_csv, "Write CSV: a row for the run, a row a robot");
  score->add_flag("--list", score_list, "List the metrics, their units and definitions, and nothing else");
  score->footer("Metrics: docs/experiments.md. Exit status: 0 scored, 2 usage, or a log it cannot read.");
  ExperimentSettings experiment_settings;
  experiment_settings.options.programs.ugv_robot = ugv_robot_path();
  experiment_settings.options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto* experiment = app.add_subcommand("experiment", "Run an experiment spec's cells and seeds, each run a child "
                                                      "mlab run; tables, plots, significance (docs/experiments.md)");
  experiment->add_option("SPEC", experiment_settings.spec, "The experiment's spec (TOML)")->type_name("SPEC.toml");
  experiment->add_option("--out", experiment_settings.options.out_dir, "Where runs.csv, summary.csv, report.md, "
                                                                       "plots and the runs' logs go")
      ->type_name("DIR");
  cli::add_number(*experiment, "--jobs", [&experiment_settings](double x) {
    if (x < 1 || x != std::floor(x)) throw CLI::ValidationError("--jobs needs a whole number >= 1");
    experiment_settings.options.jobs = static_cast<int>(x);
  }, "Runs at once (every core)")->type_name("N");
  experiment->add_option("--compare", experiment_settings.compare, "Compare two cells of an experiment's runs.csv")
      ->expected(3)->type_name("DIR CELL_A CELL_B");
  experiment->add_option("--metric", experiment_settings.metric, "The metric --compare compares")->type_name("M");
  experiment->footer("Exit status: 0 done (every run has its row, whatever its status), 1 the spec has errors, 2 "
                     "usage, I/O, or interrupted (run it again to resume).");
  std::vector<std::string> send_words;
  mlab::SendOptions send_options;
  std::string send_options_key_path;
  auto* send = app.add_subcommand("send", "Send one operator action to a running mission (mlab run --listen)");
  send->add_option("ACTION", send_words, "The action's words: joystick 0 1, personality Aggressiveness 0.9, continue, ...")
      ->required();
  send->add_option("--lcm-url", send_options.lcm_url, "The run's LCM (LCM's default)")->type_name("URL");
  cli::add_number(*send, "--wait", [&send_options](double x) {
    if (x < 0) throw CLI::ValidationError("--wait needs a number of seconds >= 0");
    send_options.wait_s = x;
  }, "Wait this long for the run's answer; 0: do not wait (2)")->type_name("S");
  // Words after ACTION that look like options ("joystick 0 -1") are the action's.
  send->prefix_command();
  send->footer("Exit status: 0 the run carried it out, 1 it refused it or no run answered, 2 usage or LCM.");
  send->add_option("--team-key", send_options_key_path, "Sign the action with this team key (docs/security.md)")
      ->type_name("FILE");
  std::string keygen_path;
  bool keygen_force = false;
  auto* keygen = app.add_subcommand("keygen", "Write a new random team key to FILE, readable by its owner only");
  keygen->add_option("FILE", keygen_path, "Where the key goes: 64 hexadecimal digits and a newline, mode 0600")
      ->required();
  keygen->add_flag("--force", keygen_force, "Replace FILE if it exists");
  keygen->footer("Exit status: 0 written, 2 usage, or FILE exists (without --force) or cannot be written.");
  WatchSettings watch_settings;
  auto* watch = app.add_subcommand("watch", "Serve a web console for a team already running anywhere LCM reaches");
  add_watch_options(*watch, &watch_settings);
  if (const auto status = cli::parse(app, argc, argv)) return *status;

  if (check->parsed()) {
    if (!check_options.operator_path.empty()) {
      support::Diagnostics ignored;
      mlab::Plan plan;
      if (mlab::load_plan(check_mission, &plan, ignored)) {
        auto known = known_robots(plan, run_settings.executables);
        check_options.parameter_keys = std::move(known.keys);
        check_options.robot_traits = std::move(known.traits);
      }
    }
    return mlab::tools::check_mission(check_mission, std::cout, std::cerr, check_options);
  }
  if (advise->parsed()) return mlab::tools::advise_mission(advise_mission, std::cout, std::cerr, advise_options);
  if (send->parsed()) {
    std::string words;
    for (const auto& w : send_words) words += (words.empty() ? "" : " ") + w;
    for (const auto& w : send->remaining()) words += (words.empty() ? "" : " ") + w;
    runtime::lcm::TeamKey key;
    if (!send_options_key_path.empty()) {
      if (const auto status = load_team_key(send_options_key_path, &key)) return *status;
      send_options.team_key = &key;
    }
    return mlab::send_action(words, send_options, std::cout, std::cerr);
  }
  if (keygen->parsed()) return write_new_team_key(keygen_path, keygen_force);
  if (score->parsed()) {
    if (score_log.empty() == !score_list) return cli::usage_error(app, "score needs a LOG, or --list alone");
    return score_run(score_log, score_csv, score_list);
  }
  if (experiment->parsed()) {
    auto& e = experiment_settings;
    if (!e.compare.empty()) {
      if (!e.spec.empty() || e.metric.empty())
        return cli::usage_error(app, "experiment --compare DIR CELL_A CELL_B needs --metric M, and no SPEC");
    } else if (e.spec.empty() || e.options.out_dir.empty()) {
      return cli::usage_error(app, "experiment needs SPEC.toml and --out DIR (or --compare DIR CELL_A CELL_B --metric M)");
    }
    // Each run is this very mlab, as a child.
    std::error_code ec;
    e.options.programs.mlab = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) e.options.programs.mlab = argv[0];
    return run_experiment(e);
  }
  if (run->parsed()) {
    if (run_settings.robots && run_settings.sim.inproc)
      return cli::usage_error(app, "--robots and --inproc exclude each other");
    if (run_settings.robots && run_settings.realtime)
      return cli::usage_error(app, "--realtime paces mlab's simulator; robots (--robots) run in real time on their own");
    if (run_settings.serve.endpoint.empty() &&
        (!run_settings.serve.token.empty() || !run_settings.serve.public_view.empty() || run_settings.keep_serving))
      return cli::usage_error(app, "--token, --public-view and --keep-serving go with --serve");
    if (!run_settings.emulate.empty() && (run_settings.robots || run_settings.sim.inproc || run_settings.realtime))
      return cli::usage_error(app, "--emulate runs the robots itself, in real time: not with --robots, --inproc or "
                                   "--realtime");
    if (!run_settings.faults.empty() && (run_settings.robots || !run_settings.emulate.empty()))
      return cli::usage_error(app, "--fault goes into mlab's simulator: not with --robots or --emulate");
    if ((run_settings.sim.teammate_source || run_settings.sim.world.position_noise_m != 0.0 ||
         run_settings.sim.world.sensor_range_m != mlab::WorldOptions{}.sensor_range_m) &&
        (run_settings.robots || !run_settings.emulate.empty()))
      return cli::usage_error(app, "--teammates, --sensor-range and --sensor-noise set mlab's simulated sensors: not with --robots or "
                                   "--emulate (a robot's --hw spec says where its teammates come from)");
    if (run_settings.robots && !run_settings.overrides.empty())
      return cli::usage_error(app, "--param sets the parameters of robots mlab starts; with --robots give them to "
                                   "the robots");
    return run_mission(run_settings);
  }
  if (watch->parsed()) return watch_team(watch_settings);
  if (replay_settings.options.picture_png.empty() && replay_settings.options.picture_svg.empty() &&
      replay_settings.options.operator_script.empty())
    return cli::usage_error(app, "replay needs --picture, --svg or --operator-script");
  return replay_run(replay_settings);
}
