#include "cohort/mlab/run/sim_run.hpp"

#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
#include "cohort/mlab/run/progress_line.hpp"
#include "cohort/mlab/run/robot_arguments.hpp"
#include "cohort/mlab/run/lcm_operator_input.hpp"
#include "cohort/mlab/run/robot_refusals.hpp"
#include "cohort/mlab/run/robot_processes.hpp"
#include "cohort/mlab/run/run_loop.hpp"
#include "operator_parameters.hpp"
#include "run_pictures.hpp"
#include "cohort/mlab/run/status_reports.hpp"
#include "team_joystick.hpp"
#include "cohort/mlab/run/run_info.hpp"
#include "cohort/mlab/run/run_log.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/sim/server/fault_events.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/sim_state_message.hpp"
#include "cohort/support/format_number.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

namespace cohort::mlab {
namespace {

using Clock = std::chrono::steady_clock;

// The default robot's controllers, one a robot, with NEW-ROBOT's parameters; null
// (with `why`) for a robot kind that is not the default robot.
std::unique_ptr<sim::InProcessTeam> make_inproc_team(const Plan& plan, const SimRunOptions& o,
                                                     sim::Simulation& simulation, std::string* why) {
  std::vector<std::unique_ptr<runtime::Controller>> controllers;
  for (const auto& robot : plan.robots) {
    const auto& kind = plan.kinds[robot.kind];
    if (!o.kinds[robot.kind].default_robot || o.default_controller == nullptr) {
      *why = "--inproc runs only the default robot; NEW-ROBOT " + kind.name + " runs " +
             o.kinds[robot.kind].executable + " (run without --inproc)";
      return nullptr;
    }
    auto c = o.default_controller(o.seed + static_cast<std::uint64_t>(robot.id), why);
    if (!c) return nullptr;
    for (const auto& [key, value] : kind.parameters)
      if (!c->parameters().set(key, value, why)) {
        *why = kind.where.file + ":" + std::to_string(kind.where.line) + ": NEW-ROBOT " + kind.name + ": " + key +
               ": " + *why;
        return nullptr;
      }
    controllers.push_back(std::move(c));
  }
  auto team = std::make_unique<sim::InProcessTeam>(simulation, std::move(controllers));
  if (o.teammate_source)
    for (auto id : simulation.robot_ids()) simulation.set_teammate_source(id, *o.teammate_source);
  return team;
}

// One robot process a robot, over `bus`, in lockstep with the simulation; waits for
// their births (those that never come are lost). Null (with `why`) when the server
// or a process cannot start.
std::unique_ptr<sim::LcmServer> start_robot_processes(const Plan& plan, const SimRunOptions& o,
                                                      sim::Simulation& simulation, ::lcm::LCM& bus,
                                                      RobotProcesses& processes, const std::atomic<bool>& stop,
                                                      std::ostream& out, std::ostream& err, std::string* why) {
  sim::LcmServerConfig sc;
  sc.lcm_url = lcmtypes::resolved_lcm_url(o.lcm_url);  // `bus`'s: the robots' links are on ports above it
  sc.lockstep = true;
  sc.command_timeout_s = o.command_timeout_s;
  sc.resend_after_s = o.resend_after_s;
  sc.wait_births_s = o.wait_births_s;
  sc.shared_lcm = &bus;
  sc.faults = o.faults;
  sc.fault_seed = o.seed;
  sc.team_key = o.team_key.key;
  sc.auth_log = o.team_key.log;
  sc.teammate_source = o.teammate_source;
  auto server = sim::LcmServer::create(simulation, sc, why);
  if (!server) return nullptr;
  std::vector<RobotLaunch> launches;
  for (const auto& robot : plan.robots)
    launches.push_back(
        {robot.id, o.kinds[robot.kind].executable, robot_arguments(plan, robot, o.seed, o.world.control_rate_hz, o.lcm_url,
                                                                   o.operator_setup.personality_path,
                                                                   o.team_key.path)});
  if (!processes.start(launches, why)) {
    processes.stop(0.5);
    return nullptr;
  }
  if (!o.quiet) out << "mlab: started " << launches.size() << " robot processes; waiting for them\n" << std::flush;
  if (!server->wait_for_births(stop))
    for (const auto& [id, reason] : server->lost()) err << "mlab: robot " << id << " lost: " << reason << "\n";
  return server;
}

// Every robot of the run is the default robot (whose parameters mlab knows).
bool default_robots_only(const SimRunOptions& o) {
  for (const auto& k : o.kinds)
    if (!k.default_robot) return false;
  return true;
}

// The embedded simulator as the run loop sees it: robots in process (stepped by
// `team`) or robot processes in lockstep (`server`).
class SimLink final : public TeamLink {
 public:
  SimLink(const Plan& plan, const RunOperator& op, sim::Simulation& simulation, sim::InProcessTeam* team,
          sim::LcmServer* server, ::lcm::LCM* bus, const runtime::lcm::TeamKey* team_key, RunLog* log,
          RobotProcesses& processes, const sim::FaultPlan& faults, std::uint64_t fault_seed, std::int64_t wall_utime0,
          std::ostream& err)
      : plan_(plan),
        operator_(op),
        joystick_(plan),
        simulation_(simulation),
        team_(team),
        server_(server),
        bus_(bus),
        commands_(bus ? std::make_unique<runtime::lcm::CommandSender>(*bus, team_key, "mlab") : nullptr),
        team_key_(team_key),
        log_(log),
        processes_(processes),
        faults_(faults),
        fault_seed_(fault_seed),
        kills_done_(faults.kills.size(), false),
        freezes_done_(faults.freezes.size(), 0),
        wall_utime0_(wall_utime0),
        err_(err) {}

