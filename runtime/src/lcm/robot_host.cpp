#include "cohort/runtime/lcm/robot_host.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
#include "cohort/runtime/exec/executive.hpp"
#include "cohort/runtime/exec/external_tick_clock.hpp"
#include "cohort/runtime/exec/steady_clock.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/handle_any.hpp"
#include "cohort/runtime/lcm/message_check.hpp"
#include "cohort/support/format_number.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_parameter_refusal.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_heartbeat.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_sim_control.hpp"

#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <span>
#include <string_view>

namespace cohort::runtime::lcm {
namespace {

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

}  // namespace

struct RobotHost::Impl {
  Impl(Controller& c, const RobotHostConfig& cfg, const std::string& link_url)
      : controller(c),
        config(cfg),
        owned_lcm(cfg.shared_lcm ? nullptr : std::make_unique<::lcm::LCM>(cfg.lcm_url)),
        lcm(cfg.shared_lcm ? *cfg.shared_lcm : *owned_lcm),
        owned_link(link_url.empty() ? nullptr : std::make_unique<::lcm::LCM>(link_url)),
        link(owned_link ? *owned_link : lcm),
        executive({cfg.rate_hz}, cfg.lockstep ? static_cast<exec::Clock&>(tick_clock) : steady_clock, steady_clock),
        wall(cfg.wall_clock ? *cfg.wall_clock : steady_clock),
        housekeeping({cfg.status_period_s > 0.0 ? 1.0 / cfg.status_period_s : 1.0 / cfg.heartbeat_period_s}, wall,
                     steady_clock),
        gate(cfg.team_key, cfg.auth_log) {}

  Controller& controller;
  RobotHostConfig config;
  std::unique_ptr<::lcm::LCM> owned_lcm;
  ::lcm::LCM& lcm;
  std::unique_ptr<::lcm::LCM> owned_link;
  ::lcm::LCM& link;  // perceptions in, commands out: the robot's own port, or `lcm`
  std::array<::lcm::LCM*, 2> buses{};
  exec::ExternalTickClock tick_clock;
  exec::SteadyClock steady_clock;
  exec::Executive executive;     // the control step, on the tick clock (lockstep) or steady
  exec::Clock& wall;
  exec::Executive housekeeping;  // heartbeat and status, on the wall clock
  CommandGate gate;              // parameter changes and controls: signed, with a team key
  std::string perception_channel, command_channel, heartbeat_channel, status_channel;
  lcmt_perception perception_message;  // decoded into, storage reused
  lcmt_command command_message;
  lcmt_robot_status status_message;    // filled in place, storage reused
  std::vector<std::uint8_t> encode_buffer;
  Perception perception;
  std::int64_t perception_tick = 0;  // the latest perception's (the message's; a Perception has none)
  Command command;
  // What the status reports: the perception last stepped on and the command that
  // answered it (copied at each step; no allocation).
  struct Stepped {
    Pose2 pose;
    double speed_mps = 0.0;
    double time_s = 0.0;
    std::int64_t tick = 0;
    std::int32_t step_index = -1;
    Label step_label;
    std::int32_t fsa_state = -1;
    Label fsa_state_name;
    ActiveBehaviors behaviors;
  } stepped;
  bool have_perception = false;
  bool stepped_once = false;  // the controller has stepped (since the start or a reset)
  bool fresh_perception = false;
  bool quit = false;
  bool suspended = false;  // the device is faulted: silent, no steps
  bool heard_console = false;   // a mission step has come from a console
  bool console_silent = false;  // ... and none for console_timeout_s since: no steps
  std::int64_t console_heard_ns = 0;  // on the wall clock
  RobotHostStats stats;
  std::int64_t heartbeat_sequence = 0;
  // The traits the console may move: the personality file's (config.personality),
  // then the controller's own that the file does not have; and where each slider is.
  Personality personality;
  std::vector<double> trait_positions;

  void on_perception(const ::lcm::ReceiveBuffer* buffer, const std::string&) {
    if (perception_message.decode(buffer->data, 0, buffer->data_size) < 0 || !refusal(perception_message).empty()) {
      ++stats.malformed;
      return;
    }
    from_message(perception_message, perception);
    perception_tick = perception_message.tick;
    ++stats.perceptions;
    have_perception = true;
    fresh_perception = true;
  }

