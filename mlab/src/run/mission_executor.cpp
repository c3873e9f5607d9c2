#include "cohort/mlab/run/mission_executor.hpp"

#include "cohort/runtime/formation/stations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace cohort::mlab {
namespace {

using mission::DoneRule;
using mission::MissionCommand;
using mission::PointUse;
using mission::semantics;
using runtime::FormationShape;
using runtime::Vec2;

bool places(MissionCommand c) { return semantics(c).point == PointUse::place; }

const RobotView* find_robot(const TeamView& view, std::int32_t id) {
  for (const auto& r : view.robots)
    if (r.id == id) return &r;
  return nullptr;
}

std::string format_time(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

}  // namespace

std::string describe_command(const Plan& plan, const PlanCommand& c, bool waits) {
  std::string out;
  if (c.unit) out += plan.units[*c.unit].name + " ";
  out += runtime::to_string(c.command);
  if (!c.point.empty()) out += " " + c.point;
  if (c.formation) out += " (" + std::string(runtime::to_string(*c.formation)) + ")";
  if (c.timeout_s > 0) out += " until " + format_time(c.timeout_s) + " s";
  if (waits) out += ", until continue";
  return out;
}

bool MissionExecutor::waits(const PlanCommand& c) const {
  if (!config_.operator_attached || !c.unit) return false;
  switch (semantics(c.command).done) {
    case DoneRule::operator_continue: return true;
    case DoneRule::arrival_or_timeout: return c.timeout_s <= 0;
    case DoneRule::at_once:
    case DoneRule::arrival:
    case DoneRule::end_of_mission: return false;
  }
  return false;
}

bool MissionExecutor::waits_for_operator() const {
  if (finished_ || current_ < 0) return false;
  const PlanStep& step = plan_.steps[static_cast<std::size_t>(current_)];
  for (std::size_t i = 0; i < step.commands.size(); ++i)
    if (waits(step.commands[i]) && !commands_[i].done && !commands_[i].continued) return true;
  return false;
}

bool MissionExecutor::operator_continue(std::string* why) {
  if (!waits_for_operator()) {
    if (why) {
      if (!config_.operator_attached) *why = "the run has no operator, so no step waits for one";
      else if (finished_ || current_ < 0) *why = "no step is under way";
      else
        *why = "step " + plan_.steps[static_cast<std::size_t>(current_)].label +
               " does not wait for the operator (OCCUPY without UNTIL and TELOP do)";
    }
    return false;
  }
  const PlanStep& step = plan_.steps[static_cast<std::size_t>(current_)];
  for (std::size_t i = 0; i < step.commands.size(); ++i)
    if (waits(step.commands[i])) commands_[i].continued = true;
  return true;
}

MissionExecutor::MissionExecutor(const Plan& plan, const ExecutorConfig& config)
    : plan_(plan), config_(config) {
  formation_of_robot_.assign(plan.robots.size(), FormationShape::none);
  lost_reported_.assign(plan.robots.size(), false);
  for (std::size_t u = 0; u < plan.units.size(); ++u) {
    const double move = kind_parameter(u, "move_to_goal_success_radius", config_.defaults.success_radius_m);
    arrival_.push_back({kind_parameter(u, "navigation_success_radius", move),
                        kind_parameter(u, "formation_spacing", config_.defaults.formation_spacing_m),
                        kind_parameter(u, "formation_slop", config_.defaults.formation_slop_m)});
  }
}

double MissionExecutor::kind_parameter(std::size_t unit, const char* key, double fallback) const {
  // The largest value any of the unit's robots is given (NEW-ROBOT), else the default.
  double value = -1.0;
  for (auto id : plan_.units[unit].members) {
    const auto& kind = plan_.kinds[plan_.robots[static_cast<std::size_t>(id)].kind];
    for (const auto& [k, v] : kind.parameters)
      if (k == key) value = std::max(value, v);
  }
  return value >= 0.0 ? value : fallback;
}


std::vector<MissionExecutor::StartPose> MissionExecutor::start_poses() const {
  std::vector<StartPose> out(plan_.robots.size());
  std::vector<bool> placed(plan_.units.size(), false);
  // The first goal each unit moves to away from `from`, for the heading it starts
  // with (democ's units OCCUPY their START area first and then drive off).
  auto first_goal = [&](std::size_t unit, const Vec2* from) -> const Vec2* {
    for (const auto& step : plan_.steps)
      for (const auto& c : step.commands)
        if (c.unit && !places(c.command) && !c.waypoints.empty()) {
          const auto& members = plan_.units[*c.unit].members;
          const auto& mine = plan_.units[unit].members;
          if (std::find(members.begin(), members.end(), mine.front()) == members.end()) continue;
          const Vec2& goal = c.waypoints.front();
          if (from == nullptr || (goal - *from).norm() > 1e-9) return &goal;
        }
    return nullptr;
  };
  for (const auto& step : plan_.steps)
    for (const auto& c : step.commands) {
      if (!places(c.command) || !c.unit || c.waypoints.empty()) continue;
      const auto& members = plan_.units[*c.unit].members;
      if (members.empty()) continue;
      const Vec2 centre = c.waypoints.front();
      const Vec2* goal = first_goal(*c.unit, &centre);
      const double heading = goal && (*goal - centre).norm() > 1e-9 ? runtime::direction_of(*goal - centre) : 0.0;
      const double half = 0.5 * static_cast<double>(members.size() - 1);
      for (std::size_t k = 0; k < members.size(); ++k) {
        auto& s = out[static_cast<std::size_t>(members[k])];
        if (s.has_start) continue;  // placed by an earlier START
        s.pose = {centre + c.start_spacing * (static_cast<double>(k) - half), heading};
        s.has_start = true;
      }
    }
  // Robots no START places: at their unit's first goal, side by side.
  for (std::size_t u = 0; u < plan_.units.size(); ++u) {
    const auto& members = plan_.units[u].members;
    if (members.empty() || out[static_cast<std::size_t>(members.front())].has_start) continue;
    const Vec2* goal = first_goal(u, nullptr);
    const Vec2 centre = goal ? *goal : Vec2::Zero();
    for (std::size_t k = 0; k < members.size(); ++k) {
      auto& s = out[static_cast<std::size_t>(members[k])];
      if (s.has_start || s.pose.position_m != Vec2::Zero()) continue;
      s.pose = {centre + Vec2(0, 2.0 * (static_cast<double>(k) - 0.5 * static_cast<double>(members.size() - 1))), 0.0};
    }
  }
  return out;
}

std::vector<std::int32_t> MissionExecutor::live_members(std::size_t unit, const TeamView& view) const {
  std::vector<std::int32_t> out;
  for (auto id : plan_.units[unit].members) {
    const RobotView* r = find_robot(view, id);
    if (r != nullptr && r->alive) out.push_back(id);
  }
  return out;
}

void MissionExecutor::send(const PlanCommand& c, std::size_t waypoint, const TeamView& view,
                           std::vector<RobotOrder>* orders) {
  if (!c.unit) return;
  const auto members = live_members(*c.unit, view);
  runtime::MissionStep step;
  step.step_index = current_;
  step.step_label.assign(plan_.steps[static_cast<std::size_t>(current_)].label);
  step.command = c.command;
  if (waypoint < c.waypoints.size()) {
    step.has_goal = true;
    step.goal_m = c.waypoints[waypoint];
  }
  // FORMATION holds until the next one names another; a command with a default
  // formation (SWEEPTO's sweep) takes it unless told.
  FormationShape formation = members.empty() ? FormationShape::none
                                             : formation_of_robot_[static_cast<std::size_t>(members.front())];
  if (c.formation) formation = *c.formation;
  else if (const auto fallback = runtime::parse_formation_shape(semantics(c.command).default_formation)) formation = *fallback;
  if (config_.formation && formation != FormationShape::none) formation = *config_.formation;
  step.formation = formation;
  step.reference = config_.reference;
  step.technique.assign(c.technique);
  step.speed_mps = c.speed_mps;
  step.timeout_s = c.timeout_s;
  for (auto id : members)
    if (step.unit_members.size() < runtime::kMaxUnitMembers) step.unit_members.push_back(id);
  for (auto id : members) {
    formation_of_robot_[static_cast<std::size_t>(id)] = formation;
    orders->push_back({id, plan_.units[*c.unit].name, step});
  }
}

bool MissionExecutor::reached(const PlanCommand& c, Vec2 goal, const TeamView& view, int* arrived,
                              int* members) const {
  const auto live = live_members(*c.unit, view);
  *members = static_cast<int>(live.size());
  *arrived = 0;
  if (live.empty()) return false;
  const Arrival& arrival = arrival_[*c.unit];
  const double radius = arrival.radius_m;
  Vec2 centre = Vec2::Zero();
  for (auto id : live) centre += find_robot(view, id)->position_m;
  centre /= static_cast<double>(live.size());
  // A robot has arrived within its station's distance from the centre, plus slop.
  const double spacing = arrival.spacing_m;
  const double slop = live.size() > 1 ? arrival.slop_m : 0.0;
  const FormationShape shape = formation_of_robot_[static_cast<std::size_t>(live.front())];
  for (std::size_t k = 0; k < live.size(); ++k) {
    double extent = 0.0;
    if (live.size() > 1 && shape != FormationShape::none)
      extent = runtime::station_offset(shape, live.size(), k, spacing).norm();
    else if (live.size() > 1)
      extent = spacing;
    if ((find_robot(view, live[k])->position_m - goal).norm() <= extent + radius + slop) ++*arrived;
  }
  return (centre - goal).norm() <= radius + slop;
}

void MissionExecutor::start_step(const TeamView& view, std::vector<RobotOrder>* orders,
                                 std::vector<ProgressEvent>* events) {
  const PlanStep& step = plan_.steps[static_cast<std::size_t>(current_)];
  step_started_s_ = view.time_s;
  commands_.assign(step.commands.size(), {});
  std::string text;
  int in_step = 0;
  for (std::size_t i = 0; i < step.commands.size(); ++i) {
    const auto& c = step.commands[i];
    if (!text.empty()) text += " AND ";
    text += describe_command(plan_, c, waits(c));
    if (c.unit) in_step += static_cast<int>(live_members(*c.unit, view).size());
    send(c, 0, view, orders);
  }
  events->push_back({ProgressKind::step_started, view.time_s, current_, step.label, 0, in_step, text});
}

void MissionExecutor::finish(bool completed, double time_s, std::vector<ProgressEvent>* events, std::string text) {
  finished_ = true;
  completed_ = completed;
  events->push_back({completed ? ProgressKind::mission_completed : ProgressKind::mission_failed, time_s, -1, "", 0, 0,
                     std::move(text)});
}

void MissionExecutor::update(const TeamView& view, std::vector<RobotOrder>* orders,
                             std::vector<ProgressEvent>* events) {
  if (finished_) return;
  // Robots that left the run since the last tick, and robots that came back to it.
  std::vector<std::int32_t> changed;
  for (const auto& r : plan_.robots) {
    const RobotView* v = find_robot(view, r.id);
    const bool alive = v != nullptr && v->alive;
    const auto k = static_cast<std::size_t>(r.id);
    if (alive == !lost_reported_[k]) continue;
    lost_reported_[k] = !alive;
    changed.push_back(r.id);
    if (alive)
      events->push_back({ProgressKind::robot_rejoined, view.time_s, current_, "", 0, 0, r.name + " rejoined the run"});
    else
      events->push_back({ProgressKind::robot_lost, view.time_s, current_, "", 0, 0, r.name + " left the run"});
  }
  // Their units get the step again, without them or with them (stations are by live
  // members).
  if (!changed.empty() && current_ >= 0) {
    const PlanStep& step = plan_.steps[static_cast<std::size_t>(current_)];
    for (std::size_t i = 0; i < step.commands.size(); ++i) {
      const auto& c = step.commands[i];
      if (!c.unit || commands_[i].done) continue;
      const auto& members = plan_.units[*c.unit].members;
      const bool affected = std::any_of(changed.begin(), changed.end(), [&](std::int32_t id) {
        return std::find(members.begin(), members.end(), id) != members.end();
      });
      if (affected) send(c, commands_[i].waypoint, view, orders);
    }
  }
  if (current_ < 0) {
    if (plan_.steps.empty()) return finish(true, view.time_s, events, "no steps");
    current_ = 0;
    start_step(view, orders, events);
  }
  // Carry on through every step that is done at once (START, STOP, ...).
  for (;;) {
    const PlanStep& step = plan_.steps[static_cast<std::size_t>(current_)];
    bool all_done = true, quit = false, unit_gone = false;
    int arrived_total = 0, members_total = 0;
    for (std::size_t i = 0; i < step.commands.size(); ++i) {
      const auto& c = step.commands[i];
      auto& state = commands_[i];
      if (semantics(c.command).done == DoneRule::end_of_mission) quit = true;
      if (state.done || !c.unit) {
        state.done = true;
        continue;
      }
      int arrived = 0, members = 0;
      switch (semantics(c.command).done) {
        case DoneRule::arrival: {
          if (c.waypoints.empty()) {
            state.done = true;
            break;
          }
          bool at = reached(c, c.waypoints[state.waypoint], view, &arrived, &members);
          while (at && state.waypoint + 1 < c.waypoints.size()) {
            ++state.waypoint;
            send(c, state.waypoint, view, orders);
            at = reached(c, c.waypoints[state.waypoint], view, &arrived, &members);
          }
          state.done = at;
          break;
        }
        case DoneRule::arrival_or_timeout:
          if (c.timeout_s > 0) {
            if (!c.waypoints.empty()) reached(c, c.waypoints.front(), view, &arrived, &members);
            else members = static_cast<int>(live_members(*c.unit, view).size());
            state.done = view.time_s - step_started_s_ >= c.timeout_s - 1e-9;
          } else if (waits(c)) {
            // The operator says when the unit has held the point long enough.
            if (!c.waypoints.empty()) reached(c, c.waypoints.front(), view, &arrived, &members);
            state.done = state.continued;
          } else {
            state.done = c.waypoints.empty() || reached(c, c.waypoints.front(), view, &arrived, &members);
          }
          break;
        case DoneRule::operator_continue:  // in a plan only with an operator (make_plan)
          members = static_cast<int>(live_members(*c.unit, view).size());
          arrived = members;
          state.done = !config_.operator_attached || state.continued;
          break;
        case DoneRule::at_once:
        case DoneRule::end_of_mission:
          members = static_cast<int>(live_members(*c.unit, view).size());
          arrived = members;
          state.done = true;
          break;
      }
      if (semantics(c.command).motion != mission::UnitMotion::still) {
        if (live_members(*c.unit, view).empty()) {
          unit_gone = true;
          state.done = !config_.stop_on_loss;
          state.skipped = true;
        }
      }
      arrived_total += arrived;
      members_total += members;
      all_done = all_done && state.done;
    }
    if (unit_gone && config_.stop_on_loss) {
      events->push_back({ProgressKind::step_failed, view.time_s, current_, step.label, arrived_total, members_total,
                         "a unit of the step has no robot left"});
      return finish(false, view.time_s, events, "stopped: a unit lost all its robots");
    }
    if (!all_done) {
      if (view.time_s - step_started_s_ > config_.step_timeout_s) {
        events->push_back({ProgressKind::step_failed, view.time_s, current_, step.label, arrived_total, members_total,
                           "not done after " + format_time(config_.step_timeout_s) + " s"});
        return finish(false, view.time_s, events, "step " + step.label + " timed out");
      }
      return;
    }
    // A command skipped on an earlier tick, while the step's others went on, counts too.
    const bool step_skipped =
        std::any_of(commands_.begin(), commands_.end(), [](const CommandState& c) { return c.skipped; });
    if (step_skipped) {
      // The mission goes on, but this step was not carried out: a unit of it has no robot.
      ++steps_skipped_;
      events->push_back({ProgressKind::step_failed, view.time_s, current_, step.label, arrived_total, members_total,
                         "skipped: a unit of the step has no robot left"});
    } else {
      ++steps_done_;
      events->push_back({ProgressKind::step_done, view.time_s, current_, step.label, arrived_total, members_total, ""});
    }
    const bool whole = steps_skipped_ == 0;
    const std::string skipped = whole ? "" : ", " + std::to_string(steps_skipped_) + " skipped";
    if (quit) return finish(whole, view.time_s, events, "QUIT" + skipped);
    if (static_cast<std::size_t>(current_) + 1 >= plan_.steps.size())
      return finish(whole, view.time_s, events, "every step ended" + skipped);
    ++current_;
    start_step(view, orders, events);
  }
}

}  // namespace cohort::mlab
