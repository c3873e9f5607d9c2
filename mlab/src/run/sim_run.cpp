#include "cohort/mlab/run/sim_run.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/progress_line.hpp"
#include "cohort/mlab/run/robot_processes.hpp"
#include "cohort/mlab/run/run_info.hpp"
#include "cohort/mlab/run/run_log.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/render/render.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/sim_state_message.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace cohort::mlab {
namespace {

using Clock = std::chrono::steady_clock;

TeamView view_of(const sim::WorldState& world) {
  TeamView v;
  v.time_s = world.time_s;
  for (const auto& b : world.robots) v.robots.push_back({b.id, b.pose.position_m, b.alive});
  return v;
}

std::vector<std::string> robot_args(const Plan& plan, const PlanRobot& robot, const SimRunOptions& o) {
  std::vector<std::string> a{"--id", std::to_string(robot.id), "--seed", std::to_string(o.seed + static_cast<std::uint64_t>(robot.id)),
                             "--rate", std::to_string(o.world.control_rate_hz), "--name", robot.name};
  if (!o.lcm_url.empty()) a.insert(a.end(), {"--lcm-url", o.lcm_url});
  const auto& kind = plan.kinds[robot.kind];
  for (const auto& [key, value] : kind.parameters) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    a.insert(a.end(), {"--param", key + "=" + buf});
  }
  for (const auto& [key, value] : kind.settings)
    if (key == "robot_type") a.insert(a.end(), {"--robot-type", value});
  return a;
}

}  // namespace

void print_summary(const Plan& plan, const RunResult& r, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "mlab: mission \"%s\" %s: %zu of %zu steps in %.1f s simulated (%llu ticks), %.2f s wall\n",
                plan.mission_name.c_str(), r.completed ? "completed" : "NOT completed", r.steps_done, r.steps_total,
                r.mission_time_s, static_cast<unsigned long long>(r.ticks), r.wall_s);
  out << line;
  if (r.simulated)
    std::snprintf(line, sizeof line,
                  "mlab: %zu robots, %zu lost; collisions robot-obstacle %llu, robot-robot %llu; trajectory hash %016llx\n",
                  r.robots, r.robots_lost, static_cast<unsigned long long>(r.obstacle_collisions),
                  static_cast<unsigned long long>(r.robot_collisions), static_cast<unsigned long long>(r.trajectory_hash));
  else
    std::snprintf(line, sizeof line, "mlab: %zu robots, %zu lost\n", r.robots, r.robots_lost);
  out << line;
}

