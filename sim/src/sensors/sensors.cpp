#include "cohort/sim/sensors/sensors.hpp"

#include "cohort/runtime/rng.hpp"
#include "cohort/sim/sensors/gaussian.hpp"
#include "sensors/stream_key.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::sim {

using namespace sensors_detail;
using runtime::Perception;

namespace {

// Report and state times are compared with this slack, so a delay that is a whole
// number of ticks picks the report taken exactly that long ago despite rounding.
constexpr double kTimeTolerance_s = 1e-6;
constexpr double kDefaultCell_m = 50.0;

// Gaussian noise of sigma `sigma_m` on each axis, from the draw keyed `key`.
Vec2 noise(double sigma_m, std::uint64_t key) {
  runtime::Rng rng(key);
  return sigma_m * standard_normal_pair(rng);
}

// The point of segment a..b nearest to p.
Vec2 nearest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
  return a + t * d;
}

SpatialGridConfig grid_config(const SensorsConfig& c, double largest_range_m) {
  SpatialGridConfig g;
  g.cell_size_m = c.grid_cell_m > 0.0 ? c.grid_cell_m : (largest_range_m > 0.0 ? largest_range_m : kDefaultCell_m);
  g.max_cells = c.max_grid_cells;
  return g;
}

}  // namespace

SenseScratch::SenseScratch() {
  near_.reserve(256);
  slots_.reserve(256);
  obstacles_.reserve(256);
  teammates_.reserve(128);
  objects_.reserve(64);
}

Sensors::Sensors(const SensorsConfig& config, std::span<const RobotSensorSetup> robots) : config_(config) {
  if (!validate(config, robots, &config_error_)) {
    if (config_error_.empty()) config_error_ = "sensors: invalid set-up";
    return;
  }
  const std::size_t n = robots.size();
  ids_.reserve(n);
  units_.reserve(n);
  configs_.reserve(n);
  keys_.reserve(n);
  double obstacle_range = 0.0, teammate_range = 0.0, object_range = 0.0;
  const double period_s = 1.0 / config.update_rate_hz;
  for (const RobotSensorSetup& r : robots) {
    ids_.push_back(r.robot_id);
    units_.push_back(r.unit_id);
    configs_.push_back(r.sensor);
    keys_.push_back(robot_key(r.sensor.seed, r.robot_id));
    obstacle_range = std::max(obstacle_range, r.sensor.obstacle_range_m);
    teammate_range = std::max(teammate_range, r.sensor.teammate_range_m);
    object_range = std::max(object_range, r.sensor.object_range_m);
    // Without losses the newest report that has arrived is at most a period older
    // than the delay; with losses it may be anything up to the max age.
    const double span = r.sensor.teammate_drop_rate > 0.0 && r.sensor.teammate_drop_rate < 1.0
                            ? r.sensor.teammate_max_age_s
                            : r.sensor.teammate_delay_s + period_s;
    required_span_s_ = std::max(required_span_s_, span);
  }

  slot_lookup_.reserve(n);
  for (std::size_t s = 0; s < n; ++s) slot_lookup_.emplace_back(ids_[s], static_cast<std::uint32_t>(s));
  std::sort(slot_lookup_.begin(), slot_lookup_.end());
  // Ids are usually 0..n-1: a table answers in one look instead of a binary search
  // over the whole team (a cache miss per level at 10,000 robots). Sparse ids, whose
  // table would be much larger than the team, keep the binary search.
  const std::int32_t largest_id = n > 0 ? slot_lookup_.back().first : -1;
  if (largest_id >= 0 && static_cast<std::size_t>(largest_id) < 4 * n + 64) {
    slot_by_id_.assign(static_cast<std::size_t>(largest_id) + 1, kNoSlot);
    for (const auto& [id, slot] : slot_lookup_) slot_by_id_[static_cast<std::size_t>(id)] = slot;
  }

  // Unit members, by unit then robot id.
  std::vector<std::pair<std::pair<std::int32_t, std::int32_t>, std::uint32_t>> members;
  for (std::size_t s = 0; s < n; ++s)
    if (units_[s] >= 0) members.push_back({{units_[s], ids_[s]}, static_cast<std::uint32_t>(s)});
  std::sort(members.begin(), members.end());
  unit_slots_.reserve(members.size());
  unit_range_.assign(n, {0, 0});
  for (std::size_t i = 0; i < members.size();) {
    std::size_t j = i;
    while (j < members.size() && members[j].first.first == members[i].first.first) ++j;
    for (std::size_t k = i; k < j; ++k) {
      unit_slots_.push_back(members[k].second);
      unit_range_[members[k].second] = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)};
    }
    i = j;
  }

  state_index_.assign(n, -1);
  const auto capacity = static_cast<std::size_t>(std::ceil(required_span_s_ * config.update_rate_hz - 1e-9)) + 2;
  history_.reset(n, capacity);

  robot_grid_ = SpatialGrid(grid_config(config, teammate_range));
  obstacle_grid_ = SpatialGrid(grid_config(config, obstacle_range));
  object_grid_ = SpatialGrid(grid_config(config, object_range));
  robot_grid_.reserve(n, n);
}

