#include "cohort/hw/emulator/emulator.hpp"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace cohort::hw::emulator {

namespace {

using Clock = std::chrono::steady_clock;

struct Robot {
  Robot(const EmulatedRobotConfig& c, const CognachromeConfig& camera, std::uint64_t seed)
      : base(c.base), line(c.link_path, seed), tape(c.tape) {
    if (c.vision) {
      board = std::make_unique<CognachromeBoard>(camera);
      vision_line = std::make_unique<EmulatedLine>(c.vision_link_path, seed ^ 0x5eed);
    }
  }
  NomadBase base;
  EmulatedLine line;
  runtime::Label tape;
  std::unique_ptr<CognachromeBoard> board;
  std::unique_ptr<EmulatedLine> vision_line;
  nomad::PacketDecoder decoder;
  double drain_until_s = -1.0;
  std::uint64_t drained_bytes = 0;
};

}  // namespace

struct Emulator::Impl {
  EmulatorConfig config;
  std::vector<std::unique_ptr<Robot>> robots;
  std::vector<MovingCircle> circles;
  std::vector<TapedRobot> taped;
  Clock::time_point start = Clock::now();
  std::int64_t steps = 0;  // the bases are at steps * step_s
  mutable std::mutex mutex;

  double now_s() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  double stepped_s() const { return static_cast<double>(steps) * config.step_s; }

  void reply(Robot& r, const nomad::Packet& packet, double now) {
    const nomad::EncodedPacket bytes = nomad::encode_packet(packet);
    r.line.send(bytes.view(), now);
  }

  void take(Robot& r, const std::vector<std::uint8_t>& bytes, double now) {
    nomad::Packet answer;
    for (const std::uint8_t b : bytes) {
      if (now < r.drain_until_s) {
        ++r.drained_bytes;
        r.drain_until_s = now + config.drain_quiet_s;
        continue;
      }
      const nomad::DecodeStatus s = r.decoder.push(b);
      if (nomad::is_drop(s)) {
        r.drain_until_s = now + config.drain_quiet_s;
        continue;
      }
      if (s != nomad::DecodeStatus::packet) continue;
      const nomad::Packet& p = r.decoder.packet();
      nomad::Request request;
      if (!nomad::parse_request(p, &request)) {
        r.base.refuse(p.type, &answer);
        reply(r, answer, now);
      } else if (r.base.handle(request, stepped_s(), &answer)) {
        reply(r, answer, now);
      }
    }
  }

  void step_to(double now) {
    // Far behind (the machine stalled): go on from now rather than race to catch up.
    if (now - stepped_s() > 0.5) steps = static_cast<std::int64_t>(std::floor(now / config.step_s));
    while (stepped_s() + config.step_s <= now) {
      ++steps;
      circles.clear();
      for (std::size_t i = 0; i < robots.size(); ++i)
        circles.push_back({static_cast<std::int32_t>(i), robots[i]->base.pose().position_m, robots[i]->base.config().radius_m});
      for (std::size_t i = 0; i < robots.size(); ++i) {
        SceneView view{&config.scene, circles, static_cast<std::int32_t>(i)};
        nomad::Packet answer;
        if (robots[i]->base.step(stepped_s(), view, &answer)) reply(*robots[i], answer, now);
      }
      see(now);
    }
  }

  // Every vision board's frame, where one is due.
  void see(double now) {
    taped.clear();
    for (std::size_t i = 0; i < robots.size(); ++i) taped.push_back({circles[i], robots[i]->tape});
    for (std::size_t i = 0; i < robots.size(); ++i) {
      Robot& r = *robots[i];
      if (!r.board || !r.vision_line->plugged()) continue;
      SceneView view{&config.scene, circles, static_cast<std::int32_t>(i)};
      cognachrome::Frame frame;
      if (r.board->frame_due(stepped_s(), r.base.pose().position_m, r.base.turret_heading_rad(), view, taped, &frame))
        r.vision_line->send(cognachrome::encode_frame(frame), now);
    }
  }

  EmulatedLine* line_of(std::size_t i, Line which) {
    Robot& r = *robots.at(i);
    return which == Line::base ? &r.line : r.vision_line.get();
  }

  // How long the server may wait in poll() before something is due, ms.
  int wait_ms(int timeout_ms) const {
    double due = stepped_s() + config.step_s;
    for (const auto& r : robots) {
      due = std::min(due, r->line.next_due_s());
      if (r->vision_line) due = std::min(due, r->vision_line->next_due_s());
    }
    const double wait = std::max(0.0, due - now_s());
    return std::clamp(static_cast<int>(std::ceil(wait * 1000.0)), 0, timeout_ms);
  }
};

