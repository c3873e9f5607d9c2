#include "cohort/sim/world/world.hpp"

#include "cohort/odl/scene.hpp"

#include "cohort/runtime/config_check.hpp"
#include "cohort/sim/sensors/spatial_grid.hpp"
#include "contact_counter.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <vector>

namespace cohort::sim {

bool validate(const WorldConfig& config, std::string* error) {
  runtime::ConfigCheck check("world", error);
  check.positive("physics_rate_hz", config.physics_rate_hz);
  check.at_least("velocity_iterations", config.velocity_iterations, 1.0);
  check.at_least("position_iterations", config.position_iterations, 1.0);
  check.non_negative("reach_m", config.reach_m);
  check.non_negative("opening_snap_m", config.opening_snap_m);
  return check.ok();
}

namespace {

using runtime::Vec2;

// Circle obstacles are in Box2D only while a robot is near (see World::Impl::hold).
// A robot holds every circle whose edge is within its radius + kHoldSlack_m +
// kStepReach_m of its anchor, and re-anchors where it is once it has moved more than
// kHoldSlack_m from it. Box2D moves a body at most b2_maxTranslation in a step (the
// position correction adds at most a few b2_maxLinearCorrection), so every circle it
// could touch in the coming step, or sweep past with continuous collision, is in
// Box2D, with its contact, before the step.
constexpr double kHoldSlack_m = 2.0;
constexpr double kStepReach_m = static_cast<double>(b2_maxTranslation) + 1.0;
constexpr double kHoldGridCell_m = 10.0;

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Vec2 from_b2(const b2Vec2& v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

std::string point_text(const Vec2& p) {
  return "(" + runtime::ConfigCheck::number(p.x()) + ", " + runtime::ConfigCheck::number(p.y()) + ")";
}

// One robot's simulation-side record, parallel to WorldState::robots.
struct Slot {
  VehicleKind kind = VehicleKind::holonomic;
  HolonomicModel holonomic;
  SynchroModel synchro;
  AckermannModel ackermann;
  VehicleState vehicle;
  runtime::Command command;
  bool action_pending = false;
  b2Body* body = nullptr;  // Null once dead.
  b2Vec2 set_velocity{0.0f, 0.0f};
  std::uint64_t non_finite_commands = 0;
  Vec2 anchor_m = Vec2::Zero();        // Where the held circles were chosen from.
  std::vector<std::uint32_t> held;     // Indices into WorldState::obstacles.
};

// A circle obstacle's Box2D side: its own static body while any robot holds it.
struct HeldCircle {
  b2Body* body = nullptr;
  std::uint32_t holders = 0;
};

double max_speed_of(const RobotSpec& spec) {
  switch (spec.vehicle) {
    case VehicleKind::holonomic: return spec.holonomic.max_speed_mps;
    case VehicleKind::synchro: return spec.synchro.max_speed_mps;
    case VehicleKind::ackermann: return spec.ackermann.max_speed_mps;
  }
  return 0.0;
}

bool validate_vehicle(const RobotSpec& spec, std::string* error) {
  switch (spec.vehicle) {
    case VehicleKind::holonomic: return validate(spec.holonomic, error);
    case VehicleKind::synchro: return validate(spec.synchro, error);
    case VehicleKind::ackermann: return validate(spec.ackermann, error);
  }
  return false;
}

// Finds a fixture that a circle would overlap.
class OverlapQuery final : public b2QueryCallback {
 public:
  OverlapQuery(const b2CircleShape& circle, const b2Transform& at) : circle_(circle), at_(at) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (b2TestOverlap(&circle_, 0, fixture->GetShape(), 0, at_, fixture->GetBody()->GetTransform())) {
      hit_ = fixture;
      return false;
    }
    return true;
  }
  b2Fixture* hit() const { return hit_; }

 private:
  const b2CircleShape& circle_;
  b2Transform at_;
  b2Fixture* hit_ = nullptr;
};

void mix(std::uint64_t* h, std::uint64_t word) {
  for (int i = 0; i < 8; ++i) {
    *h ^= (word >> (8 * i)) & 0xffU;
    *h *= 0x100000001b3ULL;
  }
}
void mix(std::uint64_t* h, double v) { mix(h, std::bit_cast<std::uint64_t>(v)); }

}  // namespace

struct World::Impl {
  explicit Impl(const WorldConfig& c)
      : config(c), dt_s(1.0 / c.physics_rate_hz), contacts(&state.robots), world(b2Vec2(0.0f, 0.0f)) {
    world.SetContactListener(&contacts);
    world.SetContinuousPhysics(c.continuous_physics);
    world.SetAllowSleeping(true);
  }

