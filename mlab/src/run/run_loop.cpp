#include "cohort/mlab/run/run_loop.hpp"

#include "cohort/mlab/run/progress_line.hpp"

#include <algorithm>
#include <thread>
#include <vector>

namespace cohort::mlab {
namespace {

// The longest a held tick waits before the loop turns again (to keep the link alive
// and take what the operator says).
constexpr auto kHoldSlice = std::chrono::milliseconds(50);

// The robots an action is about, as plan ids: a joystick's unit, a param's robot; the
// whole team otherwise.
std::vector<std::int32_t> addressed(const OperatorAction& a, const Plan& plan) {
  if ((a.verb == OperatorVerb::joystick || a.verb == OperatorVerb::joystick_off) && !a.unit.empty())
    if (const auto u = plan.find_unit(a.unit)) return plan.units[*u].members;
  if (a.verb == OperatorVerb::param && a.robot_id >= 0) return {a.robot_id};
  std::vector<std::int32_t> all;
  for (const auto& r : plan.robots) all.push_back(r.id);
  return all;
}

// Where the picture marks `event`: the centre of the live robots it is about.
void place(OperatorEvent* event, const Plan* plan, const TeamView& view) {
  runtime::Vec2 sum = runtime::Vec2::Zero();
  int n = 0;
  const auto ids = plan ? addressed(event->action, *plan) : std::vector<std::int32_t>{};
  for (const auto& r : view.robots) {
    if (!r.alive) continue;
    if (plan && std::find(ids.begin(), ids.end(), r.id) == ids.end()) continue;
    sum += r.position_m;
    ++n;
  }
  event->has_position = n > 0;
  if (n > 0) event->position_m = sum / n;
}

// Carries out one action; the event says how it went.
OperatorEvent carry_out(const OperatorAction& action, double time_s, TeamLink& link, MissionExecutor& executor,
                        const RunLoopOptions& o) {
  OperatorEvent event;
  event.time_s = time_s;
  event.action = action;
  std::string why;
  bool ok = true;
  if (o.operator_context != nullptr) {
    if (const auto mismatch = check_operator_action(action, *o.operator_context)) {
      ok = false;
      why = mismatch->message;
    }
  }
  if (ok && acts_on_team(action.verb)) {
    ok = link.operate(action, &why);
  } else if (ok) {
    switch (action.verb) {
      case OperatorVerb::continue_mission: ok = executor.operator_continue(&why); break;
      case OperatorVerb::pause:
      case OperatorVerb::resume:
      case OperatorVerb::single_step:
        if (o.pacing) {
          ok = o.pacing(action, &why);
        } else {
          ok = false;
          why = "this run has no pacing to " + format_operator_action(action) + " (a headless run goes as fast as it can)";
        }
        break;
      default: break;  // acts_on_team
    }
  }
  event.accepted = ok;
  if (!ok) event.reason = why.empty() ? "refused" : why;
  return event;
}

}  // namespace

double run_loop(MissionExecutor& executor, TeamLink& link, const RunLoopOptions& o, const std::atomic<bool>& stop,
                std::chrono::steady_clock::time_point wall_start, std::ostream& out) {
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  std::vector<OperatorAction> actions;
  std::vector<OperatorEvent> operated;  // the refused requests, then the actions carried out
  TeamView view;
  double time_s = 0.0;
  bool held = false;  // the tick was held back: nothing moved since the last turn
  // The executor's orders and events of one update, passed on; the turn's events
  // gather in `events` for the observer.
  auto update = [&] {
    orders.clear();
    const std::size_t first = events.size();
    executor.update(view, &orders, &events);
    for (const auto& order : orders) link.send(order);
    for (std::size_t i = first; i < events.size(); ++i) {
      const ProgressEvent& e = events[i];
      const std::string line = progress_line(e, wall());
      if (!o.quiet || e.kind == ProgressKind::mission_failed || e.kind == ProgressKind::step_failed)
        out << line << "\n" << std::flush;
      link.progress(e, line);
    }
  };
  while (!stop.load()) {
    if (held || link.view(&view)) {
      events.clear();
      if (!held) {
        time_s = view.time_s;
        update();
      }
      // The operator acts on what this turn's update started (a continue at 0 ends a
      // step that waits from the start); a continue carried out moves the mission on
      // at once, in a second update on the same view.
      actions.clear();
      operated.clear();
      for (OperatorInput* input : o.operators) {
        input->poll(time_s, &actions);
        input->poll_refused(time_s, &operated);
      }
      const Plan* plan = o.operator_context ? o.operator_context->plan : nullptr;
      bool continued = false;
      for (const auto& action : actions) {
        operated.push_back(carry_out(action, time_s, link, executor, o));
        continued = continued || (action.verb == OperatorVerb::continue_mission && operated.back().accepted);
      }
      for (auto& event : operated) {
        place(&event, plan, view);
        if (!o.quiet || !event.accepted) out << operator_line(event) << "\n" << std::flush;
        link.operated(event);
      }
      if (continued) update();
      if (o.observer) o.observer->on_turn({view, executor, events, operated, link, held});
      if (executor.finished()) break;
      if (time_s >= o.max_time_s) {
        out << "mlab: stopped at the time limit, t=" << time_s << " s (--max-time)\n";
        break;
      }
    }
    if (o.pacer) {
      const auto wait = o.pacer->wait_before_tick(time_s, std::chrono::steady_clock::now());
      if (wait > std::chrono::steady_clock::duration::zero()) {
        const auto slice = std::min<std::chrono::steady_clock::duration>(wait, kHoldSlice);
        if (o.observer) o.observer->wait(slice);
        else std::this_thread::sleep_for(slice);
        link.idle();
        held = true;
        continue;
      }
      o.pacer->ticked();
    }
    held = false;
    if (!link.advance()) break;
  }
  events.clear();
  operated.clear();
  if (o.observer) o.observer->on_end({view, executor, events, operated, link, held});
  return time_s;
}

}  // namespace cohort::mlab
