#include "cohort/sim/server/lcm_server.hpp"

#include "cohort/body/perception_link.hpp"
#include "cohort/body/presence_watch.hpp"
#include "cohort/body/team_inbox.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/handle_any.hpp"
#include "cohort/runtime/rng.hpp"
#include "cohort/sim/server/latency_line.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_sim_clock.hpp"
#include "cohort/lcmt_sim_control.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <deque>
#include <span>
#include <thread>

namespace cohort::sim {
namespace {

using Clock = std::chrono::steady_clock;

int ms_until(Clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return ms < 0 ? 0 : static_cast<int>(ms);
}

}  // namespace

struct LcmServer::Impl final : body::PresenceListener {
  Simulation* sim = nullptr;
  LcmServerConfig config;
  std::unique_ptr<::lcm::LCM> owned;
  ::lcm::LCM* bus = nullptr;
  Roster roster;
  LcmServerStats stats;
  std::uint64_t own_malformed = 0;  // commands and controls; the inbox and presence count theirs
  std::vector<std::pair<std::int32_t, std::string>> lost;
  std::vector<std::string> perception_channels;  // by robot position
  std::vector<std::unique_ptr<::lcm::LCM>> owned_links;
  std::vector<::lcm::LCM*> links;                 // by robot position: its link (or `bus`)
  std::vector<::lcm::LCM*> all_buses;             // `bus` and the links, to wait on
  std::vector<Clock::time_point> sent_at;         // by robot position: this tick's perception
  std::vector<std::int32_t> position_of_id;       // robot id -> position, -1 if none
  std::vector<runtime::TeammateSource> teammate_sources;  // by robot position: as its birth asked
  lcmt_perception perception_message;
  lcmt_command command_message;
  std::unique_ptr<body::TeamInbox> inbox;  // the console's mission steps and joystick
  std::unique_ptr<body::PresenceWatch> presence;
  std::unique_ptr<runtime::lcm::CommandGate> control_gate;  // simulator control, signed with a team key
  std::unique_ptr<runtime::lcm::CommandSender> control_sender;  // the QUIT it sends
  std::vector<std::uint8_t> buffer;
  std::vector<std::vector<std::uint8_t>> sent_perception;  // by robot position: this tick's, encoded; empty: none
  runtime::Perception perception;
  runtime::Command command;
  bool quit = false, paused = false, reset = false;
  std::uint64_t steps_allowed = 0;  // single steps while paused
  std::uint64_t tick_index = 0;
  double tick_time_s = 0.0;
  std::vector<bool> answered_previous;  // by robot position: who answered the tick before
  std::vector<double> commanded_at_s;   // real time, by robot position: the last command's time; < 0: stopped
  Clock::time_point next_realtime_tick = Clock::now();
  runtime::Rng fault_rng{1};
  std::vector<LatencyLine> latency;                  // by robot position; empty: no latency fault
  std::vector<std::deque<runtime::Perception>> sensed;  // latency: by robot position, the last ticks'

  // Whether the fault plan drops a message to or from robot `id` now.
  bool fault_drops(std::int32_t id) {
    const bool dropped = config.faults.partitioned(id, tick_time_s) ||
                         (config.faults.loss > 0.0 && fault_rng.uniform() < config.faults.loss);
    if (dropped) ++stats.dropped_by_fault;
    return dropped;
  }

  void on_command(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
    if (!body::decode_command(rb, channel, command_message)) {
      ++own_malformed;
      return;
    }
    const std::int32_t id = command_message.robot_id;
    if (fault_drops(id)) return;
    roster.on_presence(id);
    if (config.lockstep && command_message.perception_tick != static_cast<std::int64_t>(tick_index)) {
      // The tick before, answered already: the answer to a perception sent again.
      const auto at = static_cast<std::size_t>(id);
      const bool repeat = tick_index > 0 && command_message.perception_tick == static_cast<std::int64_t>(tick_index - 1) &&
                          id >= 0 && at < position_of_id.size() && position_of_id[at] >= 0 &&
                          answered_previous[static_cast<std::size_t>(position_of_id[at])];
      ++(repeat ? stats.duplicate_commands : stats.late_commands);
      return;
    }
    if (config.lockstep) {
      const auto* e = roster.find(id);
      if (e != nullptr && e->answered) {
        ++stats.duplicate_commands;
        return;
      }
    }
    if (config.lockstep && !roster.on_command(id, tick_index)) {
      ++stats.late_commands;
      return;
    }
    runtime::lcm::from_message(command_message, command);
    const auto at = static_cast<std::size_t>(id);
    const std::int32_t position = id >= 0 && at < position_of_id.size() ? position_of_id[at] : -1;
    if (!latency.empty() && position >= 0)
      latency[static_cast<std::size_t>(position)].hold_command(tick_index, command);
    else
      sim->set_command(id, command);
    ++stats.commands;
    if (position >= 0) commanded_at_s[static_cast<std::size_t>(position)] = tick_time_s;
    if (config.lockstep && id >= 0 && static_cast<std::size_t>(id) < position_of_id.size() &&
        position_of_id[static_cast<std::size_t>(id)] >= 0) {
      const auto sent = sent_at[static_cast<std::size_t>(position_of_id[static_cast<std::size_t>(id)])];
      stats.latencies_us.push_back(
          static_cast<float>(std::chrono::duration<double, std::micro>(Clock::now() - sent).count()));
    }
  }