  // In process there is no bus: the log runs on simulated time from the start.
  std::int64_t stamp() const {
    if (team_) return wall_utime0_ + static_cast<std::int64_t>(std::llround(simulation_.state().time_s * 1e6));
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  template <class Message>
  void publish(std::string_view channel, const Message& message) {
    if (bus_) bus_->publish(std::string(channel), &message);
    else if (log_) log_->write_message(channel, message, stamp());
  }
  // A command to the robots: signed with the team key, if the run has one.
  // What signs (with a team key) what goes on a robot's link `link`.
  runtime::lcm::CommandSender& link_sender(::lcm::LCM& link) {
    for (auto& sender : link_senders_)
      if (&sender->bus() == &link) return *sender;
    link_senders_.push_back(std::make_unique<runtime::lcm::CommandSender>(link, team_key_, "mlab"));
    return *link_senders_.back();
  }

  template <class Message>
  void publish_command(std::string_view channel, const Message& message) {
    if (commands_) commands_->publish(std::string(channel), message);
    else if (log_) log_->write_message(channel, message, stamp());
  }

  bool view(TeamView* out) override {
    const sim::WorldState& world = simulation_.state();
    out->time_s = world.time_s;
    out->robots.clear();
    for (const auto& b : world.robots) out->robots.push_back({b.id, b.pose.position_m, b.alive, b.pose.heading_rad});
    return true;
  }

  void send(const RobotOrder& order) override {
    simulation_.set_mission(order.robot_id, order.step);
    joystick_.on_order(order.robot_id, order.unit_name);
    // The log has each step as mlab gave it, with robot processes too (their steps go
    // in their perceptions, so nothing carries MISSION on the bus): a log is scored
    // the same way however its run was carried out.
    if (!log_) return;
    runtime::lcm::to_message(order.step, mission_message_);
    mission_message_.unit_name = order.unit_name;
    mission_message_.utime = stamp();
    log_->write_message(lcmtypes::robot_channel(order.robot_id, lcmtypes::RobotChannel::mission), mission_message_,
                        stamp());
  }

  // The log has every progress report from here, as it has every world state (the
  // bus's last ones would not reach it before the run ends: written_by_run).
  void progress(const ProgressEvent& event, const std::string& line) override {
    const lcmt_mission_progress m = progress_message(event, line, stamp());
    if (bus_) bus_->publish(std::string(lcmtypes::kMissionProgressChannel), &m);
    if (log_) log_->write_message(lcmtypes::kMissionProgressChannel, m, stamp());
  }

  void idle() override {
    if (server_) server_->spin(0);
  }

  // In process, from the controllers themselves; robot processes, from their STATUS
  // reports (heard on the bus from the first call on).
  void reports(std::vector<RobotReport>* out) override {
    out->clear();
    if (team_) {
      const auto& ids = simulation_.robot_ids();
      for (std::size_t i = 0; i < ids.size(); ++i) {
        RobotReport r;
        r.id = ids[i];
        r.reported = true;
        const runtime::Command& c = team_->command(i);
        r.fsa_state = std::string(c.fsa_state_name.view());
        for (const auto& b : c.behaviors) r.behaviors.push_back({std::string(b.name.view()), b.gain});
        for (const auto& p : team_->controller(i).parameters().parameters()) r.parameters.emplace_back(p.key, *p.value);
        out->push_back(std::move(r));
      }
      return;
    }
    if (!statuses_) statuses_ = std::make_unique<StatusReports>(*bus_);
    for (const auto id : simulation_.robot_ids()) out->push_back(statuses_->of(id));
  }

  bool advance() override {
    if (team_) {
      team_->tick();
    } else {
      if (!server_->tick()) {  // paused, or told to quit
        if (server_->quit_requested()) return false;
        server_->spin(50);
        return true;
      }
      put_in_faults();
      report_losses();
    }
    if (bus_ || log_) {  // in process without a log nobody takes the world's state
      sim::to_message(simulation_.state(), state_message_);
      if (bus_) bus_->publish(std::string(lcmtypes::kSimStateChannel), &state_message_);
      // The log has every tick's world from here, not from the bus (written_by_run).
      if (log_) log_->write_message(lcmtypes::kSimStateChannel, state_message_, stamp());
    }
    return true;
  }

  // The joystick goes into the perceptions directly (both in process and for robot
  // processes, whose perceptions the embedded server makes), so a scripted operator
  // gives the same run either way; the TELEOP messages are for the log and viewers.
  bool operate(const OperatorAction& action, std::string* why) override {
    if (action.verb == OperatorVerb::joystick || action.verb == OperatorVerb::joystick_off) {
      const auto ids = joystick_.apply(action);
      for (const auto id : ids) simulation_.set_teleautonomy(id, joystick_.of(id));
      for (const auto& m : joystick_.messages(ids, stamp()))
        publish_command(lcmtypes::team_channel(m.unit_name, lcmtypes::TeamChannel::teleop), m);
      return true;
    }
    const runtime::Personality* personality = operator_.personality ? &*operator_.personality : nullptr;
    if (team_) {
      std::vector<runtime::Controller*> controllers;
      for (std::size_t i = 0; i < plan_.robots.size(); ++i) controllers.push_back(&team_->controller(i));
      if (!change_parameters(action, controllers, personality, why)) return false;
    }
    // Robot processes apply it themselves (those mlab starts get the personality file),
    // and say which they refuse (RobotRefusals).
    const lcmt_parameter_change change =
        parameter_message(action, action.robot_id >= 0 ? action.robot_id : lcmt_parameter_change::ALL_ROBOTS, stamp());
    if (!server_) {
      publish_command(lcmtypes::kParamsChannel, change);
      return true;
    }
    // On each robot's link, where it comes before the next tick's perception (the run's
    // port is another socket: no order between the two), so the run is the in-process one.
    std::vector<::lcm::LCM*> links;
    for (const auto& robot : plan_.robots) {
      if (action.robot_id >= 0 && robot.id != action.robot_id) continue;
      ::lcm::LCM* l = server_->link(robot.id);
      if (l != nullptr && std::find(links.begin(), links.end(), l) == links.end()) links.push_back(l);
    }
    for (::lcm::LCM* l : links) link_sender(*l).publish(std::string(lcmtypes::kParamsChannel), change);
    return true;
  }

  void operated(const OperatorEvent& event) override {
    const lcmt_operator_action m = operator_message(event, stamp());
    publish(lcmtypes::kOperatorChannel, m);
    if (auto mark = picture_mark(event)) marks_.push_back(std::move(*mark));
    // In process the log takes it; mlab send's answer goes on the bus it listens on.
    if (listen_bus_) listen_bus_->publish(std::string(lcmtypes::kOperatorChannel), &m);
  }

  /// The operator's actions, for the picture.
  const std::vector<render::RunMark>& marks() const { return marks_; }

  /// In process, the bus `mlab send` reaches the run on (--listen); null when none.
  void set_listen_bus(::lcm::LCM* bus) { listen_bus_ = bus; }

 private:
  // The processes' faults of the plan (--fault kill, freeze) once their time comes.
  void put_in_faults() {
    const double t = simulation_.state().time_s;
    for (std::size_t k = 0; k < faults_.kills.size(); ++k) {
      const auto& f = faults_.kills[k];
      if (kills_done_[k] || t < f.from_s) continue;
      kills_done_[k] = true;
      if (processes_.signal(f.robot_id, SIGKILL)) carried_out(f.robot_id, "killed", t);
    }
    for (std::size_t k = 0; k < faults_.freezes.size(); ++k) {
      const auto& f = faults_.freezes[k];
      if (freezes_done_[k] == 0 && t >= f.from_s && processes_.signal(f.robot_id, SIGSTOP)) {
        freezes_done_[k] = 1;
        carried_out(f.robot_id, "frozen", t);
      }
      if (freezes_done_[k] == 1 && t >= f.until_s) {
        freezes_done_[k] = 2;
        if (processes_.signal(f.robot_id, SIGCONT)) carried_out(f.robot_id, "thawed", t);
      }
    }
  }

  // A fault done to robot `id` at mission time `t`: printed, and in the log.
  void carried_out(std::int32_t id, const char* what, double t) {
    err_ << "mlab: fault: robot " << id << " " << what << " at t=" << t << " s\n";
    publish(lcmtypes::kFaultChannel, sim::fault_event(lcmt_fault_event::EVENT_CARRIED_OUT, t, id, fault_seed_,
                                                      "robot " + std::to_string(id) + " " + what, stamp()));
  }

  void report_losses() {
    for (const auto& [id, why_lost] : processes_.reap()) err_ << "mlab: robot " << id << " process " << why_lost << "\n";
    for (; lost_reported_ < server_->lost().size(); ++lost_reported_) {
      const auto& [id, reason] = server_->lost()[lost_reported_];
      const sim::RobotBody* body = simulation_.world().robot(id);
      err_ << "mlab: robot " << id << " lost at t=" << simulation_.state().time_s << " s: " << reason;
      if (body) err_ << " (last at " << body->pose.position_m.x() << ", " << body->pose.position_m.y() << ")";
      err_ << "\n";
    }
  }

  const Plan& plan_;
  const RunOperator& operator_;
  TeamJoystick joystick_;
  sim::Simulation& simulation_;
  sim::InProcessTeam* team_;
  sim::LcmServer* server_;
  ::lcm::LCM* bus_;
  std::unique_ptr<runtime::lcm::CommandSender> commands_;  // on bus_, when there is one
  const runtime::lcm::TeamKey* team_key_;
  std::vector<std::unique_ptr<runtime::lcm::CommandSender>> link_senders_;  // one per robot link used
  ::lcm::LCM* listen_bus_ = nullptr;
  std::vector<render::RunMark> marks_;
  RunLog* log_;
  RobotProcesses& processes_;
  const sim::FaultPlan& faults_;
  std::uint64_t fault_seed_;
  std::vector<bool> kills_done_;
  std::vector<int> freezes_done_;  // 0 to come, 1 frozen, 2 thawed
  std::int64_t wall_utime0_;
  std::ostream& err_;
  std::size_t lost_reported_ = 0;
  std::unique_ptr<StatusReports> statuses_;
  lcmt_sim_state state_message_;
  lcmt_mission_step mission_message_;
};

}  // namespace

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
    team = make_inproc_team(plan, o, *simulation, &why);
    if (!team) return fail(why);
  } else {
    bus = std::make_unique<::lcm::LCM>(o.lcm_url);
    if (!bus->good()) return fail("cannot open LCM at '" + o.lcm_url + "'");
    if (log) {
      log->written_by_run(std::string(lcmtypes::kSimStateChannel));
      log->written_by_run(std::string(lcmtypes::kMissionProgressChannel));
      log->record_all(*bus);
    }
    server = start_robot_processes(plan, o, *simulation, *bus, processes, stop, out, err, &why);
    if (!server) return fail(why);
    // The perceptions and commands, each on its robot's link port.
    if (log)
      for (::lcm::LCM* robot_link : server->own_links()) log->record_all(*robot_link);
  }

