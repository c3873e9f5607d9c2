#include "cohort/hw/nomad/nomad_body.hpp"

#include "cohort/hw/nomad/units.hpp"
#include "cohort/hw/serial_port_stream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace cohort::hw::nomad {

using runtime::Vec2;

namespace {

constexpr std::uint8_t kNoEcho_in = 255;
constexpr double kCounterSpan = 65535.0;  // the s16 counters' values, -32767..32767

// The step from `from` to `to` of a counter that wraps into +-32767.
double counter_step(std::int32_t from, std::int32_t to) {
  double d = static_cast<double>(to) - from;
  if (d > kCounterSpan / 2) d -= kCounterSpan;
  if (d < -kCounterSpan / 2) d += kCounterSpan;
  return d;
}

void add(ClientStats& sum, const ClientStats& c) {
  sum.commands += c.commands;
  sum.states += c.states;
  sum.naks += c.naks;
  sum.timeouts += c.timeouts;
  sum.dropped += c.dropped;
  sum.wrong_type += c.wrong_type;
  sum.bad_state += c.bad_state;
  sum.drained_bytes += c.drained_bytes;
}

void add(DecoderStats& sum, const DecoderStats& d) {
  sum.packets += d.packets;
  sum.bad_start += d.bad_start;
  sum.bad_length += d.bad_length;
  sum.bad_checksum += d.bad_checksum;
  sum.bad_end += d.bad_end;
}

}  // namespace

NomadBody::NomadBody(const NomadBodyConfig& config) : config_(config) {}

NomadBody::~NomadBody() { close_line(); }

std::unique_ptr<NomadBody> NomadBody::connect(const NomadBodyConfig& config, std::string* error) {
  std::unique_ptr<NomadBody> body(new NomadBody(config));
  if (!body->open_line(error)) return nullptr;
  if (!body->set_up(error)) return nullptr;
  if (config.has_vision) {
    body->vision_ = cognachrome::VisionBoard::open(config.vision, error);
    if (!body->vision_) return nullptr;
  }
  return body;
}

bool NomadBody::open_line(std::string* error) {
  last_open_try_ = Clock::now();
  auto line = SerialPortStream::open(config_.device, config_.baud, error);
  if (!line) return false;
  line_ = std::move(line);
  client_ = std::make_unique<Client>(*line_, config_.client);
  return true;
}

void NomadBody::close_line() {
  if (client_) {
    add(stats_.client, client_->stats());
    add(stats_.decoder, client_->decoder_stats());
  }
  client_.reset();
  line_.reset();
}

// The base's set-up: its command timeout, accelerations and sonars, then a State.
bool NomadBody::set_up(std::string* error) {
  std::array<std::uint8_t, kSonarCount> order{};
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint8_t>(i);
  const Request steps[] = {
      conf_tm(config_.command_timeout_s),
      ac(config_.translation_accel_tenth_in_s2, config_.rotation_accel_tenth_deg_s2,
         config_.rotation_accel_tenth_deg_s2),
      conf_sn(config_.sonar_rate_4ms, order),
      simple(Code::gs),
  };
  for (const Request& r : steps) {
    State s;
    const Reply reply = client_->send(r, &s);
    if (reply != Reply::state) {
      if (error)
        *error = config_.device + ": the base did not take " + std::string(name(r.code)) + " (" + to_string(reply) + ")";
      ++stats_.failed_commands;
      if (reply == Reply::closed) close_line();
      return false;
    }
    take(s);
  }
  ++stats_.connects;
  set_fault("");
  return true;
}

void NomadBody::set_fault(std::string why) {
  std::lock_guard lock(fault_mutex_);
  fault_ = std::move(why);
}

bool NomadBody::faulted(std::string* why) const {
  std::lock_guard lock(fault_mutex_);
  if (fault_.empty()) return false;
  if (why) *why = fault_;
  return true;
}

// A good State: the odometry followed across its wrap, the world frame fixed at the first.
void NomadBody::take(const State& s) {
  if (!have_state_) {
    x_tenth_in_ = s.x_tenth_in;
    y_tenth_in_ = s.y_tenth_in;
  } else {
    x_tenth_in_ += counter_step(raw_x_, s.x_tenth_in);
    y_tenth_in_ += counter_step(raw_y_, s.y_tenth_in);
  }
  raw_x_ = s.x_tenth_in;
  raw_y_ = s.y_tenth_in;
  state_ = s;
  have_state_ = true;
  last_state_at_ = Clock::now();
  ++stats_.states;
  if (!framed_) {
    framed_ = true;
    if (config_.has_start_pose) {
      const double odo_heading = tenth_deg_to_rad(s.steer_tenth_deg);
      const double heading = config_.start_heading_from_compass ? tenth_deg_to_rad(s.compass_tenth_deg)
                                                                : config_.start_pose.heading_rad;
      frame_rad_ = runtime::wrap_angle(heading - odo_heading);
      const Vec2 odo(x_tenth_in_ * kMetresPerTenthInch, y_tenth_in_ * kMetresPerTenthInch);
      frame_offset_m_ = config_.start_pose.position_m - runtime::rotate(odo, frame_rad_);
    }
  }
}