  // What arrived on a command-like channel, as the gate lets it in.
  bool admit(const ::lcm::ReceiveBuffer* buffer, const std::string& channel, std::span<const std::uint8_t>* message) {
    const bool ok =
        gate.admit(channel, {static_cast<const std::uint8_t*>(buffer->data), buffer->data_size}, message);
    stats.auth = gate.counts();
    return ok;
  }

  void on_parameter(const ::lcm::ReceiveBuffer* buffer, const std::string& channel) {
    std::span<const std::uint8_t> message;
    if (!admit(buffer, channel, &message)) return;
    lcmt_parameter_change change;
    if (change.decode(message.data(), 0, static_cast<int>(message.size())) < 0) {
      ++stats.malformed;
      return;
    }
    if (change.target_robot_id != lcmt_parameter_change::ALL_ROBOTS && change.target_robot_id != config.id) return;
    std::string error;
    bool ok;
    if (change.kind == lcmt_parameter_change::KIND_SLIDER) {
      ok = apply_slider(personality, change.slider_title, change.slider_position, controller.parameters(), &error);
      if (ok) {
        const Slider* slider = personality.find(change.slider_title);
        trait_positions[static_cast<std::size_t>(slider - personality.sliders.data())] =
            std::isfinite(change.slider_position) ? std::clamp(change.slider_position, 0.0, 1.0)
                                                  : slider->default_position;
      }
    } else {
      ok = controller.parameters().set(change.key, change.value, &error);
    }
    ++(ok ? stats.parameter_changes : stats.refused_parameter_changes);
    if (!ok) refuse(change, error);
  }

  // Tells the console a change was refused, and why (COHORT/PARAMS/REFUSED).
  void refuse(const lcmt_parameter_change& change, const std::string& reason) {
    lcmt_parameter_refusal refusal;
    refusal.utime = wall_utime();
    refusal.robot_id = config.id;
    refusal.change_utime = change.utime;
    refusal.change = change.kind == lcmt_parameter_change::KIND_SLIDER
                         ? "personality " + change.slider_title + " " + support::shortest_number(change.slider_position)
                         : "param " + change.key + " " + support::shortest_number(change.value);
    refusal.reason = reason;
    lcm.publish(std::string(lcmtypes::kParamsRefusedChannel), &refusal);
  }

  void on_control(const ::lcm::ReceiveBuffer* buffer, const std::string& channel) {
    std::span<const std::uint8_t> message;
    if (!admit(buffer, channel, &message)) return;
    lcmt_sim_control control;
    if (control.decode(message.data(), 0, static_cast<int>(message.size())) < 0) {
      ++stats.malformed;
      return;
    }
    if (control.op == lcmt_sim_control::OP_QUIT) quit = true;
    // After a reset the clock starts again: its first tick is a new one, whatever its time.
    if (control.op == lcmt_sim_control::OP_RESET) stepped_once = false;
  }

  // A mission step on the robot's own channel: its console is there.
  void on_console(const ::lcm::ReceiveBuffer*, const std::string&) {
    heard_console = true;
    console_heard_ns = wall.now_ns();
    if (!console_silent) return;
    console_silent = false;
    if (config.hardware != nullptr) announce_birth();
  }

  // A console that went silent: a simulated robot ends; one on hardware stops and waits.
  void check_console() {
    if (!heard_console || console_silent || !(config.console_timeout_s > 0.0)) return;
    if (static_cast<double>(wall.now_ns() - console_heard_ns) * 1e-9 < config.console_timeout_s) return;
    console_silent = true;
    ++stats.console_silences;
    const std::string why = "console silent for " + support::shortest_number(config.console_timeout_s) + " s";
    if (config.hardware == nullptr) {
      announce_death(why);
      quit = true;
      return;
    }
    have_perception = false;  // what came before is stale once the console is back
    announce_death(why + ": stopped, waiting for it");
  }

  // The executive's one task: step the controller on the latest perception.
  void control_step() {
    if (!have_perception || suspended || console_silent) return;
    controller.step(perception, command);
    stepped_once = true;
    stepped.pose = perception.pose;
    stepped.speed_mps = perception.speed_mps;
    stepped.time_s = perception.time_s;
    stepped.tick = perception_tick;
    stepped.step_index = perception.mission.step_index;
    stepped.step_label = perception.mission.step_label;
    stepped.fsa_state = command.fsa_state;
    stepped.fsa_state_name = command.fsa_state_name;
    stepped.behaviors = command.behaviors;
    to_message(command, config.id, perception.time_s, perception_tick, command_message);
    if (publish_command()) ++stats.commands;
  }

