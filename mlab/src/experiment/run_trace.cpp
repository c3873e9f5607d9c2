#include "cohort/mlab/experiment/run_trace.hpp"

#include "experiment/teleauto_metrics.hpp"

#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_run_info.hpp"
#include "cohort/lcmt_sim_state.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mission/mission_command.hpp"
#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <span>

namespace cohort::mlab {
namespace {

using runtime::Vec2;

// The formation error of one world state, exactly as sim::Simulation::measure takes it
// after a tick: for each live robot whose step moves its unit in a formation toward a
// goal it has not reached, the station detect-formation-position gives when every
// member is seen where it truly is, heading from the members' mean position to the goal.
class FormationMeasure {
 public:
  explicit FormationMeasure(RunTrace& trace) : trace_(trace) {}

  void set_step(std::int32_t robot_id, const runtime::MissionStep& step) { steps_[robot_id] = step; }

  void take(const lcmt_sim_state& state) {
    alive_.clear();
    for (const auto& r : state.robots)
      if (r.alive) alive_[r.robot_id] = Vec2(r.pose.position_m.x, r.pose.position_m.y);
    const double arrival =
        trace_.arrival_radius_m > 0.0 ? trace_.arrival_radius_m : 2.0 * trace_.formation_spacing_m;
    for (auto& robot : trace_.robots) {
      const auto self = alive_.find(robot.id);
      const auto step_it = steps_.find(robot.id);
      if (self == alive_.end() || step_it == steps_.end()) continue;
      const runtime::MissionStep& step = step_it->second;
      const bool arrived = step.has_goal && (self->second - step.goal_m).norm() <= arrival;
      if (!mission::moves_unit(step.command) || step.formation == runtime::FormationShape::none || arrived ||
          !step.has_goal)
        continue;
      truth_.robot_id = robot.id;
      truth_.pose.position_m = self->second;
      truth_.teammates.clear();
      Vec2 mean = Vec2::Zero();
      std::size_t seen = 0;
      for (auto member : step.unit_members) {
        const auto m = alive_.find(member);
        if (m == alive_.end()) continue;
        mean += m->second;
        ++seen;
        if (member == robot.id) continue;
        runtime::TeammateReading t;
        t.id = member;
        t.offset_m = m->second - self->second;
        truth_.teammates.push_back(t);
      }
      if (seen == 0) continue;
      mean /= static_cast<double>(seen);
      runtime::FormationConfig formation;
      formation.spacing_m = trace_.formation_spacing_m;
      formation.slop_m = trace_.formation_slop_m;
      formation.shape = step.formation;
      formation.reference = step.reference;
      const std::span<const std::int32_t> members(step.unit_members.begin(), step.unit_members.size());
      const auto f =
          runtime::detect_formation_position(formation, members, truth_, runtime::direction_of(step.goal_m - mean));
      if (!f.has_station) continue;
      const double e = (f.station_m - self->second).norm();
      robot.formation_error_sum_m += e;
      ++robot.formation_samples;
      if (e > formation.slop_m) ++robot.out_of_formation_samples;
      robot.formation_error_max_m = std::max(robot.formation_error_max_m, e);
    }
  }

