#include "cohort/mlab/run/robots_run.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/body/presence_watch.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/lcm_operator_input.hpp"
#include "cohort/mlab/run/robot_refusals.hpp"
#include "cohort/mlab/run/progress_line.hpp"
#include "cohort/mlab/run/run_loop.hpp"
#include "cohort/mlab/run/run_info.hpp"
#include "cohort/mlab/run/run_log.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"
#include "cohort/render/run_record.hpp"
#include "cohort/render/world_state.hpp"
#include "cohort/odl/scene.hpp"

#include "operator_parameters.hpp"
#include "run_pictures.hpp"
#include "cohort/mlab/run/status_reports.hpp"
#include "team_joystick.hpp"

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
  lcmt_robot_status status;  // the latest, for the console's display
  bool has_report = false;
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
    r.dead = false;  // born again (a device that cleared, a process restarted)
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
    if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || !runtime::lcm::refusal(m).empty())
      return void(++malformed);
    Robot& r = heard(m.robot_id);
    r.status = m;
    r.has_report = true;
    if (m.loop.cycles <= 0) return;  // no perception stepped on yet: no position
    r.has_status = true;
    r.pose = runtime::lcm::from_message(m.pose);
    r.perception_time_s = std::max(r.perception_time_s, m.perception_time_s);
  }
};

// Says once that START does not move real robots.
void note_start(const Plan& plan, std::ostream& out) {
  for (const auto& step : plan.steps) {
    const auto c = std::find_if(step.commands.begin(), step.commands.end(),
                                [](const PlanCommand& pc) { return mission::semantics(pc.command).point == mission::PointUse::place; });
    if (c == step.commands.end()) continue;
    out << "mlab: " << c->where.file << ":" << c->where.line
        << ": START places simulated robots only; robots start where they stand\n";
    return;
  }
}

// Waits for as many robots as the plan has (birth, heartbeat or status); false when
// fewer came within the wait.
bool wait_for_robots(const Plan& plan, const RobotsRunOptions& o, ::lcm::LCM& bus, const Listener& listener,
                     const std::atomic<bool>& stop, std::ostream& out, std::string* error) {
  const std::size_t wanted = plan.robots.size();
  if (!o.quiet) out << "mlab: waiting for " << wanted << " robots on LCM\n" << std::flush;
  const auto wait_until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.wait_births_s));
  auto live_count = [&] {
    std::size_t n = 0;
    for (const auto& [id, r] : listener.robots) n += r.dead ? 0 : 1;
    return n;
  };
  while (live_count() < wanted && !stop.load() && Clock::now() < wait_until) bus.handleTimeout(100);
  if (live_count() >= wanted) return true;
  if (error)
    *error = "only " + std::to_string(live_count()) + " of " + std::to_string(wanted) +
             " robots announced themselves within " + std::to_string(static_cast<int>(o.wait_births_s)) + " s";
  return false;
}

// Plan robot -> LCM id: by name where a robot carries a plan robot's name, then in id order.
std::vector<std::int32_t> assign_robots(const Plan& plan, Listener& listener, bool quiet, std::ostream& out) {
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
    if (!quiet)
      out << "mlab: " << pr.name << " is robot " << r.lcm_id << (r.name.empty() ? "" : " (" + r.name + ")")
          << (r.host.empty() ? "" : " on " + r.host) << "\n";
  }
  return lcm_of;
}

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The robots out there as the run loop sees them: positions from their status
// reports, mission time from their perception times, mission steps on their MISSION
// channels (again every resend period: UDP may drop one).
class RobotsLink final : public TeamLink {
 public:
  RobotsLink(const Plan& plan, const RobotsRunOptions& o, ::lcm::LCM& bus, Listener& listener,
             std::vector<std::int32_t> lcm_of, render::WorldState snapshot, std::ostream& err)
      : plan_(plan),
        o_(o),
        bus_(bus),
        commands_(bus, o.team_key.key, "mlab"),
        listener_(listener),
        lcm_of_(std::move(lcm_of)),
        snapshot_(std::move(snapshot)),
        err_(err),
        joystick_(plan),
        lost_(plan.robots.size(), false),
        lost_at_(plan.robots.size()),
        current_(plan.robots.size()),
        current_unit_(plan.robots.size()),
        has_step_(plan.robots.size(), false) {
    record_.set_mission_name(plan.mission_name);
    record_.set_overlay(plan.overlay);
    for (const auto& pr : plan.robots) record_.set_robot_name(pr.id, pr.name);
  }

