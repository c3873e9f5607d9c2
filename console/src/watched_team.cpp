#include "watched_team.hpp"

#include "cohort/console/progress_kind.hpp"
#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/lcmt_operator_action.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_run_info.hpp"
#include "cohort/lcmt_sim_state.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/run_info.hpp"
#include "cohort/mlab/run/status_reports.hpp"
#include "cohort/odl/scene.hpp"
#include "cohort/render/robot_palette.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"
#include "cohort/support/diagnostic.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>

namespace cohort::console {
namespace {

using Clock = std::chrono::steady_clock;

// The static world of a plan's overlay, for a watch that has no run description yet.
render::WorldState world_of_plan(const mlab::Plan& plan) {
  odl::SceneOptions drawn;
  drawn.solid_boundaries = false;
  odl::OverlayScene scene;
  std::string why;
  if (!odl::build_overlay_scene(plan.overlay, drawn, &scene, &why)) scene = {};
  return render::world_of(std::move(scene));
}

}  // namespace

WatchedTeam::WatchedTeam(::lcm::LCM& bus, std::optional<mlab::Plan> plan, double lost_after_s)
    : plan_(std::move(plan)), lost_after_s_(lost_after_s), presence_(bus, *this) {
  if (plan_) base_ = scene_of(*plan_, world_of_plan(*plan_));
  base_.source = "watch";
  base_.robots.clear();
  rebuild_scene();
  bus.subscribe(std::string(lcmtypes::kRunInfoChannel), &WatchedTeam::on_run_info, this);
  bus.subscribe(std::string(lcmtypes::kSimStateChannel), &WatchedTeam::on_sim_state, this);
  bus.subscribe(std::string(lcmtypes::kMissionProgressChannel), &WatchedTeam::on_progress, this);
  bus.subscribe(std::string(lcmtypes::kOperatorChannel), &WatchedTeam::on_operated, this);
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)), &WatchedTeam::on_status,
                this);
}

bool WatchedTeam::take_scene_change(bool* fresh_run) {
  const bool changed = scene_changed_;
  *fresh_run = fresh_run_;
  scene_changed_ = false;
  fresh_run_ = false;
  return changed;
}

// The run's scene, with every robot named by it or heard of, coloured by their order.
void WatchedTeam::rebuild_scene() {
  scene_ = base_;
  std::map<std::int32_t, std::string> names = named_;
  for (const auto& [id, r] : robots_) names.try_emplace(id, r.name.empty() ? "robot " + std::to_string(id) : r.name);
  for (const auto& [id, name] : names) {
    SceneRobot r;
    r.id = id;
    r.name = name;
    r.colour = render::robot_colour(scene_.robots.size());
    if (const auto radius = radii_.find(id); radius != radii_.end()) r.radius_m = radius->second;
    scene_.robots.push_back(std::move(r));
  }
  scene_changed_ = true;
}

WatchedTeam::Robot& WatchedTeam::heard(std::int32_t id) {
  auto [it, fresh] = robots_.try_emplace(id);
  Robot& r = it->second;
  r.last_heard = Clock::now();
  if (fresh) {
    r.view.id = id;
    r.report.id = id;
    if (!named_.count(id)) rebuild_scene();
  }
  return r;
}

void WatchedTeam::on_birth(const lcmt_robot_birth& m) {
  Robot& r = heard(m.robot_id);
  r.dead = false;
  if (r.name != m.name && !named_.count(m.robot_id)) {
    r.name = m.name;
    rebuild_scene();
  }
}

void WatchedTeam::on_heartbeat(const lcmt_robot_heartbeat& m) { heard(m.robot_id); }

void WatchedTeam::on_death(const lcmt_robot_death& m) { heard(m.robot_id).dead = true; }