bool run_in_simulator(const Plan& plan, const SimRunOptions& o, const std::atomic<bool>& stop, std::ostream& out,
                      std::ostream& err, RunResult* result, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (o.kinds.size() != plan.kinds.size()) return fail("internal: one resolved executable per robot kind expected");
  MissionExecutor executor(plan, o.executor);
  std::string why;
  const auto config = make_world_config(plan, executor.start_poses(), o.executor.defaults, o.world, &why);
  if (!config) return fail(why);
  auto simulation = sim::Simulation::create(plan.overlay, *config, &why);
  if (!simulation) return fail(why);

  std::unique_ptr<RunLog> log;
  if (!o.log_path.empty()) {
    log = RunLog::open(o.log_path, &why);
    if (!log) return fail(why);
  }

  // The robots: in process, or one process each over LCM.
  std::unique_ptr<sim::InProcessTeam> team;
  std::unique_ptr<::lcm::LCM> bus;
  std::unique_ptr<sim::LcmServer> server;
  RobotProcesses processes;
  if (o.inproc) {
    std::vector<std::unique_ptr<runtime::Controller>> controllers;
    for (const auto& robot : plan.robots) {
      const auto& kind = plan.kinds[robot.kind];
      if (!o.kinds[robot.kind].default_robot || o.default_controller == nullptr)
        return fail("--inproc runs only the default robot; NEW-ROBOT " + kind.name + " runs " +
                    o.kinds[robot.kind].executable + " (run without --inproc)");
      auto c = o.default_controller(o.seed + static_cast<std::uint64_t>(robot.id), &why);
      if (!c) return fail(why);
      for (const auto& [key, value] : kind.parameters)
        if (!c->parameters().set(key, value, &why))
          return fail(kind.where.file + ":" + std::to_string(kind.where.line) + ": NEW-ROBOT " + kind.name + ": " + key +
                      ": " + why);
      controllers.push_back(std::move(c));
    }
    team = std::make_unique<sim::InProcessTeam>(*simulation, std::move(controllers));
  } else {
    bus = std::make_unique<::lcm::LCM>(o.lcm_url);
    if (!bus->good()) return fail("cannot open LCM at '" + o.lcm_url + "'");
    if (log) log->record_all(*bus);
    sim::LcmServerConfig sc;
    sc.lcm_url = o.lcm_url;
    sc.lockstep = true;
    sc.command_timeout_s = o.command_timeout_s;
    sc.wait_births_s = o.wait_births_s;
    sc.shared_lcm = bus.get();
    server = sim::LcmServer::create(*simulation, sc, &why);
    if (!server) return fail(why);
    std::vector<RobotLaunch> launches;
    for (const auto& robot : plan.robots)
      launches.push_back({robot.id, o.kinds[robot.kind].executable, robot_args(plan, robot, o)});
    if (!processes.start(launches, &why)) {
      processes.stop(0.5);
      return fail(why);
    }
    if (!o.quiet) out << "mlab: started " << launches.size() << " robot processes; waiting for them\n" << std::flush;
    if (!server->wait_for_births(stop))
      for (const auto& [id, reason] : server->lost()) err << "mlab: robot " << id << " lost: " << reason << "\n";
  }

  for (const auto& robot : plan.robots) simulation->set_robot_name(robot.id, robot.name);

  const auto wall_start = Clock::now();
  const auto wall_utime0 =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  auto stamp = [&]() -> std::int64_t {
    // In process there is no bus: the log runs on simulated time from the start.
    if (o.inproc) return wall_utime0 + static_cast<std::int64_t>(std::llround(simulation->state().time_s * 1e6));
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  auto wall = [&] { return std::chrono::duration<double>(Clock::now() - wall_start).count(); };
  auto publish = [&](std::string_view channel, const auto& message) {
    if (bus) bus->publish(std::string(channel), &message);
    else if (log) log->write_message(channel, message, stamp());
  };
  publish(lcmtypes::kRunInfoChannel, make_run_info(plan, simulation->state(), o.world.solid_boundaries, stamp()));

  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  lcmt_sim_state state_message;
  lcmt_mission_step mission_message;
  std::size_t lost_reported = 0;
  while (!stop.load()) {
    orders.clear();
    events.clear();
    executor.update(view_of(simulation->state()), &orders, &events);
    for (const auto& order : orders) {
      simulation->set_mission(order.robot_id, order.step);
      if (!bus && log) {
        runtime::lcm::to_message(order.step, mission_message);
        mission_message.unit_name = order.unit_name;
        mission_message.utime = stamp();
        log->write_message(lcmtypes::robot_channel(order.robot_id, lcmtypes::RobotChannel::mission), mission_message,
                           stamp());
      }
    }
    for (const auto& e : events) {
      const std::string line = progress_line(e, wall());
      if (!o.quiet || e.kind == ProgressKind::mission_failed || e.kind == ProgressKind::step_failed)
        out << line << "\n" << std::flush;
      publish(lcmtypes::kMissionProgressChannel, progress_message(e, line, stamp()));
    }
    if (executor.finished()) break;
    if (simulation->state().time_s >= o.max_time_s) {
      out << "mlab: stopped at the time limit, t=" << simulation->state().time_s << " s (--max-time)\n";
      break;
    }
    if (team) {
      team->tick();
    } else {
      if (!server->tick()) {
        if (server->quit_requested()) break;
        server->spin(50);
        continue;
      }
      for (const auto& [id, why_lost] : processes.reap())
        err << "mlab: robot " << id << " process " << why_lost << "\n";
      for (; lost_reported < server->lost().size(); ++lost_reported) {
        const auto& [id, reason] = server->lost()[lost_reported];
        const sim::RobotBody* body = simulation->world().robot(id);
        err << "mlab: robot " << id << " lost at t=" << simulation->state().time_s << " s: " << reason;
        if (body) err << " (last at " << body->pose.position_m.x() << ", " << body->pose.position_m.y() << ")";
        err << "\n";
      }
    }
    if (bus || log) {  // in process without a log nobody takes the world's state
      sim::to_message(simulation->state(), state_message);
      publish(lcmtypes::kSimStateChannel, state_message);
    }
  }
  if (server) {
    server->publish_quit();
    processes.stop(2.0);
  }
  simulation->finish();

  RunResult& r = *result;
  r = {};
  r.completed = executor.completed();
  r.steps_done = executor.steps_done();
  r.steps_total = plan.steps.size();
  r.mission_time_s = simulation->state().time_s;
  r.wall_s = wall();
  const auto& m = simulation->metrics();
  r.ticks = m.ticks;
  r.robot_collisions = m.robot_collisions;
  r.obstacle_collisions = m.obstacle_collisions;
  r.robots = plan.robots.size();
  // With processes, the server knows every robot lost (including those never born).
  r.robots_lost = server ? server->lost().size() : plan.robots.size() - m.robots_alive;
  r.trajectory_hash = m.trajectory_hash;
  r.log_events = log ? log->events() : 0;

  render::RenderOptions render_options;
  render_options.title = plan.mission_name.empty() ? plan.overlay.scenario : plan.mission_name;
  if (!o.picture_png.empty() && !render::render_png(simulation->record(), render_options, o.picture_png, &why))
    err << "mlab: " << why << "\n";
  if (!o.picture_svg.empty() && !render::render_svg(simulation->record(), render_options, o.picture_svg, &why))
    err << "mlab: " << why << "\n";
  return true;
}

}  // namespace cohort::mlab
