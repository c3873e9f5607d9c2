#include "cohort/runtime/lcm/robot_host.hpp"
#include "cohort/support/parse_number.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::runtime::lcm {
namespace {

using support::parse_finite_number;
using support::parse_whole_number;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

constexpr const char* kUsage =
    "usage: %s --id N [--lcm-url URL] [--rate HZ] [--realtime] [--seed N]\n"
    "          [--personality FILE] [--param key=value ...] [--name S] [--robot-type S]\n";

}  // namespace

int robot_main(int argc, char** argv, ControllerFactory make) {
  RobotHostConfig config;
  std::uint64_t seed = 1;
  std::string personality_path;
  std::vector<std::pair<std::string, double>> params;
  bool have_id = false;
  auto usage = [&](const std::string& why) {
    std::fprintf(stderr, "%s: %s\n", argv[0], why.c_str());
    std::fprintf(stderr, kUsage, argv[0]);
    return 2;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> std::string_view { return i + 1 < argc ? std::string_view(argv[++i]) : std::string_view(); };
    long long n = 0;
    double x = 0;
    if (arg == "--id") {
      if (!parse_whole_number(value(), &n) || n < 0 || n > 2147483647) return usage("--id needs a robot id >= 0");
      config.id = static_cast<std::int32_t>(n);
      have_id = true;
    } else if (arg == "--lcm-url") {
      config.lcm_url = std::string(value());
    } else if (arg == "--rate") {
      if (!parse_finite_number(value(), &x) || !(x > 0)) return usage("--rate needs a rate in Hz > 0");
      config.rate_hz = x;
    } else if (arg == "--realtime") {
      config.lockstep = false;
    } else if (arg == "--seed") {
      if (!parse_whole_number(value(), &n) || n < 0) return usage("--seed needs a whole number >= 0");
      seed = static_cast<std::uint64_t>(n);
    } else if (arg == "--personality") {
      personality_path = std::string(value());
    } else if (arg == "--name") {
      config.name = std::string(value());
    } else if (arg == "--robot-type") {
      config.robot_type = std::string(value());
    } else if (arg == "--param") {
      const std::string_view kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string_view::npos || !parse_finite_number(kv.substr(eq + 1), &x))
        return usage("--param needs key=value with a number, got '" + std::string(kv) + "'");
      params.emplace_back(std::string(kv.substr(0, eq)), x);
    } else if (arg == "--help" || arg == "-h") {
      std::printf(kUsage, argv[0]);
      return 0;
    } else {
      return usage("unknown argument '" + std::string(arg) + "'");
    }
  }
  if (!have_id) return usage("--id is required");

  std::string error;
  auto controller = make(seed, &error);
  if (!controller) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.c_str());
    return 2;
  }
  for (const auto& [key, v] : params) {
    if (!controller->parameters().set(key, v, &error)) {
      std::fprintf(stderr, "%s: --param %s: %s\n", argv[0], key.c_str(), error.c_str());
      return 2;
    }
  }
  Personality personality;
  if (!personality_path.empty()) {
    std::ifstream in(personality_path);
    if (!in) {
      std::fprintf(stderr, "%s: cannot read personality file '%s'\n", argv[0], personality_path.c_str());
      return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    if (!parse_personality(text.str(), personality_path, &personality, &error)) {
      std::fprintf(stderr, "%s", error.c_str());
      return 2;
    }
    config.personality = &personality;
  }
  auto host = RobotHost::create(*controller, config, &error);
  if (!host) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.c_str());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return host->run(g_stop);
}

}  // namespace cohort::runtime::lcm