  // Publishes command_message, the last command computed.
  bool publish_command() {
    const int size = command_message.getEncodedSize();
    encode_buffer.resize(static_cast<std::size_t>(size));
    if (command_message.encode(encode_buffer.data(), 0, size) != size) return false;
    link.publish(command_channel, encode_buffer.data(), static_cast<unsigned>(size));
    return true;
  }

  void fill_loop_stats(lcmt_loop_stats& loop) const {
    const exec::Stats s = executive.stats();
    loop.rate_hz = config.rate_hz;
    loop.cycles = static_cast<std::int64_t>(s.cycles);
    loop.overruns = static_cast<std::int64_t>(s.overrun_cycles);
    loop.slips = static_cast<std::int64_t>(s.slips);
    loop.last_step_us = static_cast<std::int32_t>(s.last_step_us);
    loop.max_step_us = static_cast<std::int32_t>(s.max_step_us);
  }

  void publish_status() {
    lcmt_robot_status& m = status_message;
    m.utime = wall_utime();
    m.robot_id = config.id;
    to_message(stepped.pose, m.pose);
    m.speed_mps = stepped.speed_mps;
    m.perception_time_s = stepped.time_s;
    m.mission_step_index = stepped.step_index;
    const std::string_view label = stepped.step_label.view();
    m.mission_step_label.assign(label.data(), label.size());
    m.fsa_state = stepped.fsa_state;
    const std::string_view state = stepped.fsa_state_name.view();
    m.fsa_state_name.assign(state.data(), state.size());
    // What the command that answered it reports it came from. The arrays keep room
    // for kMaxActiveBehaviors (set at create); LCM encodes the first num of them.
    m.num_active_behaviors = static_cast<std::int32_t>(stepped.behaviors.size());
    for (std::size_t i = 0; i < stepped.behaviors.size(); ++i) {
      const std::string_view name = stepped.behaviors[i].name.view();
      m.active_behaviors[i].assign(name.data(), name.size());
      m.active_gains[i] = stepped.behaviors[i].gain;
    }
    const auto parameters = controller.parameters().parameters();
    for (std::size_t i = 0; i < parameters.size() && i < m.parameter_values.size(); ++i)
      m.parameter_values[i] = *parameters[i].value;
    for (std::size_t i = 0; i < trait_positions.size(); ++i) m.traits[i].position = trait_positions[i];
    fill_loop_stats(m.loop);
    to_message(stats.auth, m.auth);
    // Cycles with no perception yet are no steps: the pose is not known (see the message).
    if (!stepped_once) m.loop.cycles = 0;
    const int size = m.getEncodedSize();
    encode_buffer.resize(static_cast<std::size_t>(size));
    if (m.encode(encode_buffer.data(), 0, size) == size) {
      lcm.publish(status_channel, encode_buffer.data(), static_cast<unsigned>(size));
      ++stats.statuses;
    }
  }

  void heartbeat() {
    lcmt_robot_heartbeat beat;
    beat.utime = wall_utime();
    beat.robot_id = config.id;
    beat.sequence = heartbeat_sequence++;
    fill_loop_stats(beat.loop);
    lcm.publish(heartbeat_channel, &beat);
    ++stats.heartbeats;
  }

  void spin(int timeout_ms) {
    // In lockstep every perception is its own tick: step before taking the next.
    handle_any(buses, timeout_ms, exec::TaskFn::member<&Impl::after_message>(*this));
    check_hardware();
    if (suspended) return;
    check_console();
    if (quit) return;
    if (!config.lockstep) executive.poll(steady_clock.now_ns());
    housekeeping.poll(wall.now_ns());
  }

  // The device's fault, as it comes and goes: a death, then a birth again.
  void check_hardware() {
    if (config.hardware == nullptr) return;
    const bool faulted = config.hardware->faulted(nullptr);
    if (faulted == suspended) return;
    suspended = faulted;
    if (faulted) {
      std::string why;
      config.hardware->faulted(&why);
      ++stats.hardware_faults;
      have_perception = false;  // what came before the fault is stale once it clears
      announce_death("fault: " + why);
    } else {
      announce_birth();
    }
  }

