#include "cohort/hw/emulator/nomad_base.hpp"

#include "cohort/hw/nomad/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::hw::emulator {

using nomad::Code;
using nomad::Packet;
using nomad::PayloadWriter;
using nomad::Request;

namespace {

constexpr double kTwoPi = 2.0 * runtime::kPi;
constexpr int kNoEcho_in = 255;
constexpr double kBumperReach_m = 0.01;  // contact: a surface within this of the body

double approach(double from, double to, double step) {
  if (from < to) return std::min(to, from + step);
  return std::max(to, from - step);
}

// A 16-bit counter as the State carries it: wrapped into +-32767.
std::int32_t wrap16(double v) {
  double w = std::fmod(std::round(v) + 32767.0, 65535.0);
  if (w < 0.0) w += 65535.0;
  return static_cast<std::int32_t>(w) - 32767;
}

// An angle in 1/10 degree, into 0..3599.
std::int32_t wrap3600(double tenth_deg) {
  long v = std::lround(tenth_deg) % 3600;
  if (v < 0) v += 3600;
  return static_cast<std::int32_t>(v);
}

// The shortest turn from `from` to `to`, 1/10 degree, in [-1800, 1800).
double shortest_turn(double from, double to) {
  double d = std::fmod(to - from + 1800.0, 3600.0);
  if (d < 0.0) d += 3600.0;
  return d - 1800.0;
}

}  // namespace

NomadBase::NomadBase(const NomadBaseConfig& config) : config_(config), pose_(config.start) {
  turret_rad_ = pose_.heading_rad;
  const double rotation = config.rotation_tenth_deg_s2;
  axes_[0].accel = config.translation_tenth_in_s2;
  axes_[1].accel = rotation;
  axes_[2].accel = rotation;
  axes_[0].max_speed = axes_[0].speed = config.max_translation_tenth_in_s;
  axes_[1].max_speed = axes_[1].speed = config.max_steer_tenth_deg_s;
  axes_[2].max_speed = axes_[2].speed = config.max_turret_tenth_deg_s;
  sonar_in_.fill(kNoEcho_in);
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint8_t>(i);
}

void NomadBase::Axis::step(double dt) {
  const double a = accel * dt;
  switch (mode) {
    case Mode::velocity: velocity = approach(velocity, std::clamp(target, -max_speed, max_speed), a); break;
    case Mode::position: {
      // As fast as the speed limit allows while it can still stop at the target.
      const double left = std::abs(target);
      const double wanted = std::min(speed, std::sqrt(2.0 * accel * left));
      velocity = approach(velocity, target < 0.0 ? -wanted : wanted, a);
      break;
    }
    case Mode::hold: velocity = approach(velocity, 0.0, a); break;
    case Mode::limp: velocity = approach(velocity, 0.0, a / 4.0); break;  // coasting
  }
}

bool NomadBase::axes_still(const Request& ws) const {
  for (std::size_t i = 0; i < 3; ++i)
    if (ws.values[i] != 0 && !axes_[i].still()) return false;
  return true;
}

void NomadBase::answer(std::uint8_t type, Packet* reply) const {
  reply->type = type;
  PayloadWriter w(*reply);
  nomad::encode_state(state(), w);
}

void NomadBase::nak(std::uint8_t type, Packet* reply) {
  ++stats_.naks;
  reply->type = static_cast<std::uint8_t>(Code::nak);
  PayloadWriter w(*reply);
  w.u8(type);
}

void NomadBase::refuse(std::uint8_t type, Packet* reply) {
  ++stats_.requests;
  nak(type, reply);
}

