#include "cohort/body/body_server.hpp"

#include "cohort/body/perception_link.hpp"
#include "cohort/body/presence_watch.hpp"
#include "cohort/body/teammate_reports.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/lcmtypes/robot_link_url.hpp"
#include "cohort/runtime/exec/executive.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/handle_any.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>

namespace cohort::body {

struct BodyServer::Impl final : PresenceListener {
  struct Served {
    std::int32_t id = -1;
    Body* body = nullptr;
    std::string perception_channel;
    ::lcm::LCM* link = nullptr;        // its perceptions out and commands in
    std::int64_t tick = 0;             // the next perception's
    bool safe = true;                  // in the safe state (until its first command)
    std::int64_t last_command_ns = 0;  // on the server's clock
  };

  Impl(const BodyServerConfig& c, runtime::exec::Clock& clk)
      : config(c),
        clock(clk),
        owned(c.shared_lcm ? nullptr : std::make_unique<::lcm::LCM>(c.lcm_url)),
        bus(c.shared_lcm ? *c.shared_lcm : *owned),
        executive({c.rate_hz}, clk) {}

  BodyServerConfig config;
  runtime::exec::Clock& clock;
  std::unique_ptr<::lcm::LCM> owned;
  ::lcm::LCM& bus;
  runtime::exec::Executive executive;
  std::vector<Served> served;
  std::vector<std::unique_ptr<::lcm::LCM>> owned_links;
  std::vector<::lcm::LCM*> all_buses;  // `bus` and the links, to wait on
  std::vector<std::int32_t> slot_of_id;  // robot id -> index in served, -1 if none
  std::unique_ptr<TeamInbox> inbox;
  std::unique_ptr<PresenceWatch> presence;
  std::unique_ptr<TeammateReports> teammates;
  std::int64_t start_ns = 0;
  lcmt_perception perception_message;
  lcmt_command command_message;
  std::vector<std::uint8_t> encoded;
  runtime::Perception perception;
  runtime::Command command;
  BodyServerStats stats;

  double time_s() const { return static_cast<double>(clock.now_ns() - start_ns) * 1e-9; }

  Served* find(std::int32_t id) {
    if (id < 0 || static_cast<std::size_t>(id) >= slot_of_id.size() || slot_of_id[static_cast<std::size_t>(id)] < 0)
      return nullptr;
    return &served[static_cast<std::size_t>(slot_of_id[static_cast<std::size_t>(id)])];
  }

  void make_safe(Served& s) {
    if (s.safe) return;
    s.body->safe_stop(time_s());
    s.safe = true;
    ++stats.safe_stops;
  }

  void on_command(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
    if (!decode_command(rb, channel, command_message)) return void(++stats.malformed);
    Served* s = find(command_message.robot_id);  // subscribed on the served robots' channels alone
    if (s == nullptr) return;
    runtime::lcm::from_message(command_message, command);
    s->body->act(time_s(), command);
    s->safe = false;
    s->last_command_ns = clock.now_ns();
    ++stats.commands;
  }

  void on_birth(const lcmt_robot_birth&) override {}
  void on_heartbeat(const lcmt_robot_heartbeat&) override {}
  void on_death(const lcmt_robot_death& death) override {
    if (teammates) teammates->forget(death.robot_id);
    if (Served* s = find(death.robot_id)) make_safe(*s);
  }

  // The executive's task: every body's perception out.
  void perceive() {
    ++stats.cycles;
    const double t = time_s();
    for (Served& s : served) {
      perception = runtime::Perception{};
      if (!s.body->sense(t, perception)) {
        ++stats.sense_failures;
        make_safe(s);
        continue;
      }
      perception.time_s = t;
      perception.robot_id = s.id;
      inbox->fill(s.id, perception);
      if (teammates) teammates->fill(s.id, config.teammate_max_age_s, perception);
      if (!encode_perception(perception, s.tick++, perception_message, encoded)) continue;
      s.link->publish(s.perception_channel, encoded.data(), static_cast<unsigned>(encoded.size()));
      ++stats.perceptions_sent;
    }
  }