  WorldConfig config;
  double dt_s;
  WorldState state;
  std::vector<Slot> slots;                         // Parallel to state.robots.
  std::map<std::int32_t, std::size_t> slot_of_id;  // Ordered: no iteration-order effects.
  ContactCounter contacts;  // Before the b2World, which keeps a pointer to it.
  b2World world;
  b2Body* static_body = nullptr;  // StaticBodies::one_body (walls).
  std::uint64_t non_finite_commands = 0;
  std::vector<HeldCircle> circles;  // Parallel to state.obstacles.
  SpatialGrid circle_grid{SpatialGridConfig{kHoldGridCell_m}};
  std::vector<SpatialGrid::Entry> near;  // Scratch for circle_grid queries.
  std::vector<std::uint32_t> new_held;   // Scratch for hold().

  std::size_t find(std::int32_t id) const {
    if (id >= 0 && static_cast<std::size_t>(id) < state.robots.size() &&
        state.robots[static_cast<std::size_t>(id)].id == id)
      return static_cast<std::size_t>(id);  // The usual case: ids 0..n-1 added in order.
    const auto it = slot_of_id.find(id);
    return it == slot_of_id.end() ? state.robots.size() : it->second;
  }

  b2Body* body_for_static_shape() {
    if (config.static_bodies == StaticBodies::one_body && static_body) return static_body;
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* body = world.CreateBody(&def);
    if (config.static_bodies == StaticBodies::one_body) static_body = body;
    return body;
  }

  // Keeping 16,000 circles of a field in Box2D's one broad-phase tree for 10,000
  // robots makes every proxy query of a moving robot walk a tree more than twice the
  // size, out of cache; holding only the circles near robots keeps it to the robots
  // and a few circles each (docs/performance.md). Contacts only begin when shapes
  // touch, so a circle put in before any robot can reach it behaves as one that was
  // always there.
  void acquire_circle(std::uint32_t index) {
    HeldCircle& c = circles[index];
    if (c.holders++ > 0) return;
    const CircleObstacle& o = state.obstacles[index];
    b2BodyDef def;
    def.type = b2_staticBody;
    c.body = world.CreateBody(&def);
    b2CircleShape shape;
    shape.m_p = to_b2(o.centre_m);
    shape.m_radius = static_cast<float>(o.radius_m);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = 0.0f;
    fd.density = 0.0f;
    c.body->CreateFixture(&fd);
  }

  void release_circle(std::uint32_t index) {
    HeldCircle& c = circles[index];
    if (--c.holders > 0) return;
    world.DestroyBody(c.body);
    c.body = nullptr;
  }

  void release(std::vector<std::uint32_t>& held) {
    for (const std::uint32_t index : held) release_circle(index);
    held.clear();
  }

  // Makes `held` the circles within reach of a robot of `radius_m` anchored at `at`:
  // the new ones are put in Box2D before the old ones are let go, so a circle in both
  // stays. Order: the grid's, then index -- the same in every run.
  void hold(std::vector<std::uint32_t>& held, const Vec2& at, double radius_m) {
    new_held.clear();
    if (!circles.empty()) {
      const double reach = radius_m + kHoldSlack_m + kStepReach_m;
      circle_grid.query(at, reach, near);
      for (const SpatialGrid::Entry& e : near)
        if ((e.a_m - at).norm() - e.radius_m <= reach) new_held.push_back(static_cast<std::uint32_t>(e.id));
    }
    for (const std::uint32_t index : new_held) acquire_circle(index);
    release(held);
    held.swap(new_held);
  }

  void hold_near(std::size_t i) {
    Slot& s = slots[i];
    s.anchor_m = s.vehicle.pose.position_m;
    hold(s.held, s.anchor_m, state.robots[i].radius_m);
  }

  void index_circles() {
    circles.resize(state.obstacles.size());
    circle_grid.clear();
    for (std::size_t i = 0; i < state.obstacles.size(); ++i)
      circle_grid.add_point(static_cast<std::int32_t>(i), state.obstacles[i].centre_m, state.obstacles[i].radius_m);
    circle_grid.build();
  }

  void add_static_wall(const WallSegment& w) {
    b2EdgeShape shape;
    shape.SetTwoSided(to_b2(w.a_m), to_b2(w.b_m));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = 0.0f;
    fd.density = 0.0f;
    body_for_static_shape()->CreateFixture(&fd);
  }