// Carries the request out; false when the base refuses it.
bool NomadBase::apply(const Request& r, double time_s) {
  const auto& v = r.values;
  auto positive_within = [](std::int32_t x, std::int32_t max) { return x > 0 && x <= max; };
  switch (r.code) {
    case Code::gs:
    case Code::get_sn:
    case Code::get_rc:
    case Code::get_rv:
    case Code::get_ra:
    case Code::get_cp:
    case Code::get_bp:
      return true;
    case Code::ct:
      return r.byte_count == 0;  // the N150's mask is fixed
    case Code::get_ir:
    case Code::conf_ir:
    case Code::get_ls:
    case Code::conf_ls:
    case Code::setup_ls:
    case Code::conf_sg:
    case Code::get_sg:
    case Code::tk:
    case Code::special:
    case Code::nak:
      return false;  // hardware an N150 has not
    case Code::ac:
      if (!positive_within(v[0], config_.max_translation_tenth_in_s2) ||
          !positive_within(v[1], config_.max_rotation_tenth_deg_s2) ||
          !positive_within(v[2], config_.max_rotation_tenth_deg_s2))
        return false;
      for (std::size_t i = 0; i < 3; ++i) axes_[i].accel = v[i];
      return true;
    case Code::sp:
      for (std::size_t i = 0; i < 3; ++i)
        if (!positive_within(v[i], static_cast<std::int32_t>(axes_[i].max_speed))) return false;
      for (std::size_t i = 0; i < 3; ++i) axes_[i].speed = v[i];
      return true;
    case Code::vm:
      for (std::size_t i = 0; i < 3; ++i) {
        axes_[i].mode = Mode::velocity;
        axes_[i].target = v[i];
      }
      return true;
    case Code::pr:
    case Code::pa:
      for (std::size_t i = 0; i < 3; ++i) {
        axes_[i].mode = Mode::position;
        axes_[i].target = v[i];
      }
      if (r.code == Code::pa) {  // steering and turret to absolute angles
        axes_[1].target = shortest_turn(odo_steer_, v[1]);
        axes_[2].target = shortest_turn(odo_turret_, v[2]);
      }
      return true;
    case Code::mv:
      for (std::size_t i = 0; i < 3; ++i) {
        switch (r.modes[i]) {
          case nomad::MoveMode::ignore: break;
          case nomad::MoveMode::velocity: axes_[i].mode = Mode::velocity; axes_[i].target = v[i]; break;
          case nomad::MoveMode::relative: axes_[i].mode = Mode::position; axes_[i].target = v[i]; break;
          case nomad::MoveMode::limp: axes_[i].mode = Mode::limp; break;
        }
      }
      return true;
    case Code::st:
      for (auto& a : axes_) a.mode = Mode::hold;
      return true;
    case Code::lp:
      for (auto& a : axes_) a.mode = Mode::limp;
      return true;
    case Code::dp:
      odo_x_ = v[0];
      odo_y_ = v[1];
      return true;
    case Code::da:
      odo_steer_ = v[0];
      odo_turret_ = v[1];
      return true;
    case Code::zr:
      odo_x_ = odo_y_ = odo_steer_ = odo_turret_ = 0.0;
      return true;
    case Code::conf_sn:
      if (v[0] <= 0) return false;
      sonar_period_s_ = 0.004 * v[0];
      order_size_ = r.byte_count;
      for (std::size_t i = 0; i < r.byte_count; ++i) order_[i] = r.bytes[i];
      next_in_order_ = 0;
      next_fire_s_ = time_s;
      return true;
    case Code::conf_cp:
      if (v[0] > 2) return false;
      compass_on_ = v[0] != 0;
      return true;
    case Code::conf_tm:
      command_timeout_s_ = v[0];
      return true;
    case Code::conf_ser:
      if (v[0] != 0 || (v[1] != 4800 && v[1] != 9600 && v[1] != 19200 && v[1] != 38400)) return false;
      baud_ = v[1];
      return true;
    case Code::ws:
      return true;
  }
  return false;
}

bool NomadBase::handle(const Request& request, double time_s, Packet* reply) {
  ++stats_.requests;
  last_command_s_ = time_s;
  waiting_.reset();  // a new command ends a wait
  const auto type = static_cast<std::uint8_t>(request.code);
  if (!apply(request, time_s)) {
    nak(type, reply);
    return true;
  }
  if (request.code == Code::ws && request.values[3] > 0 && !axes_still(request)) {
    waiting_ = request;
    waiting_until_s_ = time_s + request.values[3];
    return false;
  }
  answer(type, reply);
  return true;
}

void NomadBase::fire_sonars(double time_s, const SceneView& view) {
  if (order_size_ == 0) return;
  const double max_range_m = nomad::inches_to_m(kNoEcho_in);
  for (int fired = 0; fired < 16 && next_fire_s_ <= time_s; ++fired) {
    const std::uint8_t sonar = order_[next_in_order_];
    next_in_order_ = (next_in_order_ + 1) % order_size_;
    next_fire_s_ += sonar_period_s_;
    const double axis = turret_rad_ + kTwoPi * sonar / static_cast<double>(nomad::kSonarCount);
    const runtime::Vec2 origin = pose_.position_m + config_.sonar_ring_radius_m * runtime::unit_vector(axis);
    double nearest = std::numeric_limits<double>::infinity();
    const int rays = std::max(1, config_.sonar_rays);
    for (int k = 0; k < rays; ++k) {
      const double f = rays == 1 ? 0.0 : -1.0 + 2.0 * k / (rays - 1);
      nearest = std::min(nearest, ray_distance(view, origin, axis + f * config_.sonar_half_cone_rad, max_range_m));
    }
    int inches = kNoEcho_in;
    if (std::isfinite(nearest)) inches = std::clamp(static_cast<int>(std::lround(nearest / nomad::kMetresPerInch)),
                                                    config_.sonar_min_in, kNoEcho_in);
    sonar_in_[sonar] = static_cast<std::uint8_t>(inches);
  }
  if (next_fire_s_ < time_s) next_fire_s_ = time_s;  // fell behind: fire on from now
}