void WatchedTeam::on_run_info(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_run_info info;
  if (info.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return void(++malformed_);
  // The plan, for the steps and units: the one given, else the script the run names.
  std::optional<mlab::Plan> plan = plan_;
  if (!plan && !info.script_path.empty()) {
    support::Diagnostics diags;
    mlab::Plan loaded;
    if (mlab::load_plan(info.script_path, &loaded, diags)) plan = std::move(loaded);
  }
  mlab::RunInfoWorld run = mlab::world_of_run_info(info, "");
  if (plan) {
    base_ = scene_of(*plan, run.world);
    base_.robots.clear();
  } else {
    base_ = {};
    base_.world = run.world;
  }
  base_.source = "watch";
  base_.pacing = false;
  base_.mission_name = info.mission_name;
  base_.script_path = info.script_path;
  if (run.overlay_read) base_.overlay = std::move(run.overlay);
  named_.clear();
  radii_.clear();
  for (std::size_t i = 0; i < info.robot_ids.size() && i < info.robot_names.size(); ++i)
    named_[info.robot_ids[i]] = info.robot_names[i];
  for (std::size_t i = 0; i < info.robot_ids.size() && i < info.robot_radii_m.size(); ++i)
    radii_[info.robot_ids[i]] = info.robot_radii_m[i];
  robots_.clear();
  has_sim_state_ = false;
  current_step_ = -1;
  steps_done_ = 0;
  status_ = "running";
  time_s_ = 0.0;
  fresh_run_ = true;
  rebuild_scene();
}

void WatchedTeam::on_sim_state(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_sim_state s;
  if (s.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || !runtime::lcm::refusal(s).empty())
    return void(++malformed_);
  if (!has_sim_state_ && !base_.pacing) {
    base_.pacing = true;  // mlab's simulator: pause, step and resume can go to the run
    rebuild_scene();
  }
  has_sim_state_ = true;
  time_s_ = s.sim_time_s;
  for (const auto& m : s.robots) {
    if (m.robot_id < 0) continue;
    Robot& r = heard(m.robot_id);
    const auto pose = runtime::lcm::from_message(m.pose);
    r.view.position_m = pose.position_m;
    r.view.heading_rad = pose.heading_rad;
    r.dead = !m.alive;
    r.placed = true;
  }
}

void WatchedTeam::on_status(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_status m;
  if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || !runtime::lcm::refusal(m).empty())
    return void(++malformed_);
  Robot& r = heard(m.robot_id);
  r.report = mlab::report_of(m, m.robot_id);
  if (m.loop.cycles <= 0 || has_sim_state_) return;  // no position yet, or the simulator's is better
  const auto pose = runtime::lcm::from_message(m.pose);
  r.view.position_m = pose.position_m;
  r.view.heading_rad = pose.heading_rad;
  r.placed = true;
  time_s_ = std::max(time_s_, m.perception_time_s);
}

void WatchedTeam::on_progress(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_mission_progress p;
  if (p.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return void(++malformed_);
  const auto kind = progress_kind_of_message(p.event);
  if (!kind) return void(++malformed_);
  if (status_ == "waiting") status_ = "running";
  switch (*kind) {
    case mlab::ProgressKind::step_started: {
      current_step_ = p.step_index;
      // Without a plan the steps are learnt as they start.
      if (p.step_index >= 0 && static_cast<std::size_t>(p.step_index) >= base_.steps.size() && !plan_) {
        base_.steps.resize(static_cast<std::size_t>(p.step_index) + 1);
        base_.steps[static_cast<std::size_t>(p.step_index)] = {p.step_label, p.text};
        rebuild_scene();
      }
      break;
    }
    case mlab::ProgressKind::step_done: ++steps_done_; break;
    case mlab::ProgressKind::mission_completed:
      status_ = "completed";
      current_step_ = -1;
      break;
    case mlab::ProgressKind::mission_failed:
      status_ = "failed";
      current_step_ = -1;
      break;
    default: break;
  }
  events_.push_back({std::string(progress_kind_name(*kind)), p.mission_time_s, p.step_index, p.text});
}

void WatchedTeam::on_operated(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_operator_action m;
  if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return void(++malformed_);
  mlab::OperatorEvent e = mlab::operator_event_of(m);
  events_.push_back({e.accepted ? "operator" : "refused", e.time_s, -1, mlab::operator_line(e)});
  operated_.push_back(std::move(e));
}

std::vector<mlab::OperatorEvent> WatchedTeam::take_operated() {
  std::vector<mlab::OperatorEvent> out = std::move(operated_);
  operated_.clear();
  return out;
}

mlab::TeamView WatchedTeam::view() const {
  mlab::TeamView v;
  v.time_s = time_s_;
  for (const auto& [id, r] : robots_)
    if (r.placed) v.robots.push_back(r.view);
  return v;
}

void WatchedTeam::moment(ConsoleFrame* frame, std::vector<mlab::RobotReport>* reports) {
  const auto now = Clock::now();
  frame->time_s = time_s_;
  frame->current_step = current_step_;
  frame->steps_done = steps_done_;
  frame->status = status_;
  frame->robots.clear();
  reports->clear();
  for (auto& [id, r] : robots_) {
    const double silent_s = std::chrono::duration<double>(now - r.last_heard).count();
    r.view.alive = !r.dead && silent_s <= lost_after_s_;
    if (r.placed) frame->robots.push_back(r.view);
    reports->push_back(r.report);
  }
  for (auto& e : events_) frame->events.push_back(std::move(e));
  events_.clear();
}

}  // namespace cohort::console