  for (const auto& robot : plan.robots) simulation->set_robot_name(robot.id, robot.name);

  // `mlab send`: on the robots' bus, or in process on a bus of its own.
  RunOperator op = o.operator_setup;
  std::unique_ptr<RobotRefusals> refusals;  // the changes robot processes refuse, when an operator makes them
  if (bus && attached(op)) {
    refusals = std::make_unique<RobotRefusals>(*bus);
    op.inputs.push_back(refusals.get());
  }
  std::unique_ptr<::lcm::LCM> listen_bus;
  std::unique_ptr<LcmOperatorInput> listener;
  if (op.listen) {
    if (!bus) {
      listen_bus = std::make_unique<::lcm::LCM>(o.lcm_url);
      if (!listen_bus->good()) return fail("cannot open LCM at '" + o.lcm_url + "' to listen for mlab send");
    }
    listener = std::make_unique<LcmOperatorInput>(bus ? *bus : *listen_bus, !bus, o.team_key.key, o.team_key.log);
    op.inputs.push_back(listener.get());
  }

  const auto wall_start = Clock::now();
  const auto wall_utime0 =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  // With a team key, what the robot processes refused, from their status.
  std::unique_ptr<StatusReports> robot_statuses;
  if (bus && o.team_key.key) robot_statuses = std::make_unique<StatusReports>(*bus);
  SimLink link(plan, op, *simulation, team.get(), server.get(), bus.get(), o.team_key.key, log.get(), processes,
               o.faults, o.seed, wall_utime0, err);
  link.set_listen_bus(listen_bus.get());
  const RunMeasure measure{config->formation.spacing_m, config->formation.slop_m, config->arrival_radius_m};
  link.publish(lcmtypes::kRunInfoChannel,
               make_run_info(plan, simulation->state(), o.world.solid_boundaries, measure, link.stamp()));
  for (const auto& planned : sim::planned_fault_events(o.faults, o.seed, link.stamp()))
    link.publish(lcmtypes::kFaultChannel, planned);
  std::unique_ptr<runtime::Controller> probe;  // asked for the default robot's parameters, for the observer
  runtime::Personality traits;                 // the file's traits, and those the default robot declares
  if (o.observer) {
    std::span<const runtime::Parameter> parameters;
    runtime::Controller* known = nullptr;
    if (team && !plan.robots.empty()) known = &team->controller(0);
    else if (default_robots_only(o) && o.default_controller && (probe = o.default_controller(o.seed, &why)))
      known = probe.get();
    if (known) parameters = known->parameters().parameters();
    traits = runtime::merge_personalities(op.personality ? *op.personality : runtime::Personality{},
                                          known ? known->personality() : runtime::Personality{});
    o.observer->on_start({plan, simulation->state(), true, parameters, traits.sliders.empty() ? nullptr : &traits});
  }
  const OperatorContext context = operator_context(plan, op);
  RunLoopOptions loop = loop_options(o.max_time_s, o.quiet, op, context);
  loop.observer = o.observer;
  loop.pacer = o.pacer;
  run_loop(executor, link, loop, stop, wall_start, out);
  if (server) {
    server->publish_quit();
    processes.stop(2.0);
    if (!o.faults.empty()) {
      const std::string tally = sim::fault_tally(server->stats());
      out << "mlab: faults: " << tally << "\n";
      // Into the log at once: the bus is not handled again (its robots' deaths would be
      // taken for losses).
      if (log)
        log->write_message(lcmtypes::kFaultChannel,
                           sim::fault_event(lcmt_fault_event::EVENT_TALLY, simulation->state().time_s, -1, o.seed,
                                            tally, link.stamp()),
                           link.stamp());
    }
  }
  simulation->finish();