  bool view(TeamView* out) override {
    double latest = 0.0;
    bool any_status = false;
    for (const auto& pr : plan_.robots) {
      const Robot& r = robot(pr.id);
      if (!r.has_status) continue;
      latest = std::max(latest, r.perception_time_s);
      any_status = true;
    }
    if (!any_status) return false;
    if (time0_ < 0) time0_ = latest;
    mission_time_ = latest - time0_;
    out->time_s = mission_time_;
    out->robots.clear();
    snapshot_.time_s = mission_time_;
    snapshot_.tick = ticks_;
    snapshot_.robots.clear();
    for (const auto& pr : plan_.robots) {
      const auto k = static_cast<std::size_t>(pr.id);
      const Robot& r = robot(pr.id);
      const double silent_s = std::chrono::duration<double>(Clock::now() - r.last_heard).count();
      if (!lost_[k] && (r.dead || silent_s > o_.lost_after_s)) {
        lost_[k] = true;
        lost_at_[k] = Clock::now();
        err_ << "mlab: " << pr.name << " (robot " << r.lcm_id << ") lost at t=" << mission_time_ << " s: "
             << (r.dead ? "died (" + r.death_reason + ")" : "no heartbeat for " + std::to_string(silent_s) + " s")
             << "; last at (" << r.pose.position_m.x() << ", " << r.pose.position_m.y() << ")\n";
      } else if (lost_[k] && !r.dead && r.last_heard > lost_at_[k] && silent_s <= o_.lost_after_s) {
        // Heard from again (its network back, its process born again): it takes its
        // place in its unit, and gets its step.
        lost_[k] = false;
        ++rejoined_;
        err_ << "mlab: " << pr.name << " (robot " << r.lcm_id << ") rejoined at t=" << mission_time_ << " s at ("
             << r.pose.position_m.x() << ", " << r.pose.position_m.y() << ")\n";
      }
      out->robots.push_back({pr.id, r.pose.position_m, !lost_[k], r.pose.heading_rad});
      render::RobotBody body;
      body.id = pr.id;
      body.pose = r.pose;
      body.alive = !lost_[k];
      snapshot_.robots.push_back(body);
    }
    // The picture starts once every robot still in the run has said where it is: one
    // not heard from yet would be drawn at the origin, its trail a line from there.
    bool all_placed = true;
    for (const auto& pr : plan_.robots)
      all_placed = all_placed && (robot(pr.id).has_status || lost_[static_cast<std::size_t>(pr.id)]);
    if (!record_started_ && !all_placed) return true;
    if (!record_started_) record_.start(snapshot_);
    else record_.sample(snapshot_);
    record_started_ = true;
    return true;
  }

  void send(const RobotOrder& order) override {
    const auto k = static_cast<std::size_t>(order.robot_id);
    // The plan's ids become the robots' own, members included.
    current_[k] = order.step;
    current_[k].unit_members.clear();
    for (auto m : order.step.unit_members) current_[k].unit_members.push_back(lcm_of_[static_cast<std::size_t>(m)]);
    current_unit_[k] = order.unit_name;
    has_step_[k] = true;
    joystick_.on_order(order.robot_id, order.unit_name);
    publish_step(k);
  }

  bool operate(const OperatorAction& action, std::string*) override {
    if (action.verb == OperatorVerb::joystick || action.verb == OperatorVerb::joystick_off) {
      publish_joystick(joystick_.apply(action));
      return true;
    }
    const std::int32_t target =
        action.robot_id >= 0 ? lcm_of_[static_cast<std::size_t>(action.robot_id)] : lcmt_parameter_change::ALL_ROBOTS;
    const lcmt_parameter_change m = parameter_message(action, target, utime_now());
    commands_.publish(std::string(lcmtypes::kParamsChannel), m);
    return true;
  }

  void operated(const OperatorEvent& event) override {
    const lcmt_operator_action m = operator_message(event, utime_now());
    bus_.publish(std::string(lcmtypes::kOperatorChannel), &m);
    if (auto mark = picture_mark(event)) record_.add_mark(std::move(*mark));
  }

  void progress(const ProgressEvent& event, const std::string& line) override {
    const auto m = progress_message(event, line, utime_now());
    bus_.publish(std::string(lcmtypes::kMissionProgressChannel), &m);
  }

  bool advance() override {
    bus_.handleTimeout(50);
    ++ticks_;
    if (std::chrono::duration<double>(Clock::now() - last_resent_).count() >= o_.resend_period_s) {
      last_resent_ = Clock::now();
      for (std::size_t k = 0; k < plan_.robots.size(); ++k) publish_step(k);
      publish_joystick(joystick_.touched());  // a lost release would leave the stick held
    }
    return true;
  }

  void reports(std::vector<RobotReport>* out) override {
    out->clear();
    for (const auto& pr : plan_.robots) {
      const Robot& r = robot(pr.id);
      RobotReport report;
      report.id = pr.id;
      out->push_back(r.has_report ? report_of(r.status, pr.id) : report);
    }
  }

  /// Closes the picture's record with the last snapshot.
  void finish() {
    if (record_started_) record_.finish(snapshot_);
  }
  const render::RunRecord& record() const { return record_; }
  std::uint64_t ticks() const { return ticks_; }
  double mission_time_s() const { return mission_time_; }
  std::size_t robots_lost() const { return static_cast<std::size_t>(std::count(lost_.begin(), lost_.end(), true)); }
  std::size_t robots_rejoined() const { return rejoined_; }