std::unique_ptr<Emulator> Emulator::create(EmulatorConfig config, std::string* error) {
  if (config.robots.empty()) {
    if (error) *error = "emulator: no robots";
    return nullptr;
  }
  if (!(config.step_s > 0.0)) {
    if (error) *error = "emulator.step_s: must be > 0";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->config = std::move(config);
  for (std::size_t i = 0; i < impl->config.robots.size(); ++i) {
    auto r = std::make_unique<Robot>(impl->config.robots[i], impl->config.camera, impl->config.seed * 1000003u + i);
    if (!r->line.plug(error)) return nullptr;
    if (r->vision_line && !r->vision_line->plug(error)) return nullptr;
    impl->robots.push_back(std::move(r));
  }
  return std::unique_ptr<Emulator>(new Emulator(std::move(impl)));
}

Emulator::Emulator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Emulator::~Emulator() = default;

void Emulator::serve(int timeout_ms) {
  Impl& m = *impl_;
  std::vector<pollfd> fds;
  int wait = 0;
  {
    std::lock_guard lock(m.mutex);
    for (const auto& r : m.robots) {
      if (r->line.fd() >= 0) fds.push_back({r->line.fd(), POLLIN, 0});
      if (r->vision_line && r->vision_line->fd() >= 0) fds.push_back({r->vision_line->fd(), POLLIN, 0});
    }
    wait = m.wait_ms(timeout_ms);
  }
  ::poll(fds.data(), fds.size(), wait);
  std::lock_guard lock(m.mutex);
  const double now = m.now_s();
  for (auto& r : m.robots) {
    if (r->line.plugged()) {
      const auto bytes = r->line.receive(0);
      if (!bytes.empty()) m.take(*r, bytes, now);
    }
    if (r->vision_line && r->vision_line->plugged()) {
      const auto bytes = r->vision_line->receive(0);
      if (!bytes.empty()) r->board->receive(bytes);
    }
  }
  m.step_to(now);
  for (auto& r : m.robots) {
    r->line.flush(now);
    if (r->vision_line) r->vision_line->flush(now);
  }
}

void Emulator::run(const std::atomic<bool>& stop) {
  while (!stop.load()) serve(50);
}

std::size_t Emulator::size() const { return impl_->robots.size(); }

std::string Emulator::path(std::size_t i, Line which) const {
  std::lock_guard lock(impl_->mutex);
  const EmulatedLine* line = impl_->line_of(i, which);
  return line != nullptr && line->plugged() ? line->path() : std::string();
}

void Emulator::set_faults(std::size_t i, const LineFaults& faults, Line which) {
  std::lock_guard lock(impl_->mutex);
  if (EmulatedLine* line = impl_->line_of(i, which)) line->faults = faults;
}

void Emulator::unplug(std::size_t i, Line which) {
  std::lock_guard lock(impl_->mutex);
  if (EmulatedLine* line = impl_->line_of(i, which)) line->unplug();
  if (which == Line::base) impl_->robots.at(i)->decoder.reset();
}

bool Emulator::plug(std::size_t i, std::string* error, Line which) {
  std::lock_guard lock(impl_->mutex);
  EmulatedLine* line = impl_->line_of(i, which);
  if (line == nullptr) {
    if (error) *error = "robot " + std::to_string(i) + " has no vision board";
    return false;
  }
  return line->plug(error);
}

RobotSnapshot Emulator::snapshot(std::size_t i) const {
  std::lock_guard lock(impl_->mutex);
  const Robot& r = *impl_->robots.at(i);
  RobotSnapshot s;
  s.time_s = impl_->stepped_s();
  s.pose = r.base.pose();
  s.state = r.base.state();
  s.base = r.base.stats();
  s.line = r.line.stats();
  s.decoder = r.decoder.stats();
  s.drained_bytes = r.drained_bytes;
  s.last_command_s = r.base.last_command_s();
  s.last_timeout_stop_s = r.base.last_timeout_stop_s();
  s.plugged = r.line.plugged();
  s.path = r.line.plugged() ? r.line.path() : std::string();
  if (r.board) {
    s.vision_plugged = r.vision_line->plugged();
    s.vision_path = s.vision_plugged ? r.vision_line->path() : std::string();
    s.frames = r.board->frames();
    s.vision_line = r.vision_line->stats();
  }
  return s;
}

double Emulator::time_s() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stepped_s();
}

}  // namespace cohort::hw::emulator