  RunResult& r = *result;
  r = {};
  r.completed = executor.completed();
  r.steps_done = executor.steps_done();
  r.steps_total = plan.steps.size();
  r.mission_time_s = simulation->state().time_s;
  r.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const auto& m = simulation->metrics();
  r.ticks = m.ticks;
  r.robot_collisions = m.robot_collisions;
  r.obstacle_collisions = m.obstacle_collisions;
  r.robots = plan.robots.size();
  // With processes, the server knows every robot lost (including those never born).
  r.robots_lost = server ? server->lost().size() : plan.robots.size() - m.robots_alive;
  r.trajectory_hash = m.trajectory_hash;
  r.formation_samples = m.formation_samples;
  r.mean_formation_error_m = m.mean_formation_error_m;
  r.max_formation_error_m = m.max_formation_error_m;
  r.out_of_formation_share =
      m.formation_samples > 0 ? static_cast<double>(m.out_of_formation_samples) / static_cast<double>(m.formation_samples)
                              : 0.0;
  r.log_events = log ? log->events() : 0;
  if (o.team_key.key) {
    r.team_key = true;
    if (server) r.mlab_auth = server->stats().auth;
    if (listener) r.mlab_auth += listener->auth();
    if (robot_statuses)
      for (const auto id : simulation->robot_ids()) r.robots_auth += robot_statuses->of(id).auth;
  }

  if (!o.picture_png.empty() || !o.picture_svg.empty()) {
    render::RunRecord record = simulation->record();
    for (const auto& mark : link.marks()) record.add_mark(mark);
    write_pictures(plan, record, o.picture_png, o.picture_svg, err);
  }
  return true;
}

}  // namespace cohort::mlab