// One command; its State taken, or the failure counted (and a gone line closed).
bool NomadBody::exchange(const Request& request) {
  if (!client_) return false;
  State s;
  const Reply reply = client_->send(request, &s);
  if (reply == Reply::state) {
    take(s);
    set_fault("");
    return true;
  }
  ++stats_.failed_commands;
  char why[160];
  if (reply == Reply::closed) {
    close_line();
    ++stats_.lost_lines;
    std::snprintf(why, sizeof why, "nomad150 on %s: the line is gone", config_.device.c_str());
    set_fault(why);
    return false;
  }
  const double silent_s = std::chrono::duration<double>(Clock::now() - last_state_at_).count();
  if (silent_s > config_.fault_after_s) {
    std::snprintf(why, sizeof why, "nomad150 on %s: no good reply for %.1f s (last: %s)", config_.device.c_str(),
                  silent_s, to_string(reply));
    set_fault(why);
  }
  return false;
}

void NomadBody::fill(runtime::Perception& out) const {
  const State& s = state_;
  const Vec2 odo(x_tenth_in_ * kMetresPerTenthInch, y_tenth_in_ * kMetresPerTenthInch);
  out.pose.position_m = runtime::rotate(odo, frame_rad_) + frame_offset_m_;
  out.pose.heading_rad = runtime::wrap_angle(tenth_deg_to_rad(s.steer_tenth_deg) + frame_rad_);
  out.speed_mps = tenth_in_to_m(s.translation_tenth_in_s);
  out.steer_rad = 0.0;  // synchro-drive: no front wheel angle
  // Each echo where it came from: along the sonar's axis, from the turret's rim.
  const double turret = tenth_deg_to_rad(s.turret_tenth_deg) + frame_rad_;
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    if (s.sonar_in[i] >= kNoEcho_in) continue;
    const double axis = turret + 2.0 * runtime::kPi * static_cast<double>(i) / kSonarCount;
    const double range_m = config_.sonar_ring_radius_m + inches_to_m(s.sonar_in[i]);
    out.obstacles.push_back({range_m * runtime::unit_vector(axis), 0.0});
  }
  // A pressed bumper: something at the body's edge, where the bumper faces. The
  // chassis does not turn: bumper j faces j * 45 degrees from the odometry's x axis.
  for (std::size_t j = 0; j < 8; ++j)
    if (s.bumper(j))
      out.obstacles.push_back(
          {config_.body_radius_m * runtime::unit_vector(frame_rad_ + 2.0 * runtime::kPi * static_cast<double>(j) / 8.0), 0.0});
}

bool NomadBody::sense(double, runtime::Perception& out) {
  if (!client_) {
    // The line is gone: try it again now and then.
    if (Clock::now() - last_open_try_ < std::chrono::duration<double>(config_.reconnect_period_s)) return false;
    std::string why;
    if (!open_line(&why) || !set_up(&why)) {
      if (client_) close_line();
      set_fault("nomad150 on " + config_.device + ": " + why);
      return false;
    }
  }
  if (!exchange(simple(Code::gs))) {
    if (faulted(nullptr) || !have_state_) return false;
    ++stats_.stale_senses;  // not yet a fault: the last State stands in
  }
  fill(out);
  if (vision_) {
    vision_->poll();
    double age_s = 0.0;
    if (const cognachrome::Frame* frame = vision_->latest(&age_s)) {
      const double camera = tenth_deg_to_rad(state_.turret_tenth_deg) + frame_rad_;
      cognachrome::add_blobs(*frame, config_.calibration, camera, age_s, out);
    }
  }
  return true;
}

void NomadBody::act(double, const runtime::Command& command) {
  if (!client_ || !have_state_) return;
  const double heading = tenth_deg_to_rad(state_.steer_tenth_deg) + frame_rad_;
  double error = 0.0, speed = 0.0;
  if (command.mode == runtime::CommandMode::velocity) {
    if (runtime::is_finite(command.velocity_mps)) speed = command.velocity_mps.norm();
    if (speed > 1e-3) error = runtime::wrap_angle(runtime::direction_of(command.velocity_mps) - heading);
  } else if (std::isfinite(command.steer_rad) && std::isfinite(command.speed_mps)) {
    error = runtime::wrap_angle(command.steer_rad);
    speed = std::max(0.0, command.speed_mps);
  }
  const double turn = std::clamp(config_.turn_gain_per_s * error, -config_.max_turn_rate_rad_s, config_.max_turn_rate_rad_s);
  const double translation = std::clamp(speed * std::max(0.0, std::cos(error)), 0.0, config_.max_speed_mps);
  // The turret follows the steering, and makes up what it lags.
  const double lag = runtime::wrap_angle(tenth_deg_to_rad(state_.steer_tenth_deg - state_.turret_tenth_deg));
  const double turret = std::clamp(turn + config_.turn_gain_per_s * lag, -config_.max_turn_rate_rad_s,
                                   config_.max_turn_rate_rad_s);
  exchange(vm(m_to_tenth_in(translation), rad_to_tenth_deg(turn), rad_to_tenth_deg(turret)));
}

void NomadBody::safe_stop(double) {
  if (client_) exchange(simple(Code::st));
}

NomadBodyStats NomadBody::stats() const {
  NomadBodyStats s = stats_;
  if (client_) {
    add(s.client, client_->stats());
    add(s.decoder, client_->decoder_stats());
  }
  return s;
}

}  // namespace cohort::hw::nomad