std::uint32_t Sensors::slot_of(std::int32_t robot_id) const {
  if (!slot_by_id_.empty())
    return robot_id >= 0 && static_cast<std::size_t>(robot_id) < slot_by_id_.size()
               ? slot_by_id_[static_cast<std::size_t>(robot_id)]
               : kNoSlot;
  const auto it = std::lower_bound(slot_lookup_.begin(), slot_lookup_.end(), std::pair{robot_id, std::uint32_t{0}});
  return it != slot_lookup_.end() && it->first == robot_id ? it->second : kNoSlot;
}

bool Sensors::set_teammate_source(std::int32_t robot_id, runtime::TeammateSource source) {
  const std::uint32_t slot = slot_of(robot_id);
  if (slot == kNoSlot) return false;
  configs_[slot].teammate_source = source;
  return true;
}

const SensorConfig* Sensors::config_of(std::int32_t robot_id) const {
  const std::uint32_t slot = slot_of(robot_id);
  return slot == kNoSlot ? nullptr : &configs_[slot];
}

void Sensors::update(const WorldState& state) {
  if (!valid()) return;
  ++updates_;
  if (history_.size() > 0 && state.time_s < history_.time_s(0) - kTimeTolerance_s) history_.clear();
  history_.begin_record(state.time_s, state.tick);

  std::fill(state_index_.begin(), state_index_.end(), -1);
  robot_grid_.clear();
  largest_robot_radius_m_ = 0.0;
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    const RobotBody& body = state.robots[i];
    // The world usually keeps the set-up's order: try the same place first.
    const std::uint32_t slot =
        i < ids_.size() && ids_[i] == body.id ? static_cast<std::uint32_t>(i) : slot_of(body.id);
    if (slot == kNoSlot || state_index_[slot] >= 0) continue;
    state_index_[slot] = static_cast<std::int32_t>(i);
    if (!body.alive || !runtime::is_finite(body.pose.position_m)) continue;
    history_.set(slot, body.pose.position_m, body.pose.heading_rad, body.speed_mps);
    robot_grid_.add_point(static_cast<std::int32_t>(slot), body.pose.position_m);
    largest_robot_radius_m_ = std::max(largest_robot_radius_m_, body.radius_m);
  }
  robot_grid_.build();

  // Obstacles and walls in one index: one sweep of cells finds both. Ids are indices
  // into their own vectors; Entry::segment tells which. They are static in a run, so
  // the index is rebuilt only when they differ from the last update's (a comparison
  // is one pass over them; a rebuild is several, plus the copies into cells).
  if (!same_statics(state)) {
    obstacle_grid_.clear();
    for (std::size_t i = 0; i < state.obstacles.size(); ++i)
      obstacle_grid_.add_point(static_cast<std::int32_t>(i), state.obstacles[i].centre_m, state.obstacles[i].radius_m);
    for (std::size_t i = 0; i < state.walls.size(); ++i)
      obstacle_grid_.add_segment(static_cast<std::int32_t>(i), state.walls[i].a_m, state.walls[i].b_m);
    obstacle_grid_.build();
    indexed_obstacles_ = state.obstacles;
    indexed_walls_ = state.walls;
  }

  object_grid_.clear();
  object_lookup_.clear();
  for (std::size_t i = 0; i < state.objects.size(); ++i) {
    const WorldObject& o = state.objects[i];
    object_lookup_.emplace_back(o.id, static_cast<std::uint32_t>(i));
    // Nobody sees what lies inside a container.
    if (o.inside < 0) object_grid_.add_point(static_cast<std::int32_t>(i), o.position_m, o.radius_m);
  }
  object_grid_.build();
  std::sort(object_lookup_.begin(), object_lookup_.end());

  if (history_.size() == history_.capacity() &&
      state.time_s - history_.time_s(history_.size() - 1) < required_span_s_ - kTimeTolerance_s)
    ++history_overruns_;
}