  // The object a pick-up takes: the named one, or the nearest, if free and in reach.
  std::int32_t pick_target(const RobotBody& robot, std::int32_t wanted) const {
    std::int32_t best = -1;
    double best_gap = 0.0;
    for (const WorldObject& o : state.objects) {
      if (!o.movable || o.carried_by >= 0 || o.inside >= 0) continue;
      if (wanted >= 0 && o.id != wanted) continue;
      const double gap = (o.position_m - robot.pose.position_m).norm() - o.radius_m - robot.radius_m;
      if (gap > config.reach_m) continue;
      if (best < 0 || gap < best_gap) {
        best = o.id;
        best_gap = gap;
      }
    }
    return best;
  }

  void drop(RobotBody& robot) {
    if (robot.holding_object_id < 0) return;
    WorldObject& held = state.objects[static_cast<std::size_t>(robot.holding_object_id)];
    held.carried_by = -1;
    held.position_m = robot.pose.position_m;
    double best_distance = 0.0;
    for (const WorldObject& c : state.objects) {
      if (!c.container) continue;
      const double d = (c.position_m - held.position_m).norm();
      if (d <= c.radius_m && (held.inside < 0 || d < best_distance)) {
        held.inside = c.id;
        best_distance = d;
      }
    }
    robot.holding_object_id = -1;
  }

  void act(std::size_t i) {
    RobotBody& robot = state.robots[i];
    const runtime::Command& c = slots[i].command;
    if (c.action == runtime::Action::pick_up) {
      if (robot.holding_object_id >= 0) return;
      const std::int32_t target = pick_target(robot, c.action_object_id);
      if (target < 0) return;
      state.objects[static_cast<std::size_t>(target)].carried_by = robot.id;
      robot.holding_object_id = target;
    } else if (c.action == runtime::Action::drop) {
      drop(robot);
    }
  }

  void write_robot(std::size_t i) {
    const Slot& s = slots[i];
    RobotBody& r = state.robots[i];
    r.pose = s.vehicle.pose;
    r.velocity_mps = s.vehicle.velocity_mps;
    r.speed_mps = s.vehicle.speed_mps;
    r.steer_rad = s.vehicle.steer_rad;
  }

  void carry_objects() {
    for (WorldObject& o : state.objects)
      if (o.carried_by >= 0) o.position_m = state.robots[find(o.carried_by)].pose.position_m;
  }
};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

std::unique_ptr<World> World::create(const odl::Overlay& overlay, const WorldConfig& config, std::string* error) {
  if (!validate(config, error)) return nullptr;
  odl::OverlayScene scene;
  if (!odl::build_overlay_scene(overlay, {config.opening_snap_m, config.solid_boundaries}, &scene, error)) return nullptr;
  auto impl = std::make_unique<Impl>(config);
  WorldState& s = impl->state;
  s.area_min_m = scene.area_min_m;
  s.area_max_m = scene.area_max_m;
  s.obstacles = std::move(scene.obstacles);
  s.walls = std::move(scene.walls);
  s.objects = std::move(scene.objects);
  impl->index_circles();
  for (const WallSegment& w : s.walls) impl->add_static_wall(w);
  return std::unique_ptr<World>(new World(std::move(impl)));
}

const WorldConfig& World::config() const { return impl_->config; }
double World::dt_s() const { return impl_->dt_s; }

bool World::add_obstacles(std::span<const CircleObstacle> obstacles, std::string* error) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const CircleObstacle& o = obstacles[i];
    const std::string owner = "obstacles[" + std::to_string(i) + "]";
    runtime::ConfigCheck check(owner, error);
    check.finite("centre_m.x", o.centre_m.x());
    check.finite("centre_m.y", o.centre_m.y());
    check.positive("radius_m", o.radius_m);
    if (!check.ok()) return false;
  }
  Impl& w = *impl_;
  w.state.obstacles.insert(w.state.obstacles.end(), obstacles.begin(), obstacles.end());
  w.index_circles();
  // Robots already in the world take up the new circles near them.
  for (std::size_t i = 0; i < w.slots.size(); ++i)
    if (w.slots[i].body) w.hold_near(i);
  return true;
}

