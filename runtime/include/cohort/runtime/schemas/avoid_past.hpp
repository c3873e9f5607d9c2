#pragma once
/// avoid-past: Balch and Arkin's motor schema against box canyons ("Avoiding the past:
/// a simple but effective strategy for reactive navigation", ICRA 1993). The robot
/// keeps a spatial memory, a grid of how long it has been in each cell, and is pushed
/// away from the places it has been: a robot held in a local minimum fills it with
/// "been here" until the push carries it out and around. Fixed capacity, so a step
/// never allocates; no randomness, so a run repeats bit for bit.

#include "cohort/runtime/geometry.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace cohort::runtime {

/// The most cells one memory can hold (32 KiB per memory).
inline constexpr std::size_t kAvoidPastMaxCells = 1024;

/// The longest time (s) one step credits to a cell: a pause of the robot's clock
/// does not pile up in the cell where it happened.
inline constexpr double kAvoidPastMaxStepS = 1.0;

/// Time in a cell is counted in *visits*: one visit is the time a crossing of the cell
/// at the robot's cruising speed takes (cell_size_m / cruise_speed_mps), so the same
/// settings serve a 5 m/s scout and a 5 cm/s lab robot, and a robot that drives
/// through a cell leaves about one visit in it.
struct AvoidPastConfig {
  double cell_size_m = 10.0;     ///< Side of a memory cell (world-aligned square grid).
  double radius_m = 60.0;        ///< Cells whose centres lie closer than this repel; no push beyond.
  double cruise_speed_mps = 5.0; ///< The robot's speed for a unit-length command (base_velocity, or the step's SPEED).
  double free_visits = 1.5;      ///< Visits a cell holds before it repels: driving through costs about one.
  /// Visits beyond free_visits, in each cell of a remembered half-plane, for its edge
  /// to push with magnitude 1 (see avoid_past_vector()). Larger: weaker for the same past.
  double unit_visits = 2.5;
  /// Time constant (s) of forgetting: a cell's visits decay as exp(-t / decay_time_s).
  /// 0: never forgets (only the capacity bounds the memory).
  double decay_time_s = 1200.0;
  double max_magnitude = 2.0;    ///< The output's length is clipped to this.
  /// Cells held; when it is full, the cell visited longest ago is forgotten.
  std::size_t capacity_cells = kAvoidPastMaxCells;
};

/// cell_size_m > 0; radius_m >= cell_size_m; cruise_speed_mps > 0; free_visits >= 0;
/// unit_visits > 0; decay_time_s >= 0; max_magnitude > 0; capacity_cells in
/// [1, kAvoidPastMaxCells].
bool validate(const AvoidPastConfig& config, std::string* error);

/// One remembered cell: its grid index, the visits (decayed) the robot spent in it
/// and when it was last there (perception time, s).
struct AvoidPastCell {
  std::int32_t ix = 0;
  std::int32_t iy = 0;
  double visits = 0.0;
  double last_visit_s = 0.0;
};

/// The repulsion of remembered cells on a robot at `position_m`. With c the cell
/// size, R the radius, d_k the distance from cell k's centre to the robot and n_k its
/// visits: sum over cells with 0 < d_k < R of max(0, n_k - free_visits) / unit_visits
/// times (1 - d_k / R) times the unit vector from the cell's centre to the robot,
/// divided by R^2 / (3 c^2) (what a half-plane of cells, one unit each, sums to at its
/// edge), clipped to max_magnitude. Non-finite cells and positions give zero.
Vec2 avoid_past_vector(const AvoidPastConfig& config, const AvoidPastCell* cells, std::size_t count,
                       const Vec2& position_m);

/// The schema with its memory. Call `step` once a cycle with the robot's position
/// and the perception time.
class AvoidPast {
 public:
  /// Precondition: validate(config) passed.
  explicit AvoidPast(const AvoidPastConfig& config = {}) : config_(config) {}

  /// One cycle: forgets by the time since the last step (at most kAvoidPastMaxStepS;
  /// nothing on the first step or when time goes backwards), credits that time, in
  /// visits, to the cell holding `position_m` (making room by forgetting the cell
  /// visited longest ago), then returns avoid_past_vector() for the position. A non-finite position
  /// or one beyond the grid's reach (2^31 cells) is not remembered and gets zero.
  Vec2 step(const Vec2& position_m, double time_s);

  /// Takes a new configuration (precondition: it validates; a cruise speed that is not
  /// positive and finite credits nothing). A new cell size starts
  /// the memory afresh (the old cells no longer mean the same places); a smaller
  /// capacity forgets the cells visited longest ago.
  void configure(const AvoidPastConfig& config);

  /// Forgets everything.
  void clear();

  const AvoidPastConfig& config() const { return config_; }
  std::size_t size() const { return count_; }
  const AvoidPastCell* begin() const { return cells_.data(); }
  const AvoidPastCell* end() const { return cells_.data() + count_; }

 private:
  void shrink_to(std::size_t capacity);

  AvoidPastConfig config_;
  std::array<AvoidPastCell, kAvoidPastMaxCells> cells_{};
  std::size_t count_ = 0;
  bool has_time_ = false;
  double last_time_s_ = 0.0;
};

}  // namespace cohort::runtime