bool Sensors::same_statics(const WorldState& state) const {
  if (!obstacle_grid_.built() || state.obstacles.size() != indexed_obstacles_.size() ||
      state.walls.size() != indexed_walls_.size())
    return false;
  for (std::size_t i = 0; i < state.obstacles.size(); ++i) {
    const CircleObstacle& a = state.obstacles[i];
    const CircleObstacle& b = indexed_obstacles_[i];
    if (a.centre_m != b.centre_m || a.radius_m != b.radius_m) return false;
  }
  for (std::size_t i = 0; i < state.walls.size(); ++i)
    if (state.walls[i].a_m != indexed_walls_[i].a_m || state.walls[i].b_m != indexed_walls_[i].b_m) return false;
  return true;
}

bool Sensors::sense(const WorldState& state, std::int32_t robot_id, Perception& out, SenseScratch& scratch) const {
  if (!valid()) return false;
  const std::uint32_t slot = slot_of(robot_id);
  if (slot == kNoSlot) return false;
  // The index from the last update, checked; else look for the robot.
  const RobotBody* body = nullptr;
  const std::int32_t index = state_index_[slot];
  if (index >= 0 && static_cast<std::size_t>(index) < state.robots.size() &&
      state.robots[static_cast<std::size_t>(index)].id == robot_id) {
    body = &state.robots[static_cast<std::size_t>(index)];
  } else {
    for (const RobotBody& b : state.robots)
      if (b.id == robot_id) {
        body = &b;
        break;
      }
  }
  if (body == nullptr) return false;

  const SensorConfig& c = configs_[slot];
  const std::uint64_t when = time_key(state.tick, state.time_s);
  out.time_s = state.time_s;
  out.robot_id = robot_id;
  out.pose = body->pose;
  if (c.localization_noise_m > 0.0 || c.localization_heading_noise_rad > 0.0) {
    runtime::Rng rng(draw_key(keys_[slot], DrawPurpose::localization, 0, when));
    const Vec2 position_noise = standard_normal_pair(rng);
    const double heading_noise = standard_normal(rng);
    out.pose.position_m += c.localization_noise_m * position_noise;
    if (c.localization_heading_noise_rad > 0.0)
      out.pose.heading_rad = runtime::wrap_angle(out.pose.heading_rad + c.localization_heading_noise_rad * heading_noise);
  }
  out.speed_mps = body->speed_mps;
  out.steer_rad = body->steer_rad;

  const Vec2 own = body->pose.position_m;
  sense_obstacles(slot, own, when, out, scratch);
  if (c.teammate_source == runtime::TeammateSource::sensed)
    sense_sensed_teammates(state, slot, own, when, out, scratch);
  else
    sense_teammates(state, slot, own, out.pose.position_m, out, scratch);
  sense_objects(state, slot, own, when, out, scratch);

  out.holding_object_id = body->holding_object_id;
  out.holding_kind = runtime::Label{};
  if (body->holding_object_id >= 0) {
    const auto it = std::lower_bound(object_lookup_.begin(), object_lookup_.end(),
                                     std::pair{body->holding_object_id, std::uint32_t{0}});
    if (it != object_lookup_.end() && it->first == body->holding_object_id && it->second < state.objects.size())
      out.holding_kind = state.objects[it->second].kind;
  }
  return true;
}

