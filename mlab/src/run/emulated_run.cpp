#include "cohort/mlab/run/emulated_run.hpp"

#include "cohort/lcmt_sim_control.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/mlab/run/robot_arguments.hpp"
#include "cohort/mlab/run/robot_processes.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/format_number.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

namespace cohort::mlab {
namespace {

using support::exact_number;

// The world the simulator would make of the plan, as an overlay: the mission area,
// every obstacle (the random field's included), wall and object.
bool write_world(const Plan& plan, const std::vector<MissionExecutor::StartPose>& starts, const EmulatedRunOptions& o,
                 const std::string& path, std::vector<odl::CircleObstacle>* obstacles, std::string* error) {
  const auto config = make_world_config(plan, starts, o.robots.executor.defaults, o.world, error);
  if (!config) return false;
  auto simulation = sim::Simulation::create(plan.overlay, *config, error);
  if (!simulation) return false;
  const sim::WorldState& world = simulation->state();
  obstacles->assign(world.obstacles.begin(), world.obstacles.end());
  std::ofstream ovl(path);
  const runtime::Vec2 area = plan.overlay.mission_area.value_or(runtime::Vec2(1000, 1000));
  ovl << "-- The world of " << plan.script_path << " for nomad-emulator, written by mlab run --emulate.\n"
      << "MISSION-AREA " << exact_number(area.x()) << " " << exact_number(area.y()) << "\nCONTROL MEASURES:\n";
  for (const auto& c : world.obstacles)
    ovl << "OBSTACLE " << exact_number(c.centre_m.x()) << " " << exact_number(c.centre_m.y()) << " "
        << exact_number(c.radius_m) << "\n";
  for (const auto& w : world.walls)
    ovl << "WALL " << exact_number(w.a_m.x()) << " " << exact_number(w.a_m.y()) << " " << exact_number(w.b_m.x()) << " "
        << exact_number(w.b_m.y()) << "\n";
  for (const auto& ob : world.objects)
    if (ob.movable || ob.container)
      ovl << "OBJECT " << exact_number(ob.position_m.x()) << " " << exact_number(ob.position_m.y()) << " "
          << exact_number(ob.radius_m) << " " << (ob.container ? "Container" : "Movable") << " "
          << (ob.colour.empty() ? std::string("none") : std::string(ob.colour.view())) << "\n";
  if (!ovl) {
    if (error) *error = path + ": cannot write the emulator's overlay";
    return false;
  }
  return true;
}

// Waits until every path exists (the emulator has made its links), or it has exited.
bool wait_for_links(const std::vector<std::string>& links, RobotProcesses& emulator, std::string* error) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < until) {
    bool all = true;
    for (const auto& l : links) all = all && std::filesystem::exists(l);
    if (all) return true;
    for (const auto& [id, how] : emulator.reap()) {
      if (error) *error = "the emulator " + how;
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (error) *error = "the emulator made no ptys within 10 s";
  return false;
}

}  // namespace

bool run_emulated(const Plan& plan, const EmulatedRunOptions& o, const std::atomic<bool>& stop, std::ostream& out,
                  std::ostream& err, RunResult* result, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (o.kinds.size() != plan.kinds.size()) return fail("internal: one resolved executable per robot kind expected");
  const MissionExecutor executor(plan, o.robots.executor);
  const auto starts = executor.start_poses();
  for (const auto& robot : plan.robots)
    if (!starts[static_cast<std::size_t>(robot.id)].has_start)
      return fail("--emulate places every robot at its START: " + robot.name + " has none");

  std::string dir_template = o.scratch_dir + "/mlab-emulate-XXXXXX";
  if (::mkdtemp(dir_template.data()) == nullptr) return fail(o.scratch_dir + ": cannot make a folder for the ptys");
  const std::string dir = dir_template;
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{dir};

  const bool hummer = o.kind == "hummer";
  std::vector<odl::CircleObstacle> obstacles;  // the world the emulator is given, for the picture
  std::vector<std::string> args{"--link-dir", dir};
  if (!hummer) {
    const std::string overlay = dir + "/world.ovl";
    if (!write_world(plan, starts, o, overlay, &obstacles, error)) return false;
    args.insert(args.end(), {"--overlay", overlay, "--seed", std::to_string(o.seed)});
  }
  std::vector<std::string> links;
  for (const auto& robot : plan.robots) {
    const auto& pose = starts[static_cast<std::size_t>(robot.id)].pose;
    args.insert(args.end(), {"--start", exact_number(pose.position_m.x()) + "," + exact_number(pose.position_m.y()) +
                                            "," + exact_number(runtime::rad_to_deg(pose.heading_rad))});
    links.push_back(dir + (hummer ? "/hummer" : "/nomad") + std::to_string(robot.id));
  }
  RobotProcesses emulator;
  if (!emulator.start({{-1, o.emulator, args}}, error)) return false;
  if (!wait_for_links(links, emulator, error)) return false;
  if (!o.robots.quiet)
    out << "mlab: " << plan.robots.size() << (hummer ? " emulated Hummers" : " emulated Nomad 150s") << " on ptys in "
        << dir << "\n";

  // Each robot's executable, its driver on its base's pty, told where it stands, and
  // as patient with its base as the console is with the robots (one machine runs them
  // all: when it stalls, every one of them does).
  std::vector<RobotLaunch> launches;
  for (const auto& robot : plan.robots) {
    const auto& pose = starts[static_cast<std::size_t>(robot.id)].pose;
    auto a = robot_arguments(plan, robot, o.seed, o.world.control_rate_hz, o.robots.lcm_url,
                             o.robots.operator_setup.personality_path, o.robots.team_key.path);
    const std::string where = ",x=" + exact_number(pose.position_m.x()) + ",y=" + exact_number(pose.position_m.y()) +
                              ",heading=" + exact_number(runtime::rad_to_deg(pose.heading_rad));
    const std::string& link = links[static_cast<std::size_t>(robot.id)];
    const std::string patience = exact_number(std::max(3.0, o.robots.lost_after_s));
    a.insert(a.end(), {"--hw", hummer ? "hummer:serial=" + link + ",timeout=" + patience + where
                                      : "nomad150:" + link + where + ",fault_after=" + patience});
    launches.push_back({robot.id, o.kinds[robot.kind].executable, a});
  }
  RobotProcesses robots;
  if (!robots.start(launches, error)) return false;
  RobotsRunOptions run = o.robots;
  run.placed_at_start = true;
  run.known_obstacles = obstacles;
  const bool ran = run_with_robots(plan, run, stop, out, err, result, error);

  // The robots told to quit (the hardware is left safe), then the bases switched off.
  ::lcm::LCM bus(o.robots.lcm_url);
  if (bus.good()) {
    lcmt_sim_control quit{};
    quit.op = lcmt_sim_control::OP_QUIT;
    runtime::lcm::CommandSender(bus, o.robots.team_key.key, "mlab").publish(std::string(lcmtypes::kSimControlChannel), quit);
  }
  robots.stop(3.0);
  emulator.stop(0.0);
  return ran;
}

}  // namespace cohort::mlab
