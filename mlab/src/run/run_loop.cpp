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

}  // namespace

double run_loop(MissionExecutor& executor, TeamLink& link, const RunLoopOptions& o, const std::atomic<bool>& stop,
                std::chrono::steady_clock::time_point wall_start, std::ostream& out) {
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  TeamView view;
  double time_s = 0.0;
  bool held = false;  // the tick was held back: nothing moved since the last turn
  while (!stop.load()) {
    if (held || link.view(&view)) {
      orders.clear();
      events.clear();
      if (!held) {
        time_s = view.time_s;
        executor.update(view, &orders, &events);
      }
      for (const auto& order : orders) link.send(order);
      for (const auto& e : events) {
        const std::string line = progress_line(e, wall());
        if (!o.quiet || e.kind == ProgressKind::mission_failed || e.kind == ProgressKind::step_failed)
          out << line << "\n" << std::flush;
        link.progress(e, line);
      }
      if (o.observer) o.observer->on_turn({view, executor, events, link, held});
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
  if (o.observer) o.observer->on_end({view, executor, events, link, held});
  return time_s;
}

}  // namespace cohort::mlab