  void on_birth(const lcmt_robot_birth& m) override {
    roster.on_presence(m.robot_id);
    const auto at = static_cast<std::size_t>(m.robot_id);
    if (config.teammate_source || m.robot_id < 0 || at >= position_of_id.size() || position_of_id[at] < 0) return;
    auto& source = teammate_sources[static_cast<std::size_t>(position_of_id[at])];
    if (m.teammate_source == lcmt_robot_birth::TEAMMATES_SENSED) source = runtime::TeammateSource::sensed;
    else if (m.teammate_source == lcmt_robot_birth::TEAMMATES_REPORTED) source = runtime::TeammateSource::reported;
    sim->set_teammate_source(m.robot_id, source);
  }

  // Every robot's teammate source on the simulation (a new one after a reset too).
  void apply_teammate_sources() {
    const auto& ids = sim->robot_ids();
    for (std::size_t i = 0; i < ids.size() && i < teammate_sources.size(); ++i)
      sim->set_teammate_source(ids[i], config.teammate_source.value_or(teammate_sources[i]));
  }
  void on_heartbeat(const lcmt_robot_heartbeat& m) override { roster.on_presence(m.robot_id); }
  void on_death(const lcmt_robot_death& m) override {
    const auto* e = roster.find(m.robot_id);
    if (e == nullptr || e->liveness == RobotLiveness::lost) return;
    roster.on_death(m.robot_id, "died: " + m.reason);
    lose(m.robot_id, "died: " + m.reason);
  }

  void on_control(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
    std::span<const std::uint8_t> message;
    if (!control_gate->admit(channel, {static_cast<const std::uint8_t*>(rb->data), rb->data_size}, &message)) return;
    lcmt_sim_control m;
    if (m.decode(message.data(), 0, static_cast<int>(message.size())) < 0) {
      ++own_malformed;
      return;
    }
    ++stats.controls;
    switch (m.op) {
      case lcmt_sim_control::OP_PAUSE: paused = true; break;
      case lcmt_sim_control::OP_RESUME: paused = false; break;
      case lcmt_sim_control::OP_STEP: steps_allowed += m.value >= 1 ? static_cast<std::uint64_t>(m.value) : 1; break;
      case lcmt_sim_control::OP_RESET: reset = true; break;
      case lcmt_sim_control::OP_SET_SPEED_FACTOR:
        if (m.value > 0 && std::isfinite(m.value)) config.speed_factor = m.value;
        break;
      case lcmt_sim_control::OP_QUIT: quit = true; break;
      default: break;
    }
  }

  // The latency fault: robot `position`'s perception becomes the one sensed a drawn
  // number of ticks ago (the oldest kept, early in the run), stamped now.
  void delay(std::size_t position, runtime::Perception& now) {
    auto& kept = sensed[position];
    auto& line = latency[position];
    kept.push_back(now);
    while (kept.size() > line.max_ticks() + 1) kept.pop_front();
    const std::uint64_t back = std::min<std::uint64_t>(line.draw_ticks(), kept.size() - 1);
    const double stamp_s = now.time_s;
    now = kept[kept.size() - 1 - back];
    now.time_s = stamp_s;
  }

  // The latency fault: the commands due at this tick reach their vehicles.
  void deliver_held_commands() {
    const auto& ids = sim->robot_ids();
    for (std::size_t i = 0; i < ids.size() && i < latency.size(); ++i)
      if (latency[i].due_command(tick_index, &command)) sim->set_command(ids[i], command);
  }

