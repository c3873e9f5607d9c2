#include "cohort/body/scripted_body.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::body {

using runtime::Pose2;
using runtime::Vec2;

ScriptedBody::ScriptedBody(const ScriptedBodyConfig& config)
    : config_(config), pose_(config.script.empty() ? config.start : config.script.front().pose) {}

void ScriptedBody::integrate_to(double time_s) {
  if (!config_.script.empty()) return;  // the script alone moves it
  const double dt = time_s - time_s_;
  if (dt <= 0.0) return;
  time_s_ = time_s;
  if (!moving_) return;
  if (command_.mode == runtime::CommandMode::velocity) {
    pose_.position_m += command_.velocity_mps * dt;
    if (command_.velocity_mps.norm() > 1e-9) pose_.heading_rad = runtime::direction_of(command_.velocity_mps);
    speed_mps_ = command_.velocity_mps.norm();
    return;
  }
  // A bicycle: the heading turns at v tan(steer) / wheelbase.
  speed_mps_ = std::max(0.0, command_.speed_mps);
  const double turn_rate = speed_mps_ * std::tan(command_.steer_rad) / config_.wheelbase_m;
  const double mid_heading = pose_.heading_rad + 0.5 * turn_rate * dt;
  pose_.position_m += runtime::unit_vector(mid_heading) * (speed_mps_ * dt);
  pose_.heading_rad = runtime::wrap_angle(pose_.heading_rad + turn_rate * dt);
}

Pose2 ScriptedBody::pose_at(double time_s) {
  const auto& s = config_.script;
  if (s.empty()) {
    integrate_to(time_s);
    return pose_;
  }
  if (time_s <= s.front().time_s) return s.front().pose;
  if (time_s >= s.back().time_s) return s.back().pose;
  const auto next = std::upper_bound(s.begin(), s.end(), time_s,
                                     [](double t, const ScriptWaypoint& w) { return t < w.time_s; });
  const ScriptWaypoint& a = *(next - 1);
  const ScriptWaypoint& b = *next;
  const double f = (time_s - a.time_s) / (b.time_s - a.time_s);
  Pose2 p;
  p.position_m = a.pose.position_m + f * (b.pose.position_m - a.pose.position_m);
  p.heading_rad = runtime::wrap_angle(a.pose.heading_rad + f * runtime::wrap_angle(b.pose.heading_rad - a.pose.heading_rad));
  return p;
}

bool ScriptedBody::sense(double time_s, runtime::Perception& out) {
  const Pose2 before = pose_;
  const double before_s = time_s_;
  out.pose = pose_at(time_s);
  if (!config_.script.empty()) {
    speed_mps_ = time_s > before_s ? (out.pose.position_m - before.position_m).norm() / (time_s - before_s) : 0.0;
    pose_ = out.pose;
    time_s_ = std::max(time_s_, time_s);
  }
  out.speed_mps = speed_mps_;
  return true;
}

void ScriptedBody::act(double time_s, const runtime::Command& command) {
  integrate_to(time_s);
  command_ = command;
  moving_ = true;
  ++commands_;
}

void ScriptedBody::safe_stop(double time_s) {
  integrate_to(time_s);
  moving_ = false;
  speed_mps_ = 0.0;
  ++safe_stops_;
}

}  // namespace cohort::body
