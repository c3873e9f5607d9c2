#include "cohort/mlab/run/robots_run.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/body/presence_watch.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/progress_line.hpp"
#include "cohort/mlab/run/run_info.hpp"
#include "cohort/mlab/run/run_log.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/render/render.hpp"
#include "cohort/render/run_record.hpp"
#include "cohort/render/world_state.hpp"
#include "cohort/odl/scene.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>

namespace cohort::mlab {
namespace {

using Clock = std::chrono::steady_clock;

struct Robot {
  std::int32_t lcm_id = -1;        // the id its channels are named after
  std::string name;                // from its birth
  std::string host;
  bool has_status = false;
  runtime::Pose2 pose;
  double perception_time_s = 0.0;
  Clock::time_point last_heard;
  bool dead = false;
  std::string death_reason;
};

struct Listener final : body::PresenceListener {
  std::map<std::int32_t, Robot> robots;  // by LCM id, as they announced themselves
  std::uint64_t malformed = 0;

  Robot& heard(std::int32_t id) {
    Robot& r = robots[id];
    r.lcm_id = id;
    r.last_heard = Clock::now();
    return r;
  }
  void on_birth(const lcmt_robot_birth& m) override {
    Robot& r = heard(m.robot_id);
    r.name = m.name;
    r.host = m.host;
  }
  void on_death(const lcmt_robot_death& m) override {
    auto it = robots.find(m.robot_id);
    if (it == robots.end()) return;
    it->second.dead = true;
    it->second.death_reason = m.reason;
  }
  void on_heartbeat(const lcmt_robot_heartbeat& m) override { heard(m.robot_id); }
  void on_status(const ::lcm::ReceiveBuffer* rb, const std::string&) {
    lcmt_robot_status m;
    if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || m.robot_id < 0) return void(++malformed);
    Robot& r = heard(m.robot_id);
    if (m.loop.cycles <= 0) return;  // no perception stepped on yet: no position
    r.has_status = true;
    r.pose = runtime::lcm::from_message(m.pose);
    r.perception_time_s = std::max(r.perception_time_s, m.perception_time_s);
  }
};

}  // namespace