  // Real time: every robot whose commands stopped coming `command_hold_s` ago stops
  // where it is, until its next command.
  void stop_the_silent() {
    const auto& ids = sim->robot_ids();
    for (std::size_t i = 0; i < ids.size() && i < commanded_at_s.size(); ++i) {
      if (commanded_at_s[i] < 0.0 || tick_time_s - commanded_at_s[i] < config.command_hold_s) continue;
      sim->set_command(ids[i], runtime::Command{});
      commanded_at_s[i] = -1.0;
      ++stats.held_stops;
    }
  }

  void lose(std::int32_t id, const std::string& reason) {
    sim->remove_robot(id);
    lost.emplace_back(id, reason);
  }

  void publish_clock() {
    lcmt_sim_clock clock;
    clock.sim_time_s = sim->state().time_s;
    clock.tick = static_cast<std::int64_t>(tick_index);
    clock.tick_period_s = sim->control_period_s();
    clock.speed_factor = config.speed_factor;
    clock.paused = paused;
    bus->publish(std::string(lcmtypes::kSimClockChannel), &clock);
  }

  void publish_perceptions() {
    const auto& ids = sim->robot_ids();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      auto& encoded = sent_perception[i];
      encoded.clear();
      const auto* e = roster.find(ids[i]);
      if (e == nullptr || e->liveness == RobotLiveness::lost) continue;
      if (!sim->sense(ids[i], perception)) continue;
      if (const runtime::Teleautonomy t = inbox->teleop(ids[i]); t.active) perception.teleop = t;
      if (!latency.empty()) delay(i, perception);
      perception.time_s += config.faults.skew_of(ids[i]);
      if (!body::encode_perception(perception, static_cast<std::int64_t>(tick_index), perception_message, encoded)) continue;
      sent_at[i] = Clock::now();
      if (fault_drops(ids[i])) continue;  // kept for the resend
      links[i]->publish(perception_channels[i], encoded.data(), static_cast<unsigned>(encoded.size()));
      ++stats.perceptions_sent;
    }
  }

  // Lockstep: the perception again, byte for byte (sensing again would draw new noise),
  // to every robot that has not answered this tick yet: UDP may have lost it or the
  // answer. A robot that did answer sends the same command again, counted as duplicate.
  void resend_unanswered() {
    const auto& ids = sim->robot_ids();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto* e = roster.find(ids[i]);
      if (e == nullptr || e->answered || e->liveness == RobotLiveness::lost || sent_perception[i].empty()) continue;
      if (fault_drops(ids[i])) continue;
      links[i]->publish(perception_channels[i], sent_perception[i].data(),
                        static_cast<unsigned>(sent_perception[i].size()));
      ++stats.perceptions_resent;
    }
  }

  void drain(int timeout_ms) { runtime::lcm::handle_any(all_buses, timeout_ms); }
};