bool World::add_robot(const RobotSpec& spec, std::string* error) {
  Impl& w = *impl_;
  const std::string owner = "robot[" + std::to_string(spec.id) + "]";
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (spec.id < 0) return fail("robot.id = " + std::to_string(spec.id) + ": must be >= 0");
  if (w.find(spec.id) < w.state.robots.size())
    return fail(owner + ".id = " + std::to_string(spec.id) + ": already in the world");
  {
    runtime::ConfigCheck check(owner, error);
    check.positive("radius_m", spec.radius_m);
    check.finite("start.position_m.x", spec.start.position_m.x());
    check.finite("start.position_m.y", spec.start.position_m.y());
    check.finite("start.heading_rad", spec.start.heading_rad);
    if (!check.ok()) return false;
  }
  std::string vehicle_error;
  if (!validate_vehicle(spec, &vehicle_error)) return fail(owner + ": " + vehicle_error);
  const double max_step_m = static_cast<double>(b2_maxTranslation);
  const double top_speed = max_speed_of(spec);
  if (top_speed * w.dt_s > max_step_m) {
    const char* kind = spec.vehicle == VehicleKind::holonomic ? "holonomic"
                       : spec.vehicle == VehicleKind::synchro ? "synchro"
                                                              : "ackermann";
    return fail(owner + ": " + kind + ".max_speed_mps = " + runtime::ConfigCheck::number(top_speed) + ": must be at most " +
                runtime::ConfigCheck::number(max_step_m / w.dt_s) + " (Box2D moves a body at most " +
                runtime::ConfigCheck::number(max_step_m) + " m per step at " +
                runtime::ConfigCheck::number(w.config.physics_rate_hz) + " Hz)");
  }

  b2CircleShape circle;
  circle.m_radius = static_cast<float>(spec.radius_m);
  const b2Transform at(to_b2(spec.start.position_m), b2Rot(0.0f));
  // The circles near the start go into Box2D first: the overlap test sees them, and
  // the robot holds them from its first step.
  Slot slot;
  slot.anchor_m = from_b2(at.p);
  w.hold(slot.held, slot.anchor_m, spec.radius_m);
  b2AABB box;
  circle.ComputeAABB(&box, at, 0);
  OverlapQuery query(circle, at);
  w.world.QueryAABB(&query, box);
  if (b2Fixture* hit = query.hit()) {
    std::string what;
    const std::uintptr_t other = hit->GetUserData().pointer;
    if (other != 0) {
      const RobotBody& r = w.state.robots[other - 1];
      what = "robot " + std::to_string(r.id) + " at " + point_text(r.pose.position_m);
    } else if (hit->GetType() == b2Shape::e_circle) {
      const auto* c = static_cast<const b2CircleShape*>(hit->GetShape());
      what = "an obstacle at " + point_text(from_b2(c->m_p)) + " radius " +
             runtime::ConfigCheck::number(static_cast<double>(c->m_radius));
    } else {
      const auto* e = static_cast<const b2EdgeShape*>(hit->GetShape());
      what = "a wall from " + point_text(from_b2(e->m_vertex1)) + " to " + point_text(from_b2(e->m_vertex2));
    }
    w.release(slot.held);
    return fail(owner + ": start " + point_text(spec.start.position_m) + " radius " +
                runtime::ConfigCheck::number(spec.radius_m) + " overlaps " + what);
  }

  const std::size_t index = w.state.robots.size();
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = at.p;
  def.fixedRotation = true;  // Headings belong to the vehicle models; bodies only translate.
  def.userData.pointer = index + 1;
  b2Body* body = w.world.CreateBody(&def);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.userData.pointer = index + 1;
  body->CreateFixture(&fd);

  slot.kind = spec.vehicle;
  slot.holonomic = HolonomicModel(spec.holonomic);
  slot.synchro = SynchroModel(spec.synchro);
  slot.ackermann = AckermannModel(spec.ackermann);
  slot.vehicle.pose = spec.start;
  slot.vehicle.pose.heading_rad = runtime::wrap_angle(spec.start.heading_rad);
  slot.vehicle.pose.position_m = from_b2(at.p);
  slot.body = body;
  if (spec.vehicle == VehicleKind::ackermann) slot.command.mode = runtime::CommandMode::steer_speed;
  w.slots.push_back(std::move(slot));

  RobotBody robot;
  robot.id = spec.id;
  robot.vehicle = spec.vehicle;
  robot.radius_m = spec.radius_m;
  w.state.robots.push_back(robot);
  w.slot_of_id[spec.id] = index;
  w.write_robot(index);
  return true;
}

bool World::remove_robot(std::int32_t id) {
  Impl& w = *impl_;
  const std::size_t i = w.find(id);
  if (i >= w.state.robots.size() || !w.state.robots[i].alive) return false;
  RobotBody& robot = w.state.robots[i];
  w.drop(robot);
  w.world.DestroyBody(w.slots[i].body);
  w.slots[i].body = nullptr;
  w.release(w.slots[i].held);
  robot.alive = false;
  robot.velocity_mps = Vec2::Zero();
  robot.speed_mps = 0.0;
  return true;
}

