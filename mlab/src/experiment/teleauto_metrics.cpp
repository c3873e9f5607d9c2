#include "experiment/teleauto_metrics.hpp"

#include "cohort/lcmt_run_info.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/run_info.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace cohort::mlab::experiment {

bool read_teleauto_log(const std::string& log_path, TeleautoLog* log, std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = log_path + ": " + message;
    return false;
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(log_path, ec)) return fail("no such log file");
  ::lcm::LogFile file(log_path, "r");
  if (!file.good()) return fail("cannot read it as an LCM log");
  TeleautoLog out;
  bool have_info = false;
  for (const ::lcm::LogEvent* e = file.readNextEvent(); e != nullptr; e = file.readNextEvent()) {
    const auto size = static_cast<int>(e->datalen);
    if (e->channel == lcmtypes::kRunInfoChannel) {
      lcmt_run_info info;
      if (info.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged run description");
      have_info = true;
      const RunInfoWorld world = world_of_run_info(info, "");
      out.has_area = world.overlay_read;
      out.area_min_m = world.world.area_min_m;
      out.area_max_m = world.world.area_max_m;
    } else if (e->channel == lcmtypes::kSimStateChannel) {
      lcmt_sim_state s;
      if (s.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged world state");
      out.states.push_back(std::move(s));
    }
  }
  if (!have_info) return fail("holds no run (no COHORT/MLAB/RUN message): was it written by mlab run --log?");
  *log = std::move(out);
  return true;
}

namespace {

int delivered_in(const lcmt_sim_state& s) {
  int n = 0;
  for (const auto& o : s.objects)
    if (o.kind == "attractor" && o.inside >= 0 && o.carried_by < 0) ++n;
  return n;
}

}  // namespace

TeleautoMetrics teleauto_metrics(const TeleautoLog& log, const TeleautoScoring& scoring) {
  TeleautoMetrics m;
  m.ticks = static_cast<std::int64_t>(log.states.size());
  if (log.states.empty()) return m;

  std::map<std::int32_t, std::size_t> slot;  // robot id -> index in m.robots
  for (const auto& r : log.states.front().robots) {
    slot.emplace(r.robot_id, m.robots.size());
    m.robots.push_back({r.robot_id, {}, 0});
  }

  // The grazing grid: cells of the mission area, row-major.
  int columns = 0, rows = 0;
  if (log.has_area && scoring.grazing_cell_m > 0.0) {
    const runtime::Vec2 size = log.area_max_m - log.area_min_m;
    columns = std::max(0, static_cast<int>(std::ceil(size.x() / scoring.grazing_cell_m)));
    rows = std::max(0, static_cast<int>(std::ceil(size.y() / scoring.grazing_cell_m)));
  }
  std::vector<bool> grazed(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), false);

  std::int64_t step = 0;
  for (const auto& s : log.states) {
    ++step;
    for (const auto& r : s.robots) {
      auto [it, fresh] = slot.emplace(r.robot_id, m.robots.size());
      if (fresh) m.robots.push_back({r.robot_id, {}, 0});
      if (!r.alive) continue;
      if (r.fsa_state >= 0) {
        RobotStateSteps& robot = m.robots[it->second];
        ++robot.steps[r.fsa_state_name];
        ++robot.total;
      }
      if (columns > 0 && rows > 0) {
        const double cx = std::floor((r.pose.position_m.x - log.area_min_m.x()) / scoring.grazing_cell_m);
        const double cy = std::floor((r.pose.position_m.y - log.area_min_m.y()) / scoring.grazing_cell_m);
        if (cx >= 0 && cy >= 0 && cx < columns && cy < rows)
          grazed[static_cast<std::size_t>(cy) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(cx)] = true;
      }
    }
    if (m.all_delivered_step < 0) {
      int attractors = 0;
      for (const auto& o : s.objects) attractors += o.kind == "attractor" ? 1 : 0;
      if (attractors > 0 && delivered_in(s) == attractors) {
        m.all_delivered_step = step;
        m.all_delivered_s = s.sim_time_s;
      }
    }
  }

  const lcmt_sim_state& last = log.states.back();
  for (const auto& o : last.objects) m.attractors += o.kind == "attractor" ? 1 : 0;
  m.delivered = delivered_in(last);
  m.cells = columns * rows;
  m.cells_grazed = static_cast<int>(std::count(grazed.begin(), grazed.end(), true));
  m.grazed_share = m.cells > 0 ? static_cast<double>(m.cells_grazed) / m.cells : 0.0;
  for (const auto& o : last.objects) {
    if (o.kind != "container" || o.colour != scoring.pen_colour) continue;
    for (const auto& r : last.robots) {
      const double dx = r.pose.position_m.x - o.position_m.x, dy = r.pose.position_m.y - o.position_m.y;
      if (r.alive && std::hypot(dx, dy) <= o.radius_m) ++m.penned;
    }
  }
  return m;
}

}  // namespace cohort::mlab::experiment