bool run_with_robots(const Plan& plan, const RobotsRunOptions& o, const std::atomic<bool>& stop, std::ostream& out,
                     std::ostream& err, RunResult* result, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  ::lcm::LCM bus(o.lcm_url);
  if (!bus.good()) return fail("cannot open LCM at '" + o.lcm_url + "'");
  std::string why;
  std::unique_ptr<RunLog> log;
  if (!o.log_path.empty()) {
    log = RunLog::open(o.log_path, &why);
    if (!log) return fail(why);
    log->record_all(bus);
  }
  Listener listener;
  body::PresenceWatch presence(bus, listener);
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)), &Listener::on_status, &listener);

  // START places simulated robots; real ones start where they stand.
  for (const auto& step : plan.steps) {
    const auto c = std::find_if(step.commands.begin(), step.commands.end(),
                                [](const PlanCommand& pc) { return pc.command == runtime::MissionCommand::start; });
    if (c == step.commands.end()) continue;
    out << "mlab: " << c->where.file << ":" << c->where.line
        << ": START places simulated robots only; robots start where they stand\n";
    break;
  }
  // Wait for the robots to announce themselves (birth, heartbeat or status).
  const std::size_t wanted = plan.robots.size();
  if (!o.quiet) out << "mlab: waiting for " << wanted << " robots on LCM\n" << std::flush;
  const auto wait_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.wait_births_s));
  auto live_count = [&] {
    std::size_t n = 0;
    for (const auto& [id, r] : listener.robots) n += r.dead ? 0 : 1;
    return n;
  };
  while (live_count() < wanted && !stop.load() && Clock::now() < wait_until) bus.handleTimeout(100);
  if (live_count() < wanted)
    return fail("only " + std::to_string(live_count()) + " of " + std::to_string(wanted) +
                " robots announced themselves within " + std::to_string(static_cast<int>(o.wait_births_s)) + " s");

  // Plan robot -> LCM id: by name where a robot carries a plan robot's name, then in id order.
  std::vector<std::int32_t> lcm_of(plan.robots.size(), -1);
  std::vector<std::int32_t> free_ids;
  for (const auto& [id, r] : listener.robots)
    if (!r.dead) free_ids.push_back(id);
  for (const auto& pr : plan.robots)
    for (auto it = free_ids.begin(); it != free_ids.end(); ++it)
      if (listener.robots[*it].name == pr.name) {
        lcm_of[static_cast<std::size_t>(pr.id)] = *it;
        free_ids.erase(it);
        break;
      }
  for (auto& l : lcm_of)
    if (l < 0) {
      l = free_ids.front();
      free_ids.erase(free_ids.begin());
    }
  for (const auto& pr : plan.robots) {
    const Robot& r = listener.robots[lcm_of[static_cast<std::size_t>(pr.id)]];
    if (!o.quiet)
      out << "mlab: " << pr.name << " is robot " << r.lcm_id << (r.name.empty() ? "" : " (" + r.name + ")")
          << (r.host.empty() ? "" : " on " + r.host) << "\n";
  }

  MissionExecutor executor(plan, o.executor);
  const auto wall_start = Clock::now();
  auto wall = [&] { return std::chrono::duration<double>(Clock::now() - wall_start).count(); };
  auto utime = [] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  // Mission time: the robots' own clock, from the first status after the start.
  double time0 = -1.0, mission_time = 0.0;
  std::vector<bool> lost(plan.robots.size(), false);
  std::vector<runtime::MissionStep> current(plan.robots.size());
  std::vector<std::string> current_unit(plan.robots.size());
  std::vector<bool> has_step(plan.robots.size(), false);
  auto last_sent = Clock::now();

  // The picture: a record of the robots' reported positions over the overlay.
  std::string world_error;
  odl::SceneOptions drawn;
  drawn.solid_boundaries = false;
  odl::OverlayScene scene;
  if (!odl::build_overlay_scene(plan.overlay, drawn, &scene, &world_error)) scene = {};
  render::WorldState snapshot = render::world_of(std::move(scene));
  render::RunRecord record;
  record.set_mission_name(plan.mission_name);
  record.set_overlay(plan.overlay);
  for (const auto& pr : plan.robots) record.set_robot_name(pr.id, pr.name);
  bool record_started = false;
  lcmt_mission_step message;
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  std::uint64_t ticks = 0;
  const lcmt_run_info info = make_run_info(plan, snapshot, false, utime());
  bus.publish(std::string(lcmtypes::kRunInfoChannel), &info);

  while (!stop.load()) {
    bus.handleTimeout(50);
    ++ticks;
    double latest = 0.0;
    bool any_status = false;
    for (const auto& pr : plan.robots) {
      const Robot& r = listener.robots[lcm_of[static_cast<std::size_t>(pr.id)]];
      if (r.has_status) {
        latest = std::max(latest, r.perception_time_s);
        any_status = true;
      }
    }
    if (!any_status) continue;
    if (time0 < 0) time0 = latest;
    mission_time = latest - time0;

    TeamView view;
    view.time_s = mission_time;
    snapshot.time_s = mission_time;
    snapshot.tick = ticks;
    snapshot.robots.clear();
    for (const auto& pr : plan.robots) {
      const auto k = static_cast<std::size_t>(pr.id);
      const Robot& r = listener.robots[lcm_of[k]];
      const double silent_s = std::chrono::duration<double>(Clock::now() - r.last_heard).count();
      if (!lost[k] && (r.dead || silent_s > o.lost_after_s)) {
        lost[k] = true;
        err << "mlab: " << pr.name << " (robot " << r.lcm_id << ") lost at t=" << mission_time << " s: "
            << (r.dead ? "died (" + r.death_reason + ")" : "no heartbeat for " + std::to_string(silent_s) + " s")
            << "; last at (" << r.pose.position_m.x() << ", " << r.pose.position_m.y() << ")\n";
      }
      view.robots.push_back({pr.id, r.pose.position_m, !lost[k]});
      render::RobotBody body;
      body.id = pr.id;
      body.pose = r.pose;
      body.alive = !lost[k];
      snapshot.robots.push_back(body);
    }
    if (!record_started) {
      record.start(snapshot);
      record_started = true;
    } else {
      record.sample(snapshot);
    }
    orders.clear();
    events.clear();
    executor.update(view, &orders, &events);
    for (auto& order : orders) {
      const auto k = static_cast<std::size_t>(order.robot_id);
      // The plan's ids become the robots' own, members included.
      runtime::MissionStep step = order.step;
      step.unit_members.clear();
      for (auto m : order.step.unit_members) step.unit_members.push_back(lcm_of[static_cast<std::size_t>(m)]);
      current[k] = step;
      current_unit[k] = order.unit_name;
      has_step[k] = true;
    }
    const bool resend = std::chrono::duration<double>(Clock::now() - last_sent).count() >= o.resend_period_s;
    if (!orders.empty() || resend) {
      last_sent = Clock::now();
      std::vector<bool> fresh(plan.robots.size(), resend);
      for (const auto& order : orders) fresh[static_cast<std::size_t>(order.robot_id)] = true;
      for (std::size_t k = 0; k < plan.robots.size(); ++k) {
        if (!has_step[k] || !fresh[k] || lost[k]) continue;
        runtime::lcm::to_message(current[k], message);
        message.unit_name = current_unit[k];
        message.utime = utime();
        bus.publish(lcmtypes::robot_channel(lcm_of[k], lcmtypes::RobotChannel::mission), &message);
      }
    }
    for (const auto& e : events) {
      const std::string line = progress_line(e, wall());
      if (!o.quiet || e.kind == ProgressKind::mission_failed || e.kind == ProgressKind::step_failed)
        out << line << "\n" << std::flush;
      const auto m = progress_message(e, line, utime());
      bus.publish(std::string(lcmtypes::kMissionProgressChannel), &m);
    }
    if (executor.finished()) break;
    if (mission_time >= o.max_time_s) {
      out << "mlab: stopped at the time limit, t=" << mission_time << " s (--max-time)\n";
      break;
    }
  }
  bus.handleTimeout(10);  // let the log take the last messages
  if (record_started) record.finish(snapshot);

  RunResult& r = *result;
  r = {};
  r.completed = executor.completed();
  r.steps_done = executor.steps_done();
  r.steps_total = plan.steps.size();
  r.mission_time_s = mission_time;
  r.wall_s = wall();
  r.ticks = ticks;
  r.robots = plan.robots.size();
  r.simulated = false;
  r.robots_lost = static_cast<std::size_t>(std::count(lost.begin(), lost.end(), true));
  r.log_events = log ? log->events() : 0;
  render::RenderOptions render_options;
  render_options.title = plan.mission_name.empty() ? plan.overlay.scenario : plan.mission_name;
  if (!o.picture_png.empty() && !render::render_png(record, render_options, o.picture_png, &why))
    err << "mlab: " << why << "\n";
  if (!o.picture_svg.empty() && !render::render_svg(record, render_options, o.picture_svg, &why))
    err << "mlab: " << why << "\n";
  return true;
}

}  // namespace cohort::mlab
