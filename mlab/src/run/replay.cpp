#include "cohort/mlab/run/replay.hpp"

#include "cohort/mlab/run/run_info.hpp"

#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/lcmt_operator_action.hpp"
#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_run_info.hpp"
#include "cohort/lcmt_sim_state.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/render/render.hpp"
#include "cohort/render/run_record.hpp"
#include "cohort/render/world_state.hpp"
#include "cohort/runtime/lcm/convert.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace cohort::mlab {

bool replay_log(const std::string& log_path, const ReplayOptions& options, std::ostream& out, ReplayResult* result,
                std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = log_path + ": " + std::move(message);
    return false;
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(log_path, ec)) return fail("no such log file");
  ::lcm::LogFile log(log_path, "r");
  if (!log.good()) return fail("cannot read it as an LCM log");

  ReplayResult r;
  std::string script;  // the operator's actions carried out, as script lines
  render::RunRecord record;
  render::WorldState world;
  bool have_info = false, started = false;
  std::map<std::int32_t, std::size_t> slot;  // robot id -> index in world.robots (status runs)
  std::uint64_t status_ticks = 0;

  auto take = [&](const render::WorldState& w) {
    if (!started) {
      record.start(w);
      started = true;
    } else {
      record.sample(w);
    }
    ++r.states;
  };

  for (const ::lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    ++r.events;
    const auto size = static_cast<int>(e->datalen);
    if (e->channel == lcmtypes::kRunInfoChannel) {
      lcmt_run_info info;
      if (info.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged run description");
      have_info = true;
      record.set_mission_name(info.mission_name);
      RunInfoWorld run = world_of_run_info(info, options.overlay_path);
      if (run.overlay_read) record.set_overlay(run.overlay);
      else if (!run.overlay_path.empty())
        out << "mlab: replay: the overlay " << run.overlay_path << " is not readable; drawing without it\n";
      world = std::move(run.world);
      for (std::size_t i = 0; i < info.robot_ids.size() && i < info.robot_names.size(); ++i)
        record.set_robot_name(info.robot_ids[i], info.robot_names[i]);
      r.robots = info.robot_ids.size();
    } else if (e->channel == lcmtypes::kSimStateChannel && have_info) {
      lcmt_sim_state s;
      if (s.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged world state");
      world.time_s = s.sim_time_s;
      world.tick = static_cast<std::uint64_t>(s.tick);
      world.robots.clear();
      for (const auto& m : s.robots) {
        render::RobotBody b;
        b.id = m.robot_id;
        b.pose = runtime::lcm::from_message(m.pose);
        b.speed_mps = m.speed_mps;
        b.alive = m.alive;
        b.obstacle_collisions = static_cast<std::uint64_t>(m.obstacle_collisions);
        b.robot_collisions = static_cast<std::uint64_t>(m.robot_collisions);
        world.robots.push_back(b);
      }
      take(world);
    } else if (have_info && lcmtypes::parse_robot_channel(e->channel) &&
               lcmtypes::parse_robot_channel(e->channel)->kind == lcmtypes::RobotChannel::status) {
      lcmt_robot_status s;
      if (s.decode(e->data, 0, size) < 0 || s.loop.cycles <= 0) continue;  // damaged, or no position yet
      auto [it, fresh] = slot.emplace(s.robot_id, world.robots.size());
      if (fresh) world.robots.push_back({});
      render::RobotBody& b = world.robots[it->second];
      b.id = s.robot_id;
      b.pose = runtime::lcm::from_message(s.pose);
      world.time_s = std::max(world.time_s, s.perception_time_s);
      world.tick = ++status_ticks;
      take(world);
    } else if (e->channel == lcmtypes::kOperatorChannel) {
      lcmt_operator_action a;
      if (a.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged operator action");
      const OperatorEvent event = operator_event_of(a);
      out << operator_line(event) << "\n";
      if (auto mark = picture_mark(event)) record.add_mark(std::move(*mark));
      if (event.accepted) script += script_line(event) + "  # " + event.action.origin + "\n";
      ++r.operator_actions;
    } else if (e->channel == lcmtypes::kMissionProgressChannel) {
      lcmt_mission_progress p;
      if (p.decode(e->data, 0, size) < 0) return fail("event " + std::to_string(e->eventnum) + ": a damaged progress report");
      out << p.text << "\n";
      if (p.event == lcmt_mission_progress::EVENT_MISSION_COMPLETED) r.completed = true;
    }
  }
  if (!have_info) return fail("holds no run (no COHORT/MLAB/RUN message): was it written by mlab run --log?");
  if (started) record.finish(world);
  std::string why;
  render::RenderOptions render_options;
  render_options.title = record.mission_name();
  if (!options.picture_png.empty() && !render::render_png(record, render_options, options.picture_png, &why))
    return fail(why);
  if (!options.picture_svg.empty() && !render::render_svg(record, render_options, options.picture_svg, &why))
    return fail(why);
  if (!options.operator_script.empty()) {
    std::ofstream file(options.operator_script);
    file << "# The operator's actions of the run logged in " << log_path << " (mlab replay).\n" << script;
    if (!file.good()) return fail("cannot write the operator script " + options.operator_script);
  }
  *result = r;
  return true;
}

}  // namespace cohort::mlab