bool World::set_command(std::int32_t id, const runtime::Command& command) {
  Impl& w = *impl_;
  const std::size_t i = w.find(id);
  if (i >= w.state.robots.size() || !w.state.robots[i].alive) return false;
  Slot& s = w.slots[i];
  w.state.robots[i].fsa_state = command.fsa_state;
  w.state.robots[i].fsa_state_name = command.fsa_state_name;
  const bool finite = command.mode == runtime::CommandMode::velocity
                          ? runtime::is_finite(command.velocity_mps)
                          : (std::isfinite(command.steer_rad) && std::isfinite(command.speed_mps));
  if (finite) {
    s.command = command;
  } else {
    s.command = runtime::Command{};
    s.command.mode = command.mode;
    ++s.non_finite_commands;
    ++w.non_finite_commands;
  }
  s.action_pending = s.command.action != runtime::Action::none;
  return true;
}

void World::step() {
  Impl& w = *impl_;
  const double dt = w.dt_s;
  const std::size_t n = w.slots.size();
  for (std::size_t i = 0; i < n; ++i) {
    Slot& s = w.slots[i];
    if (!s.body) continue;
    if ((s.vehicle.pose.position_m - s.anchor_m).squaredNorm() > kHoldSlack_m * kHoldSlack_m) w.hold_near(i);
    if (s.action_pending) {
      w.act(i);
      s.action_pending = false;
    }
    switch (s.kind) {
      case VehicleKind::holonomic: s.vehicle = s.holonomic.step(s.vehicle, s.command, dt); break;
      case VehicleKind::synchro: s.vehicle = s.synchro.step(s.vehicle, s.command, dt); break;
      case VehicleKind::ackermann: s.vehicle = s.ackermann.step(s.vehicle, s.command, dt); break;
    }
    s.set_velocity = to_b2(s.vehicle.velocity_mps);
    s.body->SetLinearVelocity(s.set_velocity);
  }

  w.world.Step(static_cast<float>(dt), w.config.velocity_iterations, w.config.position_iterations);

  for (std::size_t i = 0; i < n; ++i) {
    Slot& s = w.slots[i];
    if (!s.body) continue;
    s.vehicle.pose.position_m = from_b2(s.body->GetPosition());
    const b2Vec2 v = s.body->GetLinearVelocity();
    if (v.x != s.set_velocity.x || v.y != s.set_velocity.y) {
      // A contact changed the velocity: the vehicle moves as its body did.
      const Vec2 actual = from_b2(v);
      const Vec2 wanted = from_b2(s.set_velocity);
      if (s.kind == VehicleKind::holonomic) {
        s.vehicle.speed_mps = actual.norm();
      } else {
        const double wanted_sq = wanted.squaredNorm();
        const double kept = wanted_sq > 0.0 ? std::clamp(actual.dot(wanted) / wanted_sq, 0.0, 1.0) : 0.0;
        s.vehicle.speed_mps *= kept;
      }
      s.vehicle.velocity_mps = actual;
    }
    w.write_robot(i);
  }
  w.carry_objects();
  ++w.state.tick;
  w.state.time_s = static_cast<double>(w.state.tick) * dt;
}

const WorldState& World::state() const { return impl_->state; }

std::uint64_t World::hash() const {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const RobotBody& r : impl_->state.robots) {
    mix(&h, r.pose.position_m.x());
    mix(&h, r.pose.position_m.y());
    mix(&h, r.pose.heading_rad);
    mix(&h, r.velocity_mps.x());
    mix(&h, r.velocity_mps.y());
    mix(&h, r.obstacle_collisions);
    mix(&h, r.robot_collisions);
  }
  for (const WorldObject& o : impl_->state.objects) {
    mix(&h, o.position_m.x());
    mix(&h, o.position_m.y());
  }
  return h;
}

const RobotBody* World::robot(std::int32_t id) const {
  const std::size_t i = impl_->find(id);
  return i < impl_->state.robots.size() ? &impl_->state.robots[i] : nullptr;
}

const VehicleState* World::vehicle_state(std::int32_t id) const {
  const std::size_t i = impl_->find(id);
  return i < impl_->slots.size() ? &impl_->slots[i].vehicle : nullptr;
}

std::uint64_t World::robot_collisions() const { return impl_->contacts.robot_collisions(); }
std::uint64_t World::obstacle_collisions() const { return impl_->contacts.obstacle_collisions(); }
std::uint64_t World::non_finite_commands() const { return impl_->non_finite_commands; }
std::uint64_t World::non_finite_commands(std::int32_t id) const {
  const std::size_t i = impl_->find(id);
  return i < impl_->slots.size() ? impl_->slots[i].non_finite_commands : 0;
}

}  // namespace cohort::sim
