#include "cohort/sim/server/simulation.hpp"

#include "cohort/sim/sensors/sensors.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace cohort::sim {
namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::uint64_t fnv_mix(std::uint64_t h, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) {
    h ^= (value >> (8 * i)) & 0xffu;
    h *= kFnvPrime;
  }
  return h;
}

}  // namespace

Simulation::~Simulation() = default;

std::unique_ptr<Simulation> Simulation::create(const odl::Overlay& overlay, const SimulationConfig& config,
                                               std::string* error) {
  auto fail = [&](std::string message) -> std::unique_ptr<Simulation> {
    if (error) *error = std::move(message);
    return nullptr;
  };
  if (!(config.control_rate_hz > 0.0) || !std::isfinite(config.control_rate_hz))
    return fail("simulation.control_rate_hz = " + std::to_string(config.control_rate_hz) + ": must be > 0");
  const double ratio = config.world.physics_rate_hz / config.control_rate_hz;
  if (!(ratio >= 1.0) || std::fabs(ratio - std::round(ratio)) > 1e-9)
    return fail("simulation: physics rate " + std::to_string(config.world.physics_rate_hz) +
                " Hz must be a whole multiple of the control rate " + std::to_string(config.control_rate_hz) + " Hz");
  if (config.record_every_ticks == 0) return fail("simulation.record_every_ticks = 0: must be >= 1");

  std::unique_ptr<Simulation> sim(new Simulation());
  sim->config_ = config;
  sim->physics_steps_per_tick_ = static_cast<int>(std::lround(ratio));
  sim->world_ = World::create(overlay, config.world, error);
  if (!sim->world_) return nullptr;
  if (config.obstacle_field) {
    std::string why;
    if (!validate(*config.obstacle_field, &why)) return fail(why);
    const auto field = make_obstacle_field(*config.obstacle_field);
    if (!sim->world_->add_obstacles(field, error)) return nullptr;
  }
  std::vector<RobotSensorSetup> setups;
  if (!config.robot_units.empty() && config.robot_units.size() != config.robots.size())
    return fail("simulation: " + std::to_string(config.robot_units.size()) + " units given for " +
                std::to_string(config.robots.size()) + " robots");
  for (std::size_t i = 0; i < config.robots.size(); ++i) {
    const auto& spec = config.robots[i];
    if (!sim->world_->add_robot(spec, error)) return nullptr;
    const auto slot = static_cast<std::size_t>(spec.id);
    if (sim->index_of_id_.size() <= slot) sim->index_of_id_.resize(slot + 1, -1);
    sim->index_of_id_[slot] = static_cast<std::int32_t>(i);
    sim->ids_.push_back(spec.id);
    setups.push_back({spec.id, config.robot_units.empty() ? 0 : config.robot_units[i], config.sensor});
  }
  SensorsConfig sensors_config;
  sensors_config.update_rate_hz = config.control_rate_hz;
  sim->sensors_ = std::make_unique<Sensors>(sensors_config, setups);
  if (!sim->sensors_->valid()) return fail(sim->sensors_->config_error());
  sim->missions_.assign(sim->ids_.size(), config.mission);
  sim->teleop_.assign(sim->ids_.size(), runtime::Teleautonomy{});

  render::RunRecordConfig record_config;
  record_config.sample_every_ticks = config.record_every_ticks;
  sim->record_ = render::RunRecord(record_config);
  sim->record_.set_overlay(overlay);
  sim->record_.set_mission_name(config.mission_name.empty() ? overlay.scenario : config.mission_name);
  sim->record_.start(sim->world_->state());
  sim->sensors_->update(sim->world_->state());
  // The hash starts from the static scene, so a different obstacle field shows at once.
  std::uint64_t h = kFnvOffset;
  for (const auto& o : sim->world_->state().obstacles) {
    h = fnv_mix(h, std::bit_cast<std::uint64_t>(o.centre_m.x()));
    h = fnv_mix(h, std::bit_cast<std::uint64_t>(o.centre_m.y()));
    h = fnv_mix(h, std::bit_cast<std::uint64_t>(o.radius_m));
  }
  sim->metrics_.trajectory_hash = fnv_mix(h, sim->world_->hash());
  sim->measure();
  return sim;
}

bool Simulation::alive(std::int32_t id) const {
  const RobotBody* body = world_->robot(id);
  return body != nullptr && body->alive;
}

std::int32_t Simulation::position_of(std::int32_t id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= index_of_id_.size()) return -1;
  return index_of_id_[static_cast<std::size_t>(id)];
}

bool Simulation::sense(std::int32_t id, runtime::Perception& out) {
  const std::int32_t i = position_of(id);
  if (i < 0 || !alive(id)) return false;
  if (!sensors_->sense(world_->state(), id, out)) return false;
  out.mission = missions_[static_cast<std::size_t>(i)];
  out.teleop = teleop_[static_cast<std::size_t>(i)];
  return true;
}

void Simulation::set_command(std::int32_t id, const runtime::Command& command) { world_->set_command(id, command); }