void NomadBase::close_bumpers(const SceneView& view) {
  bumpers_.fill(0);
  for (int j = 0; j < 8; ++j) {
    // The chassis does not turn: its bumpers keep the directions they had at power-up.
    const double direction = config_.start.heading_rad + kTwoPi * j / 8.0;
    const double d = ray_distance(view, pose_.position_m, direction, config_.radius_m + kBumperReach_m);
    if (std::isfinite(d)) bumpers_[0] = static_cast<std::uint8_t>(bumpers_[0] | (1u << j));
  }
}

bool NomadBase::step(double time_s, const SceneView& view, Packet* reply) {
  const double dt = time_s - time_s_;
  if (dt <= 0.0) return false;
  time_s_ = time_s;
  // conf_tm: no command in time, and the base stops by itself.
  const bool moving = std::any_of(axes_.begin(), axes_.end(),
                                  [](const Axis& a) { return a.mode == Mode::velocity || a.mode == Mode::position; });
  if (moving && command_timeout_s_ > 0 && last_command_s_ >= 0.0 && time_s - last_command_s_ > command_timeout_s_) {
    for (auto& a : axes_)
      if (a.mode != Mode::limp) a.mode = Mode::hold;
    ++stats_.timeout_stops;
    last_timeout_stop_s_ = time_s;
  }

  std::array<double, 3> moved{};
  for (std::size_t i = 0; i < 3; ++i) {
    Axis& a = axes_[i];
    a.step(dt);
    moved[i] = a.velocity * dt;
    if (a.mode == Mode::position) {
      // Never past the target: arrive and hold there.
      if (std::abs(moved[i]) >= std::abs(a.target)) {
        moved[i] = a.target;
        a.target = 0.0;
        a.velocity = 0.0;
        a.mode = Mode::hold;
      } else {
        a.target -= moved[i];
      }
    }
  }
  const double old_steer_rad = runtime::deg_to_rad(odo_steer_ / 10.0);
  const double turn_rad = runtime::deg_to_rad(moved[1] / 10.0);
  const double heading_mid = pose_.heading_rad + turn_rad / 2.0;
  const runtime::Vec2 next = pose_.position_m +
                             moved[0] * nomad::kMetresPerTenthInch * runtime::unit_vector(heading_mid);
  if (moved[0] != 0.0 && overlaps(view, next, config_.radius_m) && !overlaps(view, pose_.position_m, config_.radius_m)) {
    // A wall or an obstacle in the way: the wheels turn, the base does not move.
    axes_[0].velocity = 0.0;
    ++stats_.blocked_steps;
  } else {
    pose_.position_m = next;
    const double steer_mid = old_steer_rad + turn_rad / 2.0;
    odo_x_ += moved[0] * std::cos(steer_mid);
    odo_y_ += moved[0] * std::sin(steer_mid);
  }
  pose_.heading_rad = runtime::wrap_angle(pose_.heading_rad + turn_rad);
  odo_steer_ += moved[1];
  turret_rad_ = runtime::wrap_angle(turret_rad_ + runtime::deg_to_rad(moved[2] / 10.0));
  odo_turret_ += moved[2];

  fire_sonars(time_s, view);
  close_bumpers(view);
  if (waiting_ && (axes_still(*waiting_) || time_s >= waiting_until_s_)) {
    answer(static_cast<std::uint8_t>(Code::ws), reply);
    waiting_.reset();
    return true;
  }
  return false;
}

nomad::State NomadBase::state() const {
  nomad::State s;
  s.sonar_in = sonar_in_;
  s.bumpers = bumpers_;
  s.x_tenth_in = wrap16(odo_x_);
  s.y_tenth_in = wrap16(odo_y_);
  s.steer_tenth_deg = wrap3600(odo_steer_);
  s.turret_tenth_deg = wrap3600(odo_turret_);
  s.translation_tenth_in_s = static_cast<std::int32_t>(std::lround(axes_[0].velocity));
  s.steer_tenth_deg_s = static_cast<std::int32_t>(std::lround(axes_[1].velocity));
  s.turret_tenth_deg_s = static_cast<std::int32_t>(std::lround(axes_[2].velocity));
  s.compass_tenth_deg = compass_on_ ? nomad::rad_to_tenth_deg_0_3599(pose_.heading_rad) : 0;
  std::uint8_t motors = 0;
  if (axes_[0].mode != Mode::limp) motors |= nomad::kMotorTranslation;
  if (axes_[1].mode != Mode::limp) motors |= nomad::kMotorSteering;
  if (axes_[2].mode != Mode::limp) motors |= nomad::kMotorTurret;
  s.motor_status = motors;
  s.clock_ms = static_cast<std::uint32_t>(std::llround(time_s_ * 1000.0));
  s.voltage_tenth_v = config_.voltage_tenth_v;
  return s;
}

}  // namespace cohort::hw::emulator