  // The executive's task: a controller gone quiet leaves its body safe.
  void watch() {
    const auto timeout_ns = static_cast<std::int64_t>(config.command_timeout_s * 1e9);
    for (Served& s : served)
      if (!s.safe && clock.now_ns() - s.last_command_ns > timeout_ns) make_safe(s);
  }
};

std::unique_ptr<BodyServer> BodyServer::create(const std::vector<BoundBody>& bodies, const BodyServerConfig& config,
                                               runtime::exec::Clock& clock, std::string* error) {
  auto fail = [&](std::string message) -> std::unique_ptr<BodyServer> {
    if (error) *error = std::move(message);
    return nullptr;
  };
  if (bodies.empty()) return fail("body server: no bodies to serve");
  if (!(config.rate_hz > 0.0) || !std::isfinite(config.rate_hz))
    return fail("body_server.rate_hz = " + std::to_string(config.rate_hz) + ": must be > 0");
  if (!(config.command_timeout_s > 0.0) || !std::isfinite(config.command_timeout_s))
    return fail("body_server.command_timeout_s = " + std::to_string(config.command_timeout_s) + ": must be > 0");
  if (!(config.teammate_max_age_s > 0.0) || !std::isfinite(config.teammate_max_age_s))
    return fail("body_server.teammate_max_age_s = " + std::to_string(config.teammate_max_age_s) + ": must be > 0");
  auto impl = std::make_unique<Impl>(config, clock);
  if (!impl->bus.good()) return fail("cannot open LCM at '" + config.lcm_url + "'");
  std::vector<std::int32_t> ids;
  const bool links_shared = config.shared_lcm != nullptr && config.lcm_url.empty();
  impl->all_buses.push_back(&impl->bus);
  for (const auto& b : bodies) {
    if (b.body == nullptr) return fail("body server: robot " + std::to_string(b.robot_id) + " has no body");
    if (b.robot_id < 0) return fail("body server: robot id " + std::to_string(b.robot_id) + ": must be >= 0");
    if (std::find(ids.begin(), ids.end(), b.robot_id) != ids.end())
      return fail("body server: robot " + std::to_string(b.robot_id) + " has two bodies");
    ids.push_back(b.robot_id);
    const auto at = static_cast<std::size_t>(b.robot_id);
    if (impl->slot_of_id.size() <= at) impl->slot_of_id.resize(at + 1, -1);
    impl->slot_of_id[at] = static_cast<std::int32_t>(impl->served.size());
    std::string link_url;
    if (!links_shared && !lcmtypes::robot_link_url(config.lcm_url, b.robot_id, &link_url))
      return fail("body server: robot " + std::to_string(b.robot_id) + ": no link port on '" + config.lcm_url +
                  "' (the run's port + 1 + id must be a port, at most 65535)");
    ::lcm::LCM* link = &impl->bus;
    if (!link_url.empty()) {
      impl->owned_links.push_back(std::make_unique<::lcm::LCM>(link_url));
      link = impl->owned_links.back().get();
      if (!link->good()) return fail("cannot open robot " + std::to_string(b.robot_id) + "'s link LCM at '" + link_url + "'");
      impl->all_buses.push_back(link);
    }
    impl->served.push_back(
        {b.robot_id, b.body, lcmtypes::robot_channel(b.robot_id, lcmtypes::RobotChannel::perception), link, 0, true, 0});
  }
  Impl* p = impl.get();
  using runtime::exec::TaskFn;
  const auto budget_us = static_cast<std::int64_t>(1e6 / config.rate_hz);
  if (!p->executive.add_task({"perceive", config.rate_hz, budget_us, TaskFn::member<&Impl::perceive>(*p)}, error) ||
      !p->executive.add_task({"watch", config.rate_hz, budget_us, TaskFn::member<&Impl::watch>(*p)}, error))
    return nullptr;
  p->inbox = std::make_unique<TeamInbox>(p->bus, ids, TeamInbox::MissionSink{}, config.team_key, config.auth_log);
  p->presence = std::make_unique<PresenceWatch>(p->bus, *p);
  if (config.teammates_from_status) p->teammates = std::make_unique<TeammateReports>(p->bus, clock);
  for (const Impl::Served& s : p->served)
    s.link->subscribe(lcmtypes::robot_channel(s.id, lcmtypes::RobotChannel::command), &Impl::on_command, p);
  p->start_ns = clock.now_ns();
  if (!p->executive.start(error)) return nullptr;
  return std::unique_ptr<BodyServer>(new BodyServer(std::move(impl)));
}

BodyServer::BodyServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BodyServer::~BodyServer() = default;

void BodyServer::spin_once(int timeout_ms) {
  Impl& s = *impl_;
  runtime::lcm::handle_any(s.all_buses, timeout_ms);
  s.executive.poll(s.clock.now_ns());
}

void BodyServer::run(const std::atomic<bool>& stop) {
  Impl& s = *impl_;
  while (!stop.load()) {
    const auto wait_ns = std::max<std::int64_t>(0, s.executive.next_deadline_ns() - s.clock.now_ns());
    spin_once(static_cast<int>(std::clamp<std::int64_t>(wait_ns / 1000000, 1, 100)));
  }
  for (auto& b : s.served) s.make_safe(b);
}

bool BodyServer::safe(std::int32_t id) const {
  const auto* s = impl_->find(id);
  return s == nullptr || s->safe;
}
const BodyServerStats& BodyServer::stats() const { return impl_->stats; }
const TeamInbox& BodyServer::inbox() const { return *impl_->inbox; }

}  // namespace cohort::body
