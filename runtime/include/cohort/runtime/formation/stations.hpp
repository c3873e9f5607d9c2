#pragma once
/// Station geometry: where each member of a unit stands in a formation.

#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/geometry.hpp"

#include <cstddef>
#include <string>

namespace cohort::runtime {

/// Checks that a formation can be laid out: `unit_size` >= 2 (unless `shape` is
/// none), `spacing_m` > 0 and finite. On failure fills `error` with the parameter
/// and its value and returns false.
bool validate_formation(FormationShape shape, std::size_t unit_size, double spacing_m, std::string* error);

/// The station of member `index` (0-based, in the unit's order) of a unit of
/// `unit_size` members, in the formation frame: x forward along the direction of
/// travel, y to the left, metres, relative to the unit centre. The stations of one
/// formation always sum to zero. For 4 robots they are the original MissionLab's
/// (see docs/runtime.md). `none` gives the zero vector.
/// Preconditions: validate_formation passed, index < unit_size.
Vec2 station_offset(FormationShape shape, std::size_t unit_size, std::size_t index, double spacing_m);

}  // namespace cohort::runtime