void Sensors::sense_obstacles(std::size_t slot, const Vec2& own, std::uint64_t when, Perception& out,
                              SenseScratch& scratch) const {
  const SensorConfig& c = configs_[slot];
  const double range = c.obstacle_range_m;
  const double sigma = c.position_noise_m;
  auto& found = scratch.obstacles_;
  found.clear();

  // Circles and walls share one index (see update).
  obstacle_grid_.query(own, range, scratch.near_);
  for (const SpatialGrid::Entry& e : scratch.near_) {
    const auto index = static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.id));
    if (e.segment) {
      Vec2 offset = nearest_on_segment(e.a_m, e.b_m, own) - own;
      if (offset.norm() > range) continue;
      if (sigma > 0.0) offset += noise(sigma, draw_key(keys_[slot], DrawPurpose::wall, index, when));
      found.push_back({offset.norm(), (std::uint64_t{1} << 32) | index, {offset, 0.0}});
    } else {
      Vec2 offset = e.a_m - own;
      if (offset.norm() - e.radius_m > range) continue;
      if (sigma > 0.0) offset += noise(sigma, draw_key(keys_[slot], DrawPurpose::obstacle, index, when));
      found.push_back({offset.norm() - e.radius_m, index, {offset, e.radius_m}});
    }
  }

  std::sort(found.begin(), found.end(), [](const SenseScratch::Obstacle& a, const SenseScratch::Obstacle& b) {
    return a.key_m != b.key_m ? a.key_m < b.key_m : a.order < b.order;
  });
  out.obstacles.clear();
  for (const auto& f : found) out.obstacles.push_back(f.reading);
}

void Sensors::sense_teammates(const WorldState& state, std::size_t slot, const Vec2& own, const Vec2& perceived,
                              Perception& out, SenseScratch& scratch) const {
  out.teammates.clear();
  const SensorConfig& c = configs_[slot];
  if (c.teammate_drop_rate >= 1.0 || history_.size() == 0) return;  // nothing ever arrives

  // The newest record that has arrived by now, the same for every sender.
  const double now = state.time_s;
  const double arrived_by = now - c.teammate_delay_s + kTimeTolerance_s;
  std::size_t first_back = 0;
  while (first_back < history_.size() && history_.time_s(first_back) > arrived_by) ++first_back;
  if (first_back == history_.size()) return;

  // Who: unit mates, then others in range (or, with neither, everybody).
  auto& candidates = scratch.slots_;
  candidates.clear();
  const std::int32_t unit = units_[slot];
  const auto self = static_cast<std::uint32_t>(slot);
  if (unit >= 0)
    for (std::uint32_t k = unit_range_[slot].first; k < unit_range_[slot].second; ++k)
      if (unit_slots_[k] != self) candidates.push_back(unit_slots_[k]);
  const std::size_t unit_count = candidates.size();
  if (c.teammate_range_m > 0.0) {
    robot_grid_.query(own, c.teammate_range_m, scratch.near_);
    for (const SpatialGrid::Entry& e : scratch.near_) {
      const auto other = static_cast<std::uint32_t>(e.id);
      if (other == self || (unit >= 0 && units_[other] == unit)) continue;
      if ((e.a_m - own).norm() > c.teammate_range_m) continue;
      candidates.push_back(other);
    }
  } else if (unit < 0) {
    for (std::uint32_t other = 0; other < ids_.size(); ++other)
      if (other != self) candidates.push_back(other);
  }

  auto& found = scratch.teammates_;
  found.clear();
  const bool lossy = c.teammate_drop_rate > 0.0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::uint32_t other = candidates[k];
    if (!history_.sample(other, 0).present) continue;  // dead (or gone) now
    const auto sender = static_cast<std::uint64_t>(static_cast<std::uint32_t>(ids_[other]));
    for (std::size_t back = first_back; back < history_.size(); ++back) {
      const double age = now - history_.time_s(back);
      if (age > c.teammate_max_age_s + kTimeTolerance_s) break;
      const ReportSample& s = history_.sample(other, back);
      if (!s.present) {
        // No report was taken then. Losing none, a robot holds only the newest report
        // that has arrived; losing some, it holds the newest it received.
        if (!lossy) break;
        continue;
      }
      const std::uint64_t report = time_key(history_.tick(back), history_.time_s(back));
      if (lossy) {
        runtime::Rng rng(draw_key(keys_[slot], DrawPurpose::drop, sender, report));
        if (rng.uniform() < c.teammate_drop_rate) continue;  // lost: an older one may have arrived
      }
      runtime::TeammateReading reading;
      reading.id = ids_[other];
      Vec2 position = s.position_m;
      if (c.position_noise_m > 0.0)
        position += noise(c.position_noise_m, draw_key(keys_[slot], DrawPurpose::teammate, sender, report));
      reading.offset_m = position - perceived;
      reading.heading_rad = s.heading_rad;
      reading.speed_mps = s.speed_mps;
      reading.age_s = age;
      found.push_back({k >= unit_count, reading.offset_m.norm(), reading});
      break;
    }
  }

  std::sort(found.begin(), found.end(), [](const SenseScratch::Teammate& a, const SenseScratch::Teammate& b) {
    if (a.other_unit != b.other_unit) return b.other_unit;
    if (a.key_m != b.key_m) return a.key_m < b.key_m;
    return a.reading.id < b.reading.id;
  });
  for (const auto& f : found) out.teammates.push_back(f.reading);
}

