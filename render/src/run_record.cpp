// RunRecord: keeps what a run leaves behind for its picture.

#include "cohort/render/run_record.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cohort::render {

bool validate(const RunRecordConfig& config, std::string* error) {
  auto fail = [error](std::string_view name, std::uint64_t value, std::string_view why) {
    if (error) {
      std::ostringstream s;
      s << "run_record." << name << " = " << value << ": " << why;
      *error = s.str();
    }
    return false;
  };
  if (config.sample_every_ticks < 1) return fail("sample_every_ticks", config.sample_every_ticks, "must be at least 1");
  // A cap on what is set aside per robot: 10,000 robots at the cap is about 8 GB, so
  // anything larger is a mistake rather than a long run.
  constexpr std::size_t kMaxReserve = 1u << 20;
  if (config.reserve_samples > kMaxReserve)
    return fail("reserve_samples", config.reserve_samples, "must be at most 1048576");
  return true;
}

RunRecord::RunRecord(const RunRecordConfig& config) : config_(config) {}

void RunRecord::take_statics(const WorldState& world) {
  has_world_ = true;
  obstacles_ = world.obstacles;
  walls_ = world.walls;
  objects_ = world.objects;
  area_min_m_ = world.area_min_m;
  area_max_m_ = world.area_max_m;
}

void RunRecord::start(const WorldState& world) {
  take_statics(world);
  record(world);
}

std::size_t RunRecord::add_track(std::int32_t id) {
  RobotTrack track;
  track.id = id;
  track.name = "robot " + std::to_string(id);
  track.trail.reserve(config_.reserve_samples);
  robots_.push_back(std::move(track));
  index_of_id_[id] = robots_.size() - 1;
  return robots_.size() - 1;
}

std::size_t RunRecord::track_for(const RobotBody& body, std::size_t hint) {
  // Robots stay in the world's order, so the hint (the body's index in the state)
  // almost always names the right track without a look-up.
  if (hint < robots_.size() && robots_[hint].id == body.id) return hint;
  const auto found = index_of_id_.find(body.id);
  if (found != index_of_id_.end()) return found->second;
  const std::size_t index = add_track(body.id);
  robots_[index].radius_m = body.radius_m;
  return index;
}

void RunRecord::set_robot_name(std::int32_t id, std::string_view name) {
  const auto found = index_of_id_.find(id);
  const std::size_t index = found != index_of_id_.end() ? found->second : add_track(id);
  robots_[index].name.assign(name);
}

void RunRecord::record(const WorldState& world) {
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const RobotBody& body = world.robots[i];
    RobotTrack& track = robots_[track_for(body, i)];
    if (track.trail.empty()) track.radius_m = body.radius_m;
    // The sample in which a robot is first seen dead is kept, so its trail ends where
    // it died; after that its pose no longer changes.
    const bool stays_dead = !track.alive && !body.alive && !track.trail.empty();
    if (!stays_dead) track.trail.push_back({world.time_s, body.pose.position_m, body.pose.heading_rad});
    track.alive = body.alive;
    track.obstacle_collisions = body.obstacle_collisions;
    track.robot_collisions = body.robot_collisions;
  }
  recorded_any_ = true;
  last_tick_ = world.tick;
  end_time_s_ = world.time_s;
}

bool RunRecord::sample(const WorldState& world) {
  if (recorded_any_ && world.tick < last_tick_ + config_.sample_every_ticks) return false;
  record(world);
  return true;
}

void RunRecord::finish(const WorldState& world) {
  if (!recorded_any_ || world.tick != last_tick_) record(world);
  // The statics are those of the start; only the objects are taken from the end.
  if (has_world_) {
    objects_ = world.objects;
  } else {
    take_statics(world);
  }

  std::vector<bool> present(robots_.size(), false);
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const RobotBody& body = world.robots[i];
    const std::size_t index = track_for(body, i);
    if (index >= present.size()) present.resize(index + 1, false);
    present[index] = true;
    RobotTrack& track = robots_[index];
    track.alive = body.alive;
    track.obstacle_collisions = body.obstacle_collisions;
    track.robot_collisions = body.robot_collisions;
  }
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (!present[i]) robots_[i].alive = false;
}

const RobotTrack* RunRecord::find_robot(std::int32_t id) const {
  const auto found = index_of_id_.find(id);
  return found == index_of_id_.end() ? nullptr : &robots_[found->second];
}

void RunRecord::add_mark(RunMark mark) {
  if (!std::isfinite(mark.time_s) || !runtime::is_finite(mark.position_m)) return;
  const auto at = std::upper_bound(marks_.begin(), marks_.end(), mark.time_s,
                                   [](double t, const RunMark& m) { return t < m.time_s; });
  marks_.insert(at, std::move(mark));
}

}  // namespace cohort::render
