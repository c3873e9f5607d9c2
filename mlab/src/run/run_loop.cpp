#include "cohort/mlab/run/run_loop.hpp"

#include "cohort/mlab/run/progress_line.hpp"

#include <vector>

namespace cohort::mlab {

double run_loop(MissionExecutor& executor, TeamLink& link, const RunLoopOptions& o, const std::atomic<bool>& stop,
                std::chrono::steady_clock::time_point wall_start, std::ostream& out) {
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  std::vector<RobotOrder> orders;
  std::vector<ProgressEvent> events;
  TeamView view;
  double time_s = 0.0;
  while (!stop.load()) {
    if (link.view(&view)) {
      time_s = view.time_s;
      orders.clear();
      events.clear();
      executor.update(view, &orders, &events);
      for (const auto& order : orders) link.send(order);
      for (const auto& e : events) {
        const std::string line = progress_line(e, wall());
        if (!o.quiet || e.kind == ProgressKind::mission_failed || e.kind == ProgressKind::step_failed)
          out << line << "\n" << std::flush;
        link.progress(e, line);
      }
      if (executor.finished()) break;
      if (time_s >= o.max_time_s) {
        out << "mlab: stopped at the time limit, t=" << time_s << " s (--max-time)\n";
        break;
      }
    }
    if (!link.advance()) break;
  }
  return time_s;
}

}  // namespace cohort::mlab
