#pragma once
/// The simulated world: static obstacles and walls from an ODL overlay (plus any
/// random field), detectable and pickable objects, and robots as Box2D circle bodies
/// moved by their vehicle models. step() advances it by one fixed physics step and
/// rewrites the WorldState that sensors, recorders and pictures read. Box2D stays
/// behind this interface (no Box2D header is included here).

#include "cohort/runtime/command.hpp"
#include "cohort/odl/overlay.hpp"
#include "cohort/sim/world/robot_spec.hpp"
#include "cohort/sim/world/vehicle_state.hpp"
#include "cohort/sim/world_state.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace cohort::sim {

/// How the walls are held in Box2D. Measured with 1,000 to 10,000 static shapes and
/// 10,000 robots (docs/simulator.md): equal up to a few thousand, one body carrying
/// every fixture 8-16 % faster at 10,000 (Box2D's solver walks and sizes its scratch
/// by the body count), so it is the default; one body each is kept for re-measuring.
/// Circle obstacles are not affected: each is in Box2D, as a static body of its own,
/// only while a robot is near it (see World::step).
enum class StaticBodies : std::uint8_t { one_body, body_per_shape };

struct WorldConfig {
  double physics_rate_hz = 20.0;  ///< Physics steps per simulated second; dt = 1 / rate.
  int velocity_iterations = 8;    ///< Box2D contact solver iterations, fixed every step.
  int position_iterations = 3;
  /// Pick-up reach: the gap between the robot's edge and the object's edge.
  double reach_m = 0.5;
  /// A GAP or DOOR whose two points both lie within this of a wall's line cuts the
  /// wall along its own span (a door drawn on the wall); otherwise it cuts where its
  /// segment crosses the wall.
  double opening_snap_m = 0.1;
  /// Box2D continuous collision of robots against static shapes (no tunnelling
  /// through thin walls at speed).
  bool continuous_physics = true;
  /// BOUNDARY polylines are walls (rooms drawn as boundaries, streets between
  /// buildings). False: a boundary is a control measure, drawn but not solid, as in
  /// MissionLab's simulator (democ's units cross theirs at Split); mlab's default.
  bool solid_boundaries = true;
  StaticBodies static_bodies = StaticBodies::one_body;
};

/// physics_rate_hz finite and > 0; iterations >= 1; reach_m and opening_snap_m
/// finite and >= 0. Messages name "world.<param> = <value>".
bool validate(const WorldConfig& config, std::string* error);

class World {
 public:
  /// A world holding `overlay`'s solid and detectable measures:
  /// - the area: MISSION-AREA w h as (0, 0)-(w, h); without it, the bounding box of
  ///   every measure (points, and circles with their radii); an empty overlay gives
  ///   (0, 0)-(0, 0);
  /// - OBSTACLE: a static circle; OBJECT FIXED: a static circle and an object of kind
  ///   "object" with its colour; OBJECT MOVABLE: a pickable "object"; OBJECT
  ///   CONTAINER: a "container"; BASKET: a "basket" (both take dropped objects);
  ///   ATTRACTOR: a pickable "attractor". Objects other than FIXED ones are not solid;
  /// - BOUNDARY (when solid_boundaries) and WALL polylines, ROOM closed polygons, the two sides of each
  ///   HALLWAY (its centre line offset by +-width/2): static wall segments, from which
  ///   every GAP and DOOR cuts an opening (its width if given, else its two points'
  ///   span), centred where it crosses a wall segment (see opening_snap_m).
  /// Other measures (PP, AA, ...) are not part of the physics. Returns null with
  /// `error` set for an invalid config ("world.<param> = ...") or a measure that
  /// cannot be built ("file:line:col: error: OBSTACLE needs a radius > 0 (got -1)").
  static std::unique_ptr<World> create(const odl::Overlay& overlay, const WorldConfig& config, std::string* error);

  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldConfig& config() const;
  /// The physics step, 1 / physics_rate_hz.
  double dt_s() const;

  /// Adds static circles (e.g. make_obstacle_field's). Each radius must be finite and
  /// > 0 and each centre finite; otherwise nothing is added and false is returned
  /// with `error` set ("obstacles[3].radius_m = 0: must be > 0").
  bool add_obstacles(std::span<const CircleObstacle> obstacles, std::string* error = nullptr);

  /// Adds a robot. Refused (false, `error` set, nothing added) when the id is
  /// negative or already used, the radius is not > 0, the start pose is not finite,
  /// the vehicle's config is invalid, its top speed would move it more than Box2D's
  /// 2 m limit in one step, or the body would overlap an obstacle, a wall or another
  /// live robot.
  bool add_robot(const RobotSpec& spec, std::string* error);

  /// Marks the robot dead and removes its body (what it carried is dropped where it
  /// is). False when the id is unknown or already dead.
  bool remove_robot(std::int32_t id);

  /// Latches `command` for the robot until the next call. A command whose used
  /// fields (velocity_mps in velocity mode; steer_rad and speed_mps in steer-speed
  /// mode) are not finite is replaced by stop (the same mode, zeros) and counted.
  /// An action (pick_up, drop) is performed once, at the next step. False when the
  /// id is unknown or dead.
  bool set_command(std::int32_t id, const runtime::Command& command);

  /// One physics step: each live robot's pending action, then its vehicle model turns
  /// its latched command into a velocity set on its body; Box2D steps with the fixed
  /// iterations; contacts that begin are counted; WorldState is rewritten. O(robots)
  /// plus Box2D's broad phase; no allocation in this code once every robot has held
  /// its busiest neighbourhood.
  ///
  /// Circle obstacles are in Box2D only near robots: each robot holds the circles
  /// whose edge is within its radius + 5 m of where it last re-anchored, and
  /// re-anchors once it is 2 m from there, before Box2D steps. Box2D moves a body at
  /// most 2 m a step, so every circle a robot could touch (or sweep past with
  /// continuous collision) is in Box2D before it could. Contacts begin only when
  /// shapes touch, so the same contacts begin at the same steps as with every circle
  /// always there (only the order Box2D solves contacts found in the same step may
  /// differ), and Box2D's broad-phase tree holds the robots and a few circles each
  /// instead of the whole field. Which circles are held, and when, follows from the
  /// robots' positions alone, in robot order: the same in every run of the same scene.
  void step();

  /// The state after the last step (or after the last add/remove).
  const WorldState& state() const;

  /// FNV-1a (64-bit) over the bit patterns of every robot's pose (x, y, heading),
  /// velocity (x, y) and collision counters (obstacle, robot), in order, then every
  /// object's position (x, y). Equal states hash equal; for determinism tests.
  std::uint64_t hash() const;

  /// The robot's body as last written, or null for an unknown id.
  const RobotBody* robot(std::int32_t id) const;
  /// The robot's vehicle state (throttle, brake, turn rate, ...), or null.
  const VehicleState* vehicle_state(std::int32_t id) const;

  /// Robot-robot contacts begun, each pair once (each robot's own counter also rises).
  std::uint64_t robot_collisions() const;
  /// Robot-obstacle and robot-wall contacts begun (per fixture: a robot that meets two
  /// wall segments at a corner counts two).
  std::uint64_t obstacle_collisions() const;
  /// Commands replaced by stop because a used field was not finite, all robots.
  std::uint64_t non_finite_commands() const;
  /// The same for one robot (0 for an unknown id).
  std::uint64_t non_finite_commands(std::int32_t id) const;

 private:
  struct Impl;
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::sim
