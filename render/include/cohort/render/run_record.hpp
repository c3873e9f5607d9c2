#pragma once
/// What a simulated run leaves behind to be drawn: the overlay, the world's static
/// obstacles and walls, the objects at the end, and each robot's decimated trail.
/// Plain data filled from WorldState; it knows nothing of Box2D or cairo.

#include "cohort/odl/overlay.hpp"
#include "cohort/render/world_state.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::render {

/// One recorded pose of a robot.
struct TrailSample {
  double time_s = 0.0;             ///< World time of the sample, s.
  Vec2 position_m = Vec2::Zero();  ///< World frame, m.
  double heading_rad = 0.0;        ///< CCW from +x (east).
};

/// Everything recorded about one robot.
struct RobotTrack {
  std::int32_t id = -1;                   ///< RobotBody::id.
  std::string name;                       ///< Shown in the legend; "robot <id>" unless named.
  double radius_m = 0.5;                  ///< Body radius, from the first state it was seen in.
  std::vector<TrailSample> trail;         ///< In time order.
  bool alive = true;                      ///< As last recorded; false when lost or missing at the end.
  std::uint64_t obstacle_collisions = 0;  ///< As last recorded.
  std::uint64_t robot_collisions = 0;     ///< As last recorded.
};

/// Something that happened during the run, marked on the trails where it happened:
/// an operator's action (docs/operator.md), numbered in the picture in time order.
struct RunMark {
  double time_s = 0.0;             ///< When, s.
  Vec2 position_m = Vec2::Zero();  ///< Where it is drawn, world frame, m.
  std::string text;                ///< What, in words ("joystick 0 1").
};

/// How densely trails are sampled and how much storage is set aside up front.
struct RunRecordConfig {
  /// `sample()` records a pose every this many world ticks (1 = every tick).
  std::uint64_t sample_every_ticks = 10;
  /// Samples reserved per robot when the robot is first seen, so that a run of up to
  /// this many samples never reallocates a trail (beyond it, vectors grow geometrically).
  std::size_t reserve_samples = 2048;
};

/// Checks `config`; on failure fills `error` with
/// "run_record.<param> = <value>: must be ..." and returns false.
bool validate(const RunRecordConfig& config, std::string* error);

/// The record of one run. The server calls `start()` with the first world state,
/// `sample()` after every tick and `finish()` with the last state.
/// Robots are kept in the order they were first seen (the legend's order, and the
/// index that picks each robot's palette colour).
class RunRecord {
 public:
  /// Precondition: `validate(config)` holds.
  explicit RunRecord(const RunRecordConfig& config = {});

  /// The CMDL mission's name, for the picture's title ("" when none).
  void set_mission_name(std::string name) { mission_name_ = std::move(name); }
  /// Keeps a copy of the overlay the run used.
  void set_overlay(const odl::Overlay& overlay) { overlay_ = overlay; }

  /// Takes the static obstacles, walls, mission area and objects from the first
  /// world state and records every robot's first pose.
  void start(const WorldState& world);

  /// Sets the legend name of robot `id`, creating its (empty) track when the robot
  /// has not been seen yet. Names may be set before or after `start()`.
  void set_robot_name(std::int32_t id, std::string_view name);

  /// Appends one sample per robot in `world` (robots first seen here get a track).
  /// A robot already recorded dead gets no further samples. Updates each track's alive
  /// flag and collision counts. Allocates only for a new robot or a trail past its
  /// reserved size; never throws for lack of anything else.
  void record(const WorldState& world);

  /// The decimated form of `record()`, for calling after every tick: records when
  /// nothing has been recorded yet or `world.tick` is at least `sample_every_ticks`
  /// past the last recorded tick. Returns true when it recorded.
  bool sample(const WorldState& world);

  /// The end of the run: records the last pose (unless that tick is already
  /// recorded), keeps the objects as they are now, and takes each robot's alive flag
  /// and collision counts; a robot absent from `world` is marked not alive.
  void finish(const WorldState& world);

  /// Adds a mark, kept in time order (marks of the same time in the order added); one
  /// with a non-finite time or position is dropped.
  void add_mark(RunMark mark);

  const RunRecordConfig& config() const { return config_; }
  const std::string& mission_name() const { return mission_name_; }
  /// The overlay, or null when none was set.
  const odl::Overlay* overlay() const { return overlay_ ? &*overlay_ : nullptr; }
  /// True once `start()` or `finish()` gave the world's statics and objects; until
  /// then a picture draws the overlay's own obstacles, walls and objects instead.
  bool has_world() const { return has_world_; }
  const std::vector<CircleObstacle>& obstacles() const { return obstacles_; }
  const std::vector<WallSegment>& walls() const { return walls_; }
  /// The objects as of `finish()` (as of `start()` before it).
  const std::vector<WorldObject>& objects() const { return objects_; }
  /// The mission area's corners from the world; both zero when the world had none.
  const Vec2& area_min_m() const { return area_min_m_; }
  const Vec2& area_max_m() const { return area_max_m_; }
  /// True when the world gave a mission area of positive width and height.
  bool has_area() const { return area_max_m_.x() > area_min_m_.x() && area_max_m_.y() > area_min_m_.y(); }
  const std::vector<RobotTrack>& robots() const { return robots_; }
  /// The marks, in time order.
  const std::vector<RunMark>& marks() const { return marks_; }
  /// The track of robot `id`, or null.
  const RobotTrack* find_robot(std::int32_t id) const;
  /// The time of the last recorded sample, s (0 when nothing was recorded).
  double end_time_s() const { return end_time_s_; }

 private:
  std::size_t track_for(const RobotBody& body, std::size_t hint);
  std::size_t add_track(std::int32_t id);
  void take_statics(const WorldState& world);

  RunRecordConfig config_;
  std::string mission_name_;
  std::optional<odl::Overlay> overlay_;
  bool has_world_ = false;
  std::vector<CircleObstacle> obstacles_;
  std::vector<WallSegment> walls_;
  std::vector<WorldObject> objects_;
  Vec2 area_min_m_ = Vec2::Zero();
  Vec2 area_max_m_ = Vec2::Zero();
  std::vector<RobotTrack> robots_;
  std::vector<RunMark> marks_;
  std::map<std::int32_t, std::size_t> index_of_id_;
  bool recorded_any_ = false;
  std::uint64_t last_tick_ = 0;
  double end_time_s_ = 0.0;
};

}  // namespace cohort::render
