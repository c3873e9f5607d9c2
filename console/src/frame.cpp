#include "cohort/console/frame.hpp"

#include "json_values.hpp"
#include "frame_items.hpp"

#include <nlohmann/json.hpp>

namespace cohort::console {

using nlohmann::json;

json report_json(const mlab::RobotReport& r) {
  json behaviors = json::array();
  for (const auto& b : r.behaviors) behaviors.push_back({b.name, thousandths(b.gain)});
  json parameters = json::object();
  for (const auto& [key, value] : r.parameters) parameters[key] = value;
  json traits = json::array();
  for (const auto& t : r.traits) traits.push_back({{"title", t.name}, {"position", t.position}, {"keys", t.keys}});
  return {{"id", r.id},
          {"reported", r.reported},
          {"state", r.fsa_state},
          {"behaviors", std::move(behaviors)},
          {"parameters", std::move(parameters)},
          {"traits", std::move(traits)}};
}

json event_json(const FrameEvent& e) {
  return {{"kind", e.kind}, {"t", thousandths(e.time_s)}, {"step", e.step}, {"text", e.text}};
}

std::string frame_json(const ConsoleFrame& f) {
  json robots = json::array();
  for (const auto& r : f.robots)
    robots.push_back({r.id, thousandths(r.position_m.x()), thousandths(r.position_m.y()), thousandths(r.heading_rad),
                      r.alive ? 1 : 0});
  json reports = json::array();
  for (const auto& r : f.reports) reports.push_back(report_json(r));
  json events = json::array();
  for (const auto& e : f.events) events.push_back(event_json(e));
  const json j{{"type", "frame"},
               {"t", thousandths(f.time_s)},
               {"wall", thousandths(f.wall_s)},
               {"pace",
                {{"target", thousandths(f.pace.target_factor)},
                 {"paced", f.pace.paced},
                 {"paused", f.pace.paused},
                 {"measured", thousandths(f.pace.measured_factor)}}},
               {"step", f.current_step},
               {"done", f.steps_done},
               {"status", f.status},
               {"robots", std::move(robots)},
               {"reports", std::move(reports)},
               {"events", std::move(events)}};
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace cohort::console
