#pragma once
/// The random obstacle field of the original's CMDL: SET OBSTACLE-COVERAGE (percent of
/// the area), SET MIN-OBSTACLE-RADIUS / MAX-OBSTACLE-RADIUS, SET SEED, CREATE-OBSTACLES.
/// Seeded with runtime::Rng: the same spec gives the same field bit for bit.

#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/world_state.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace cohort::sim {

/// A circle no obstacle may overlap (around a start point, a goal, a robot).
struct KeepClear {
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

struct ObstacleFieldSpec {
  Vec2 area_min_m = Vec2::Zero();            ///< The area obstacle centres are drawn in.
  Vec2 area_max_m = Vec2(1000.0, 1000.0);
  double coverage_percent = 2.0;             ///< OBSTACLE-COVERAGE: sum of pi r^2 over the area, in %.
  double min_radius_m = 3.0;                 ///< MIN-OBSTACLE-RADIUS (example_formation's 3).
  double max_radius_m = 15.0;                ///< MAX-OBSTACLE-RADIUS (example_formation's 15).
  std::uint64_t seed = 5052;                 ///< SEED (example_formation's 5052).
  std::vector<KeepClear> keep_clear;         ///< No obstacle overlaps any of these.
  /// Draws in a row that may land on a keep-clear circle before placement gives up
  /// (the field then covers less; obstacle_field_coverage_percent says how much).
  std::size_t max_rejections = 100000;
};

/// area_max > area_min on both axes (finite); coverage_percent in [0, 100);
/// 0 < min_radius_m <= max_radius_m; keep-clear centres finite and radii >= 0;
/// max_rejections >= 1. Messages name "obstacle_field.<param> = <value>".
bool validate(const ObstacleFieldSpec& spec, std::string* error);

/// The field: each obstacle draws its radius uniform in [min, max], then its centre
/// uniform in the area (x, then y); a draw that overlaps a keep-clear circle is
/// thrown away and drawn again. Obstacles are added until the sum of pi r^2 reaches
/// coverage_percent of the area (the last one may pass it by less than one
/// obstacle's area). Obstacles may overlap each other, as in the original. An
/// invalid spec (see validate) gives an empty field.
std::vector<CircleObstacle> make_obstacle_field(const ObstacleFieldSpec& spec);

/// Sum of pi r^2 of `obstacles` as a percentage of the spec's area.
double obstacle_field_coverage_percent(std::span<const CircleObstacle> obstacles, const ObstacleFieldSpec& spec);

}  // namespace cohort::sim