 private:
  RunTrace& trace_;
  std::map<std::int32_t, runtime::MissionStep> steps_;
  std::map<std::int32_t, Vec2> alive_;
  runtime::Perception truth_;
};

// The robot of `trace` with id `id`; null when the run description has none.
RobotTrace* robot_of(RunTrace& trace, std::int32_t id) {
  for (auto& r : trace.robots)
    if (r.id == id) return &r;
  return nullptr;
}

void take_positions(const lcmt_sim_state& state, RunTrace& trace) {
  for (const auto& m : state.robots) {
    RobotTrace* r = robot_of(trace, m.robot_id);
    if (r == nullptr) continue;
    const double x = m.pose.position_m.x, y = m.pose.position_m.y;
    if (!r->seen) {
      r->seen = true;
      r->start_x_m = r->end_x_m = x;
      r->start_y_m = r->end_y_m = y;
    }
    if (m.alive) {
      r->path_length_m += std::hypot(x - r->end_x_m, y - r->end_y_m);
      r->end_x_m = x;
      r->end_y_m = y;
    }
    r->alive_at_end = m.alive;
    r->obstacle_collisions = static_cast<std::uint64_t>(std::max<std::int64_t>(0, m.obstacle_collisions));
    r->robot_collisions = static_cast<std::uint64_t>(std::max<std::int64_t>(0, m.robot_collisions));
  }
}

}  // namespace

bool trace_log(const std::string& path, RunTrace* trace, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = path + ": " + std::move(message);
    return false;
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return fail("no such log file");
  ::lcm::LogFile log(path, "r");
  if (!log.good()) return fail("cannot read it as an LCM log");
  RunTrace t;
  bool have_info = false;
  FormationMeasure measure(t);
  std::set<std::int32_t> stepped_by_mission;  // robots whose steps the log has on MISSION
  for (const ::lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    const auto size = static_cast<int>(e->datalen);
    const std::string where = "event " + std::to_string(e->eventnum) + ": ";
    if (e->channel == lcmtypes::kRunInfoChannel) {
      lcmt_run_info info;
      if (info.decode(e->data, 0, size) < 0) return fail(where + "a damaged run description");
      if (have_info) continue;  // the first run of the log is the one scored
      have_info = true;
      t.mission_name = info.mission_name;
      t.formation_spacing_m = info.formation_spacing_m;
      t.formation_slop_m = info.formation_slop_m;
      t.arrival_radius_m = info.arrival_radius_m;
      for (std::size_t i = 0; i < info.robot_ids.size(); ++i) {
        RobotTrace r;
        r.id = info.robot_ids[i];
        r.name = i < info.robot_names.size() ? info.robot_names[i] : "robot " + std::to_string(r.id);
        t.robots.push_back(std::move(r));
      }
    } else if (!have_info) {
      continue;
    } else if (e->channel == lcmtypes::kSimStateChannel) {
      lcmt_sim_state s;
      if (s.decode(e->data, 0, size) < 0) return fail(where + "a damaged world state");
      ++t.states;
      t.end_time_s = s.sim_time_s;
      take_positions(s, t);
      measure.take(s);
    } else if (e->channel == lcmtypes::kMissionProgressChannel) {
      lcmt_mission_progress p;
      if (p.decode(e->data, 0, size) < 0) return fail(where + "a damaged progress report");
      if (p.event == lcmt_mission_progress::EVENT_STEP_DONE) ++t.steps_done;
      if (p.event == lcmt_mission_progress::EVENT_MISSION_COMPLETED) {
        t.completed = true;
        t.completed_time_s = p.mission_time_s;
      }
    } else if (const auto channel = lcmtypes::parse_robot_channel(e->channel);
               channel && channel->kind == lcmtypes::RobotChannel::mission) {
      lcmt_mission_step m;
      if (m.decode(e->data, 0, size) < 0) return fail(where + "a damaged mission step");
      runtime::MissionStep step;
      runtime::lcm::from_message(m, step);
      measure.set_step(channel->robot_id, step);
      stepped_by_mission.insert(channel->robot_id);
    } else if (channel && channel->kind == lcmtypes::RobotChannel::perception &&
               stepped_by_mission.count(channel->robot_id) == 0) {
      // Robot processes, logged before mlab wrote their steps on MISSION: the step each
      // robot has comes in its perceptions, the ones the simulator measures the tick
      // after with. A log with MISSION steps is scored by those alone: its perceptions
      // come off the bus, after the states mlab writes itself, and one carrying the
      // step before would take the robot back to it for a tick.
      lcmt_perception m;
      if (m.decode(e->data, 0, size) < 0) return fail(where + "a damaged perception");
      runtime::MissionStep step;
      runtime::lcm::from_message(m.mission, step);
      measure.set_step(channel->robot_id, step);
    }
  }
  if (!have_info) return fail("holds no run (no COHORT/MLAB/RUN message): was it written by mlab run --log?");
  if (t.formation_spacing_m <= 0.0 || t.formation_slop_m <= 0.0)
    return fail("its run description gives no formation spacing and slop: a run without the simulator, or "
                "logged by an mlab before they were logged");
  experiment::TeleautoLog tele;
  if (!experiment::read_teleauto_log(path, &tele, error)) return false;
  const experiment::TeleautoMetrics m = experiment::teleauto_metrics(tele);
  t.attractors = m.attractors;
  t.delivered = m.delivered;
  t.all_delivered_s = m.all_delivered_s;
  t.grazed_pct = m.cells > 0 ? 100.0 * m.grazed_share : -1.0;
  t.penned = m.penned;
  for (const auto& steps : m.robots)
    for (auto& r : t.robots)
      if (r.id == steps.robot_id) r.state_steps = steps.steps;
  *trace = std::move(t);
  return true;
}

}  // namespace cohort::mlab