std::unique_ptr<LcmServer> LcmServer::create(Simulation& simulation, const LcmServerConfig& config,
                                             std::string* error) {
  if (!(config.command_timeout_s > 0.0) || !(config.speed_factor > 0.0) || !(config.command_hold_s > 0.0) ||
      config.lost_after_misses < 1) {
    if (error) *error = "simserver: command timeout, command hold and speed factor must be > 0, lost-after-misses >= 1";
    return nullptr;
  }
  if (!(config.resend_after_s == 0.0 || config.resend_after_s >= 0.001) || !std::isfinite(config.resend_after_s)) {
    if (error) *error = "simserver: resend-after must be 0 (never) or at least 0.001 seconds";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->sim = &simulation;
  impl->config = config;
  impl->roster = Roster(RosterConfig{config.lost_after_misses});
  impl->fault_rng = runtime::Rng(config.fault_seed);
  if (config.shared_lcm) {
    impl->bus = config.shared_lcm;
  } else {
    impl->owned = std::make_unique<::lcm::LCM>(config.lcm_url);
    impl->bus = impl->owned.get();
  }
  if (!impl->bus->good()) {
    if (error) *error = "simserver: cannot open LCM at '" + config.lcm_url + "'";
    return nullptr;
  }
  Impl* p = impl.get();
  const bool links_shared = config.shared_lcm != nullptr && config.lcm_url.empty();
  p->all_buses.push_back(p->bus);
  for (auto id : simulation.robot_ids()) {
    p->roster.expect(id);
    std::string link_url;
    if (!links_shared && !lcmtypes::robot_link_url(config.lcm_url, id, &link_url)) {
      if (error)
        *error = "simserver: robot " + std::to_string(id) + ": no link port on '" + config.lcm_url +
                 "' (the run's port + 1 + id must be a port, at most 65535)";
      return nullptr;
    }
    ::lcm::LCM* link = p->bus;
    if (!link_url.empty()) {
      p->owned_links.push_back(std::make_unique<::lcm::LCM>(link_url));
      link = p->owned_links.back().get();
      if (!link->good()) {
        if (error) *error = "simserver: cannot open robot " + std::to_string(id) + "'s link LCM at '" + link_url + "'";
        return nullptr;
      }
      p->all_buses.push_back(link);
    }
    p->links.push_back(link);
    // Each robot's own channel on its own link: no pattern to match.
    link->subscribe(lcmtypes::robot_channel(id, lcmtypes::RobotChannel::command), &Impl::on_command, p);
    p->perception_channels.push_back(lcmtypes::robot_channel(id, lcmtypes::RobotChannel::perception));
    if (id >= 0) {
      if (p->position_of_id.size() <= static_cast<std::size_t>(id)) p->position_of_id.resize(id + 1, -1);
      p->position_of_id[static_cast<std::size_t>(id)] = static_cast<std::int32_t>(p->perception_channels.size() - 1);
    }
  }
  // Until its birth says otherwise, a robot has what the simulation was set up with.
  for (auto id : simulation.robot_ids()) p->teammate_sources.push_back(simulation.teammate_source(id));
  p->apply_teammate_sources();
  p->sent_at.assign(p->perception_channels.size(), Clock::now());
  p->sent_perception.resize(p->perception_channels.size());
  p->answered_previous.assign(p->perception_channels.size(), false);
  p->commanded_at_s.assign(p->perception_channels.size(), -1.0);
  if (config.faults.latency_s > 0.0 || config.faults.jitter_s > 0.0) {
    // Each robot its own stream of delays, from the run's seed and its id.
    for (auto id : simulation.robot_ids())
      p->latency.emplace_back(config.faults.latency_s, config.faults.jitter_s, simulation.control_period_s(),
                              config.fault_seed * 1000003u + static_cast<std::uint64_t>(id) + 1u);
    p->sensed.resize(p->latency.size());
  }
  p->stats.latencies_us.reserve(1 << 20);
  p->presence = std::make_unique<body::PresenceWatch>(*p->bus, *p);
  // The robot the step is for is the channel's; the world keeps it for the robot's
  // next perception and for its measures.
  p->inbox = std::make_unique<body::TeamInbox>(*p->bus, simulation.robot_ids(),
                                               [p](std::int32_t id, const runtime::MissionStep& step) {
                                                 p->sim->set_mission(id, step);
                                                 ++p->stats.missions;
                                               },
                                               config.team_key, config.auth_log);
  p->control_gate = std::make_unique<runtime::lcm::CommandGate>(config.team_key, config.auth_log);
  p->control_sender = std::make_unique<runtime::lcm::CommandSender>(*p->bus, config.team_key, "simserver");
  p->bus->subscribe(std::string(lcmtypes::kSimControlChannel), &Impl::on_control, p);
  return std::unique_ptr<LcmServer>(new LcmServer(std::move(impl)));
}

LcmServer::LcmServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LcmServer::~LcmServer() = default;

bool LcmServer::wait_for_births(const std::atomic<bool>& stop) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<int>(impl_->config.wait_births_s * 1000));
  while (!impl_->roster.all_present() && !stop.load() && !impl_->quit && Clock::now() < deadline)
    impl_->drain(std::min(100, ms_until(deadline)));
  for (const auto& e : impl_->roster.entries()) {
    if (e.liveness != RobotLiveness::expected) continue;
    impl_->roster.on_death(e.id, "never announced itself");
    impl_->lose(e.id, "never announced itself");
  }
  impl_->next_realtime_tick = Clock::now();
  return impl_->lost.empty();
}