  void announce_birth() {
    lcmt_robot_birth birth;
    birth.utime = wall_utime();
    birth.robot_id = config.id;
    birth.name = config.name;
    birth.executable = config.name;
    birth.host = host_name();
    birth.robot_type = config.robot_type;
    birth.pid = static_cast<std::int32_t>(getpid());
    birth.teammate_source = controller.teammate_source() == TeammateSource::sensed ? lcmt_robot_birth::TEAMMATES_SENSED
                                                                                   : lcmt_robot_birth::TEAMMATES_REPORTED;
    lcm.publish(std::string(lcmtypes::kBirthChannel), &birth);
  }

  void announce_death(const std::string& reason) {
    lcmt_robot_death death;
    death.utime = wall_utime();
    death.robot_id = config.id;
    death.reason = reason;
    lcm.publish(std::string(lcmtypes::kDeathChannel), &death);
  }

  void after_message() {
    if (config.lockstep && fresh_perception) step_lockstep();
  }

  void step_lockstep() {
    fresh_perception = false;
    // The tick already stepped, sent again: the same answer again, and the controller
    // is not stepped twice.
    if (stepped_once && perception_tick == stepped.tick) {
      if (publish_command()) ++stats.repeated_commands;
      return;
    }
    const auto t_ns = static_cast<std::int64_t>(std::llround(perception.time_s * 1e9));
    tick_clock.on_tick(std::max(t_ns, tick_clock.now_ns()));
    executive.tick(tick_clock.now_ns());
  }
};

std::unique_ptr<RobotHost> RobotHost::create(Controller& controller, const RobotHostConfig& config,
                                             std::string* error) {
  if (config.id < 0) {
    if (error) *error = "robot.id = " + std::to_string(config.id) + ": must be >= 0";
    return nullptr;
  }
  if (!(config.heartbeat_period_s > 0.0)) {
    if (error) *error = "robot.heartbeat_period_s = " + std::to_string(config.heartbeat_period_s) + ": must be > 0";
    return nullptr;
  }
  if (!(config.status_period_s >= 0.0) || !std::isfinite(config.status_period_s)) {
    if (error) *error = "robot.status_period_s = " + std::to_string(config.status_period_s) + ": must be >= 0 (0: no status)";
    return nullptr;
  }
  if (!(config.console_timeout_s >= 0.0) || !std::isfinite(config.console_timeout_s)) {
    if (error) *error = "robot.console_timeout_s = " + std::to_string(config.console_timeout_s) + ": must be >= 0 (0: for ever)";
    return nullptr;
  }
  std::string link_url;
  const bool link_shared = config.shared_lcm != nullptr && config.lcm_url.empty();
  if (!link_shared && !lcmtypes::robot_link_url(config.lcm_url, config.id, &link_url)) {
    if (error)
      *error = "robot " + std::to_string(config.id) + ": no link port on '" + config.lcm_url +
               "' (the run's port + 1 + id must be a port, at most 65535)";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>(controller, config, link_url);
  if (!impl->lcm.good()) {
    if (error) *error = "cannot open LCM at '" + config.lcm_url + "'";
    return nullptr;
  }
  if (!impl->link.good()) {
    if (error) *error = "cannot open the robot's link LCM at '" + link_url + "'";
    return nullptr;
  }
  impl->buses = {&impl->lcm, &impl->link};
  if (!impl->executive.valid()) {
    if (error) *error = impl->executive.config_error();
    return nullptr;
  }
  Impl* p = impl.get();
  if (!p->executive.add_task({"control", config.rate_hz, static_cast<std::int64_t>(1e6 / config.rate_hz),
                              exec::TaskFn::member<&Impl::control_step>(*p)},
                             error) ||
      !p->executive.start(error))
    return nullptr;
  // Heartbeats and status in their own table on the wall clock: they go on while a
  // lockstep simulator is paused, and say the robot is there.
  const double heartbeat_hz = 1.0 / config.heartbeat_period_s;
  const auto base_us = static_cast<std::int64_t>(1e6 / p->housekeeping.config().rate_hz);
  if (config.status_period_s > 0.0 &&
      !p->housekeeping.add_task({"status", 1.0 / config.status_period_s,
                                 base_us,
                                 exec::TaskFn::member<&Impl::publish_status>(*p)},
                                error))
    return nullptr;
  if (!p->housekeeping.valid()) {
    if (error) *error = p->housekeeping.config_error();
    return nullptr;
  }
  if (!p->housekeeping.add_task({"heartbeat", heartbeat_hz, base_us,
                                 exec::TaskFn::member<&Impl::heartbeat>(*p)},
                                nullptr)) {
    if (error)
      *error = "robot.heartbeat_period_s = " + std::to_string(config.heartbeat_period_s) +
               ": must be a whole multiple of robot.status_period_s = " + std::to_string(config.status_period_s);
    return nullptr;
  }
  if (!p->housekeeping.start(error)) return nullptr;
  p->perception_channel = lcmtypes::robot_channel(config.id, lcmtypes::RobotChannel::perception);
  p->command_channel = lcmtypes::robot_channel(config.id, lcmtypes::RobotChannel::command);
  p->heartbeat_channel = lcmtypes::robot_channel(config.id, lcmtypes::RobotChannel::heartbeat);
  p->status_channel = lcmtypes::robot_channel(config.id, lcmtypes::RobotChannel::status);
  // Room for any label (31 characters), so filling the status never allocates.
  p->status_message.mission_step_label.reserve(Label::kMaxLength + 1);
  p->status_message.fsa_state_name.reserve(Label::kMaxLength + 1);
  p->status_message.active_behaviors.resize(kMaxActiveBehaviors);
  for (auto& name : p->status_message.active_behaviors) name.reserve(Label::kMaxLength + 1);
  p->status_message.active_gains.resize(kMaxActiveBehaviors);
  // The keys are the controller's for good: only the values change.
  for (const auto& parameter : controller.parameters().parameters()) p->status_message.parameter_keys.push_back(parameter.key);
  p->status_message.num_parameters = static_cast<std::int32_t>(p->status_message.parameter_keys.size());
  p->status_message.parameter_values.resize(p->status_message.parameter_keys.size());
  p->personality = merge_personalities(config.personality ? *config.personality : Personality{}, controller.personality());
  for (const auto& slider : p->personality.sliders) {
    lcmt_trait trait;
    trait.name = slider.title;
    trait.position = slider.default_position;
    for (const auto& parameter : slider.parameters) trait.keys.push_back(parameter.key);
    trait.num_keys = static_cast<std::int32_t>(trait.keys.size());
    p->status_message.traits.push_back(std::move(trait));
    p->trait_positions.push_back(slider.default_position);
  }
  p->status_message.num_traits = static_cast<std::int32_t>(p->status_message.traits.size());
  if (p->config.name.empty()) p->config.name = std::string(controller.name());
  p->link.subscribe(p->perception_channel, &Impl::on_perception, p);
  p->lcm.subscribe(std::string(lcmtypes::kParamsChannel), &Impl::on_parameter, p);
  // A lockstep simulator (mlab) puts its changes on the link, in order with the perceptions.
  if (&p->link != &p->lcm) p->link.subscribe(std::string(lcmtypes::kParamsChannel), &Impl::on_parameter, p);
  p->lcm.subscribe(std::string(lcmtypes::kSimControlChannel), &Impl::on_control, p);
  p->lcm.subscribe(lcmtypes::robot_channel(config.id, lcmtypes::RobotChannel::mission), &Impl::on_console, p);
  return std::unique_ptr<RobotHost>(new RobotHost(std::move(impl)));
}

RobotHost::RobotHost(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotHost::~RobotHost() = default;

void RobotHost::announce_birth() { impl_->announce_birth(); }
void RobotHost::announce_death(const std::string& reason) { impl_->announce_death(reason); }

void RobotHost::spin_once(int timeout_ms) { impl_->spin(timeout_ms); }
void RobotHost::publish_status() { impl_->publish_status(); }

int RobotHost::run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  // A device faulted from the start: silent until it can be driven (then a birth).
  if (m.config.hardware != nullptr && m.config.hardware->faulted(nullptr)) m.suspended = true;
  else announce_birth();
  const int timeout_ms = std::max(1, static_cast<int>(500.0 / m.config.rate_hz));
  while (!stop.load() && !m.quit) m.spin(timeout_ms);
  if (!m.suspended && !m.console_silent) announce_death(m.quit ? "quit" : "stopped");
  return 0;
}

const RobotHostStats& RobotHost::stats() const { return impl_->stats; }
bool RobotHost::quit_requested() const { return impl_->quit; }
bool RobotHost::suspended() const { return impl_->suspended; }
bool RobotHost::console_silent() const { return impl_->console_silent; }

}  // namespace cohort::runtime::lcm
