#include "cohort/console/console_feed.hpp"

#include "json_values.hpp"
#include "frame_items.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace cohort::console {
namespace {

// The pace is measured over about this much wall time.
constexpr double kPaceWindowS = 2.0;

}  // namespace

ConsoleFeed::ConsoleFeed(ConsoleScene scene, TrailOptions trails) : options_(trails) { set_scene(std::move(scene)); }

void ConsoleFeed::set_scene(ConsoleScene scene, bool fresh_run) {
  scene_ = std::move(scene);
  const double diagonal_m = (scene_.world.area_max_m - scene_.world.area_min_m).norm();
  step_m_ = std::max(options_.step_m, diagonal_m / 2000.0);
  if (!fresh_run) return;
  trails_.clear();
  reports_.clear();
  events_.clear();
  log_.clear();
  pace_samples_.clear();
}

void ConsoleFeed::track(const mlab::TeamView& view) {
  for (const auto& r : view.robots) {
    if (!runtime::is_finite(r.position_m)) continue;
    auto& trail = trails_[r.id];
    if (!trail.empty() && (trail.back() - r.position_m).norm() < step_m_) continue;
    if (trail.size() >= options_.max_points) {
      // Every other point of the older part goes; the newest stays.
      std::size_t kept = 0;
      for (std::size_t i = 0; i + 1 < trail.size(); i += 2) trail[kept++] = trail[i];
      trail[kept++] = trail.back();
      trail.resize(kept);
    }
    trail.push_back(r.position_m);
  }
}

void ConsoleFeed::add_event(FrameEvent event) { events_.push_back(std::move(event)); }

std::string ConsoleFeed::next_frame(ConsoleFrame frame, const std::vector<mlab::RobotReport>& reports) {
  for (const auto& r : reports) {
    auto [it, fresh] = reports_.try_emplace(r.id, r);
    if (fresh || !(it->second == r)) {
      it->second = r;
      frame.reports.push_back(r);
    }
  }
  for (auto& e : events_) frame.events.push_back(std::move(e));
  events_.clear();
  for (const auto& e : frame.events) log_.push_back(e);
  while (log_.size() > kLogLength) log_.pop_front();
  // Mission seconds per wall second over the last window (none while paused).
  pace_samples_.emplace_back(frame.wall_s, frame.time_s);
  while (pace_samples_.size() > 2 && frame.wall_s - pace_samples_[1].first >= kPaceWindowS) pace_samples_.pop_front();
  const auto& [wall0, time0] = pace_samples_.front();
  frame.pace.measured_factor = frame.wall_s - wall0 > 0.0 ? (frame.time_s - time0) / (frame.wall_s - wall0) : 0.0;
  return frame_json(frame);
}

std::string ConsoleFeed::trails_json() const {
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [id, trail] : trails_) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : trail) points.push_back({thousandths(p.x()), thousandths(p.y())});
    robots[std::to_string(id)] = std::move(points);
  }
  return nlohmann::json{{"type", "trails"}, {"robots", std::move(robots)}}.dump();
}

std::string ConsoleFeed::reports_json() const {
  nlohmann::json reports = nlohmann::json::array();
  for (const auto& [id, r] : reports_) reports.push_back(report_json(r));
  return nlohmann::json{{"type", "reports"}, {"reports", std::move(reports)}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string ConsoleFeed::log_json() const {
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : log_) events.push_back(event_json(e));
  return nlohmann::json{{"type", "log"}, {"events", std::move(events)}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::size_t ConsoleFeed::trail_points() const {
  std::size_t n = 0;
  for (const auto& [id, trail] : trails_) n += trail.size();
  return n;
}

}  // namespace cohort::console