bool LcmServer::tick() {
  Impl& s = *impl_;
  if (s.quit) return false;
  if (s.paused) {
    if (s.steps_allowed == 0) return false;
    --s.steps_allowed;
  }
  s.tick_time_s = s.sim->state().time_s;
  s.roster.begin_tick(s.tick_index);
  s.publish_clock();
  s.publish_perceptions();
  if (s.config.lockstep) {
    const auto deadline = Clock::now() + std::chrono::microseconds(static_cast<std::int64_t>(s.config.command_timeout_s * 1e6));
    const auto resend_every = std::chrono::microseconds(static_cast<std::int64_t>(s.config.resend_after_s * 1e6));
    auto next_resend = Clock::now() + resend_every;
    while (!s.roster.tick_complete() && Clock::now() < deadline && !s.quit) {
      const auto until = s.config.resend_after_s > 0.0 ? std::min(deadline, next_resend) : deadline;
      s.drain(std::max(1, ms_until(until)));
      const auto now = Clock::now();
      if (s.config.resend_after_s > 0.0 && now >= next_resend && now < deadline && !s.roster.tick_complete()) {
        s.resend_unanswered();
        next_resend = Clock::now() + resend_every;
      }
    }
    if (!s.roster.tick_complete()) {
      std::vector<std::int32_t> before;
      for (const auto& e : s.roster.entries())
        if (e.liveness != RobotLiveness::lost) before.push_back(e.id);
      s.stats.missed_commands += static_cast<std::uint64_t>(s.roster.end_tick_timeout());
      for (auto id : before) {
        const auto* e = s.roster.find(id);
        if (e->liveness == RobotLiveness::lost) s.lose(id, e->lost_reason);
      }
    }
  } else {
    // Real time: whatever commands arrive until the tick's wall-clock deadline.
    s.next_realtime_tick += std::chrono::microseconds(
        static_cast<std::int64_t>(1e6 * s.sim->control_period_s() / s.config.speed_factor));
    while (Clock::now() < s.next_realtime_tick && !s.quit) s.drain(ms_until(s.next_realtime_tick));
    s.stop_the_silent();
  }
  if (s.config.lockstep) {
    const auto& ids = s.sim->robot_ids();
    for (std::size_t i = 0; i < ids.size() && i < s.answered_previous.size(); ++i) {
      const auto* e = s.roster.find(ids[i]);
      s.answered_previous[i] = e != nullptr && e->answered;
    }
  }
  if (!s.latency.empty()) s.deliver_held_commands();
  s.sim->advance();
  ++s.tick_index;
  return true;
}

void LcmServer::spin(int timeout_ms) { impl_->drain(timeout_ms); }

void LcmServer::publish_quit() {
  lcmt_sim_control quit{};
  quit.op = lcmt_sim_control::OP_QUIT;
  impl_->control_sender->publish(std::string(lcmtypes::kSimControlChannel), quit);
}

::lcm::LCM& LcmServer::bus() { return *impl_->bus; }

bool LcmServer::quit_requested() const { return impl_->quit; }
bool LcmServer::paused() const { return impl_->paused; }
bool LcmServer::reset_requested() const { return impl_->reset; }
void LcmServer::set_simulation(Simulation& simulation) {
  impl_->sim = &simulation;
  impl_->apply_teammate_sources();
  impl_->reset = false;
  impl_->tick_index = 0;
  impl_->answered_previous.assign(impl_->answered_previous.size(), false);
  impl_->commanded_at_s.assign(impl_->commanded_at_s.size(), -1.0);
  for (auto& kept : impl_->sensed) kept.clear();
  for (auto& line : impl_->latency) line.clear();
}
const Roster& LcmServer::roster() const { return impl_->roster; }
const LcmServerStats& LcmServer::stats() const {
  LcmServerStats& s = impl_->stats;
  s.malformed = impl_->own_malformed + impl_->presence->malformed() + impl_->inbox->stats().malformed;
  s.unknown_missions = impl_->inbox->stats().unknown_missions;
  s.auth = impl_->inbox->stats().auth;
  s.auth += impl_->control_gate->counts();
  return s;
}
const std::vector<std::pair<std::int32_t, std::string>>& LcmServer::lost() const { return impl_->lost; }
::lcm::LCM* LcmServer::link(std::int32_t id) const {
  const auto at = static_cast<std::size_t>(id);
  if (id < 0 || at >= impl_->position_of_id.size() || impl_->position_of_id[at] < 0) return nullptr;
  return impl_->links[static_cast<std::size_t>(impl_->position_of_id[at])];
}
std::span<::lcm::LCM* const> LcmServer::own_links() const {
  return std::span<::lcm::LCM* const>(impl_->all_buses).subspan(1);
}

}  // namespace cohort::sim
