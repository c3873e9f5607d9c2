// The main of every robot executable (cnlc's BASE_main.cpp calls it), compiled once
// here in cohort_runtime_lcm so that CLI11 is compiled once, not in every robot.

#include "cohort/runtime/lcm/robot_hardware.hpp"
#include "cohort/runtime/lcm/robot_host.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/stop_with_parent.hpp"

#include <climits>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::runtime::lcm {
namespace {

using support::parse_finite_number;
using support::parse_whole_number;
namespace cli = support::cli;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// The command line.
struct Settings {
  RobotHostConfig config;
  std::uint64_t seed = 1;
  std::string personality_path;
  std::vector<std::pair<std::string, double>> params;
  const HardwareKind* hardware = nullptr;  // --hw KIND:...
  std::string hardware_spec;               // what follows "KIND:"
  std::string team_key_path;               // --team-key
};

// What --help says of --hw: the kinds this executable was linked with.
std::string hardware_help() {
  std::string help = "Drive this hardware instead of a simulator's robot (real time; docs/hardware.md): ";
  if (hardware_kinds().empty()) return help + "none linked into this executable";
  for (std::size_t i = 0; i < hardware_kinds().size(); ++i) help += (i ? " | " : "") + hardware_kinds()[i].usage;
  return help;
}

// `text` as a whole number in [0, max]; else `why` as a usage error.
long long whole_number(const std::string& text, long long max, const std::string& why) {
  long long n = 0;
  if (!parse_whole_number(text, &n) || n < 0 || n > max) throw CLI::ValidationError(why);
  return n;
}

void add_options(CLI::App& app, Settings* s) {
  app.add_option_function<std::string>("--id", [s](const std::string& v) {
    s->config.id = static_cast<std::int32_t>(whole_number(v, 2147483647, "--id needs a robot id >= 0"));
  }, "The robot's id")->type_name("N")->required();
  app.add_option("--lcm-url", s->config.lcm_url, "LCM's URL (LCM's default)")->type_name("URL");
  cli::add_number(app, "--rate", [s](double x) {
    if (!(x > 0)) throw CLI::ValidationError("--rate needs a rate in Hz > 0");
    s->config.rate_hz = x;
  }, "Control rate (10)")->type_name("HZ");
  cli::add_number(app, "--console-timeout", [s](double x) {
    if (!(x >= 0)) throw CLI::ValidationError("--console-timeout needs a number of seconds >= 0");
    s->config.console_timeout_s = x;
  }, "Stop when the console that sent mission steps is silent this long (10; 0 never)")->type_name("S");
  app.add_flag_callback("--realtime", [s] { s->config.lockstep = false; },
                        "Step at the rate on the wall clock instead of once per perception");
  app.add_option_function<std::string>("--seed", [s](const std::string& v) {
    s->seed = static_cast<std::uint64_t>(whole_number(v, LLONG_MAX, "--seed needs a whole number >= 0"));
  }, "The controller's noise seed (1)")->type_name("N");
  app.add_option("--personality", s->personality_path, "Personality file: sliders the console may move")
      ->type_name("FILE");
  cli::add_repeatable(app, "--param", [s](const std::string& kv) {
    const auto eq = kv.find('=');
    double x = 0;
    if (eq == std::string::npos || !parse_finite_number(std::string_view(kv).substr(eq + 1), &x))
      throw CLI::ValidationError("--param needs key=value with a number, got '" + kv + "'");
    s->params.emplace_back(kv.substr(0, eq), x);
  }, "Set one of the robot's parameters (repeatable)")->type_name("KEY=NUMBER");
  app.add_option("--name", s->config.name, "The robot's name in its birth message (the controller's)")->type_name("S");
  app.add_option("--robot-type", s->config.robot_type, "The robot's type: holonomic, nomad150, ...")->type_name("S");
  app.add_option_function<std::string>("--hw", [s](const std::string& v) {
    const auto colon = v.find(':');
    const std::string kind = v.substr(0, colon);
    s->hardware = find_hardware_kind(kind);
    if (s->hardware == nullptr) {
      std::string known;
      for (const auto& k : hardware_kinds()) known += (known.empty() ? "" : ", ") + k.kind;
      throw CLI::ValidationError("--hw: no hardware '" + kind + "' in this executable (" +
                                 (known.empty() ? "it has none" : "it has " + known) + ")");
    }
    s->hardware_spec = colon == std::string::npos ? "" : v.substr(colon + 1);
  }, hardware_help())->type_name("KIND:DEVICE[,KEY=VALUE...]");
  app.add_option("--team-key", s->team_key_path,
                 "Take parameter changes, controls, mission steps and the joystick only signed with this team key "
                 "(mlab keygen; docs/security.md)")
      ->type_name("FILE");
  app.footer("Exit status: 0 stopped by the simulator's QUIT or a signal, 1 the host failed or the team key is no "
             "key, 2 usage, a refused parameter, hardware that cannot be opened or a team key that cannot be read.");
}

// The personality file into `*personality`; false (message printed) when it cannot be.
bool read_personality(const char* program, const std::string& path, Personality* personality) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read personality file '%s'\n", program, path.c_str());
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::string error;
  if (!parse_personality(text.str(), path, personality, &error)) {
    std::fprintf(stderr, "%s", error.c_str());
    return false;
  }
  return true;
}

}  // namespace