 private:
  const Robot& robot(std::int32_t plan_id) { return listener_.robots[lcm_of_[static_cast<std::size_t>(plan_id)]]; }

  void publish_joystick(const std::vector<std::int32_t>& ids) {
    for (const auto& m : joystick_.messages(ids, utime_now()))
      commands_.publish(lcmtypes::team_channel(m.unit_name, lcmtypes::TeamChannel::teleop), m);
  }

  void publish_step(std::size_t k) {
    if (!has_step_[k] || lost_[k]) return;
    runtime::lcm::to_message(current_[k], message_);
    message_.unit_name = current_unit_[k];
    message_.utime = utime_now();
    commands_.publish(lcmtypes::robot_channel(lcm_of_[k], lcmtypes::RobotChannel::mission), message_);
  }

  const Plan& plan_;
  const RobotsRunOptions& o_;
  ::lcm::LCM& bus_;
  runtime::lcm::CommandSender commands_;  // steps, joysticks, changes: signed with a team key
  Listener& listener_;
  std::vector<std::int32_t> lcm_of_;
  render::WorldState snapshot_;
  std::ostream& err_;
  TeamJoystick joystick_;
  render::RunRecord record_;
  bool record_started_ = false;
  double time0_ = -1.0, mission_time_ = 0.0;
  std::uint64_t ticks_ = 0;
  std::vector<bool> lost_;
  std::vector<Clock::time_point> lost_at_;
  std::size_t rejoined_ = 0;
  std::vector<runtime::MissionStep> current_;
  std::vector<std::string> current_unit_;
  std::vector<bool> has_step_;
  Clock::time_point last_resent_ = Clock::now();
  lcmt_mission_step message_;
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
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)), &Listener::on_status,
                &listener);
  if (!o.placed_at_start) note_start(plan, out);
  if (!wait_for_robots(plan, o, bus, listener, stop, out, error)) return false;
  auto lcm_of = assign_robots(plan, listener, o.quiet, out);

  // The picture: the robots' reported positions over the overlay's scene.
  odl::SceneOptions drawn;
  drawn.solid_boundaries = false;
  odl::OverlayScene scene;
  if (!odl::build_overlay_scene(plan.overlay, drawn, &scene, &why)) scene = {};
  render::WorldState snapshot = render::world_of(std::move(scene));
  if (!o.known_obstacles.empty()) snapshot.obstacles = o.known_obstacles;
  const lcmt_run_info info = make_run_info(plan, snapshot, false, RunMeasure{}, utime_now());
  const render::WorldState snapshot_world = snapshot;
  bus.publish(std::string(lcmtypes::kRunInfoChannel), &info);

  RunOperator op = o.operator_setup;
  std::unique_ptr<LcmOperatorInput> send_input;  // mlab send, on the robots' bus
  std::unique_ptr<RobotRefusals> refusals;       // the changes robots refuse, when an operator makes them
  if (attached(op)) {
    refusals = std::make_unique<RobotRefusals>(bus);
    op.inputs.push_back(refusals.get());
  }
  if (op.listen) {
    send_input = std::make_unique<LcmOperatorInput>(bus, false, o.team_key.key, o.team_key.log);
    op.inputs.push_back(send_input.get());
  }
  MissionExecutor executor(plan, o.executor);
  RobotsLink link(plan, o, bus, listener, std::move(lcm_of), std::move(snapshot), err);
  const auto wall_start = Clock::now();
  const OperatorContext context = operator_context(plan, op);
  RunLoopOptions loop = loop_options(o.max_time_s, o.quiet, op, context);
  loop.observer = o.observer;
  if (o.observer) o.observer->on_start({plan, snapshot_world, false, {}, op.personality ? &*op.personality : nullptr});
  run_loop(executor, link, loop, stop, wall_start, out);
  // Let the log take the last messages (a joystick's release sent at the last turn
  // among them): each call handles one, so go on until the bus is quiet, for 200 ms
  // at most (robots out there never stop talking).
  for (const auto until = Clock::now() + std::chrono::milliseconds(200);
       Clock::now() < until && bus.handleTimeout(10) > 0;) {
  }
  link.finish();

  RunResult& r = *result;
  r = {};
  r.completed = executor.completed();
  r.steps_done = executor.steps_done();
  r.steps_total = plan.steps.size();
  r.mission_time_s = link.mission_time_s();
  r.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  r.ticks = link.ticks();
  r.robots = plan.robots.size();
  r.simulated = false;
  r.robots_lost = link.robots_lost();
  r.robots_rejoined = link.robots_rejoined();
  r.log_events = log ? log->events() : 0;
  if (o.team_key.key) {
    r.team_key = true;
    if (send_input) r.mlab_auth = send_input->auth();
    for (const auto& [id, robot] : listener.robots)
      if (robot.has_report) r.robots_auth += runtime::lcm::from_message(robot.status.auth);
  }
  write_pictures(plan, link.record(), o.picture_png, o.picture_svg, err);
  return true;
}

}  // namespace cohort::mlab