void Sensors::sense_sensed_teammates(const WorldState& state, std::size_t slot, const Vec2& own, std::uint64_t when,
                                     Perception& out, SenseScratch& scratch) const {
  out.teammates.clear();
  const SensorConfig& c = configs_[slot];
  const std::int32_t unit = units_[slot];
  auto& found = scratch.teammates_;
  found.clear();
  // Robots are points in the index: widen the query by the largest body, then
  // measure each one's edge, as an obstacle's.
  robot_grid_.query(own, c.obstacle_range_m + largest_robot_radius_m_, scratch.near_);
  for (const SpatialGrid::Entry& e : scratch.near_) {
    const auto other = static_cast<std::size_t>(e.id);
    if (other == slot) continue;
    const std::int32_t index = state_index_[other];
    if (index < 0 || static_cast<std::size_t>(index) >= state.robots.size()) continue;
    const RobotBody& body = state.robots[static_cast<std::size_t>(index)];
    Vec2 offset = e.a_m - own;
    if (offset.norm() - body.radius_m > c.obstacle_range_m) continue;
    const auto seen = static_cast<std::uint64_t>(static_cast<std::uint32_t>(ids_[other]));
    if (c.position_noise_m > 0.0)
      offset += noise(c.position_noise_m, draw_key(keys_[slot], DrawPurpose::sensed_teammate, seen, when));
    runtime::TeammateReading reading;
    reading.id = ids_[other];
    reading.offset_m = offset;
    found.push_back({unit < 0 || units_[other] != unit, offset.norm(), reading});
  }
  std::sort(found.begin(), found.end(), [](const SenseScratch::Teammate& a, const SenseScratch::Teammate& b) {
    if (a.other_unit != b.other_unit) return b.other_unit;
    if (a.key_m != b.key_m) return a.key_m < b.key_m;
    return a.reading.id < b.reading.id;
  });
  for (const auto& f : found) out.teammates.push_back(f.reading);
}

void Sensors::sense_objects(const WorldState& state, std::size_t slot, const Vec2& own, std::uint64_t when,
                            Perception& out, SenseScratch& scratch) const {
  const SensorConfig& c = configs_[slot];
  const std::int32_t self = ids_[slot];
  auto& found = scratch.objects_;
  found.clear();
  object_grid_.query(own, c.object_range_m, scratch.near_);
  for (const SpatialGrid::Entry& e : scratch.near_) {
    const auto index = static_cast<std::size_t>(e.id);
    if (index >= state.objects.size()) continue;
    const WorldObject& o = state.objects[index];
    if (o.inside >= 0 || (o.carried_by >= 0 && o.carried_by != self)) continue;
    Vec2 offset = o.position_m - own;
    if (offset.norm() - o.radius_m > c.object_range_m) continue;
    if (c.position_noise_m > 0.0)
      offset += noise(c.position_noise_m,
                      draw_key(keys_[slot], DrawPurpose::object, static_cast<std::uint32_t>(o.id), when));
    runtime::ObjectReading reading;
    reading.id = o.id;
    reading.kind = o.kind;
    reading.colour = o.colour;
    reading.offset_m = offset;
    reading.radius_m = o.radius_m;
    found.push_back({offset.norm() - o.radius_m, reading});
  }
  std::sort(found.begin(), found.end(), [](const SenseScratch::Object& a, const SenseScratch::Object& b) {
    return a.key_m != b.key_m ? a.key_m < b.key_m : a.reading.id < b.reading.id;
  });
  out.objects.clear();
  for (const auto& f : found) out.objects.push_back(f.reading);
}

}  // namespace cohort::sim