void Simulation::set_mission(std::int32_t id, const runtime::MissionStep& step) {
  const std::int32_t i = position_of(id);
  if (i >= 0) missions_[static_cast<std::size_t>(i)] = step;
}

void Simulation::set_teleautonomy(const runtime::Teleautonomy& input) {
  std::fill(teleop_.begin(), teleop_.end(), input);
}

void Simulation::set_teleautonomy(std::int32_t id, const runtime::Teleautonomy& input) {
  const std::int32_t i = position_of(id);
  if (i >= 0) teleop_[static_cast<std::size_t>(i)] = input;
}

void Simulation::set_teammate_source(std::int32_t id, runtime::TeammateSource source) {
  sensors_->set_teammate_source(id, source);
}

runtime::TeammateSource Simulation::teammate_source(std::int32_t id) const {
  const SensorConfig* c = sensors_->config_of(id);
  return c != nullptr ? c->teammate_source : runtime::TeammateSource::reported;
}

void Simulation::remove_robot(std::int32_t id) { world_->remove_robot(id); }

const WorldState& Simulation::state() const { return world_->state(); }

void Simulation::advance() {
  for (int k = 0; k < physics_steps_per_tick_; ++k) world_->step();
  const WorldState& s = world_->state();
  sensors_->update(s);
  ++metrics_.ticks;
  if (metrics_.ticks % config_.record_every_ticks == 0) record_.record(s);
  metrics_.trajectory_hash = fnv_mix(metrics_.trajectory_hash, world_->hash());
  measure();
}

void Simulation::finish() { record_.finish(world_->state()); }

// Arrivals and formation error from the true state: each robot's station is where
// detect-formation-position puts it when every member of its unit is seen where it
// truly is, with the heading from the unit's mean position to its goal. O(n x unit).
void Simulation::measure() {
  const WorldState& s = world_->state();
  metrics_.time_s = s.time_s;
  metrics_.robot_collisions = world_->robot_collisions();
  metrics_.obstacle_collisions = world_->obstacle_collisions();
  metrics_.robots_alive = 0;
  metrics_.robots_arrived = 0;
  const double arrival = config_.arrival_radius_m > 0.0 ? config_.arrival_radius_m : 2.0 * config_.formation.spacing_m;
  auto body_of = [&](std::int32_t id) -> const RobotBody* {
    if (id < 0 || static_cast<std::size_t>(id) >= index_of_id_.size() || index_of_id_[id] < 0) return nullptr;
    const RobotBody& b = s.robots[static_cast<std::size_t>(index_of_id_[id])];
    return b.alive ? &b : nullptr;
  };
  bool all_arrived = true;
  bool any_goal = false;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    const RobotBody* r = body_of(ids_[i]);
    if (r == nullptr) continue;
    ++metrics_.robots_alive;
    const runtime::MissionStep& step = missions_[i];
    any_goal = any_goal || step.has_goal;
    const bool arrived = step.has_goal && (r->pose.position_m - step.goal_m).norm() <= arrival;
    if (arrived) ++metrics_.robots_arrived;
    all_arrived = all_arrived && arrived;
    if (!mission::moves_unit(step.command) || step.formation == runtime::FormationShape::none || arrived || !step.has_goal)
      continue;
    truth_.robot_id = r->id;
    truth_.pose = r->pose;
    truth_.teammates.clear();
    Vec2 mean = Vec2::Zero();
    std::size_t seen = 0;
    for (auto member : step.unit_members) {
      const RobotBody* m = body_of(member);
      if (m == nullptr) continue;
      mean += m->pose.position_m;
      ++seen;
      if (member == r->id) continue;
      runtime::TeammateReading t;
      t.id = member;
      t.offset_m = m->pose.position_m - r->pose.position_m;
      truth_.teammates.push_back(t);
    }
    if (seen == 0) continue;
    mean /= static_cast<double>(seen);
    runtime::FormationConfig formation = config_.formation;
    formation.shape = step.formation;
    formation.reference = step.reference;
    const std::span<const std::int32_t> members(step.unit_members.begin(), step.unit_members.size());
    const auto f =
        runtime::detect_formation_position(formation, members, truth_, runtime::direction_of(step.goal_m - mean));
    if (!f.has_station) continue;
    const double e = (f.station_m - r->pose.position_m).norm();
    formation_error_sum_m_ += e;
    ++metrics_.formation_samples;
    if (e > formation.slop_m) ++metrics_.out_of_formation_samples;
    metrics_.max_formation_error_m = std::max(metrics_.max_formation_error_m, e);
  }
  if (metrics_.formation_samples > 0)
    metrics_.mean_formation_error_m = formation_error_sum_m_ / static_cast<double>(metrics_.formation_samples);
  if (any_goal && all_arrived && metrics_.robots_alive > 0 && metrics_.first_all_arrived_s < 0.0)
    metrics_.first_all_arrived_s = s.time_s;
}

}  // namespace cohort::sim