int robot_main(int argc, char** argv, ControllerFactory make) {
  const std::string program(argv[0]);
  CLI::App app{"A Cohort robot executable: a controller hosted on LCM (docs/runtime.md)."};
  cli::set_up(app, program.substr(program.find_last_of('/') + 1));
  Settings s;
  add_options(app, &s);
  if (const auto status = cli::parse(app, argc, argv)) return *status;

  std::string error;
  TeamKey team_key;
  if (!s.team_key_path.empty()) {
    const TeamKeyError why = read_team_key(s.team_key_path, &team_key, &error);
    if (why != TeamKeyError::none) {
      std::fprintf(stderr, "%s: --team-key: %s\n", argv[0], error.c_str());
      return why == TeamKeyError::io ? cli::kExitUsage : cli::kExitBadInput;
    }
    s.config.team_key = &team_key;
    s.config.auth_log = [program](const std::string& line) {
      std::fprintf(stderr, "%s: team key: %s\n", program.c_str(), line.c_str());
    };
  }
  auto controller = make(s.seed, &error);
  if (!controller) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.c_str());
    return cli::kExitUsage;
  }
  for (const auto& [key, v] : s.params) {
    if (!controller->parameters().set(key, v, &error)) {
      std::fprintf(stderr, "%s: --param %s: %s\n", argv[0], key.c_str(), error.c_str());
      return cli::kExitUsage;
    }
  }
  Personality personality;
  if (!s.personality_path.empty()) {
    if (!read_personality(argv[0], s.personality_path, &personality)) return cli::kExitUsage;
    s.config.personality = &personality;
  }
  // The hardware serves the robot's perceptions on its LCM, in real time; the host,
  // made after it, is gone before it.
  std::unique_ptr<RobotHardware> hardware;
  if (s.hardware != nullptr) {
    s.config.lockstep = false;
    if (s.config.robot_type.empty()) s.config.robot_type = s.hardware->kind;
    const HardwareRequest request{s.config.id, s.config.lcm_url, s.config.rate_hz, s.hardware_spec,
                                  s.config.team_key, s.config.auth_log, controller->teammate_source()};
    hardware = s.hardware->open(request, &error);
    if (!hardware) {
      std::fprintf(stderr, "%s: --hw %s: %s\n", argv[0], s.hardware->kind.c_str(), error.c_str());
      return cli::kExitUsage;
    }
    s.config.hardware = hardware.get();
  }
  auto host = RobotHost::create(*controller, s.config, &error);
  if (!host) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.c_str());
    return cli::kExitBadInput;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  support::stop_with_parent(SIGTERM);  // started by mlab: stop with it
  return host->run(g_stop);
}

}  // namespace cohort::runtime::lcm
