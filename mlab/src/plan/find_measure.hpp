#pragma once
// Finding the measure a command's point names. The corpus names points two ways:
// KIND-name ("PP-CHARLIE", "AA-Alpha-1", "BP-End": the kind is what stands before
// the first '-') and a bare name ("StartPlace", "Split", "Rec-1", "NearDoor"), which
// matches a measure of any kind with that name. KIND-name is tried first.


#include "cohort/odl/overlay.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace cohort::mlab::plan {

// What a reference finds.
struct FoundMeasure {
  const odl::Measure* measure = nullptr;  // Null: nothing has that name.
  // KIND-name found a measure of another kind with the name: the corpus writes
  // "AXIS-Gamma1" for example3.ovl's "PP Gamma1", and the original accepted it.
  bool other_kind = false;
};

// The measure `reference` names (case-insensitive; the first one in overlay order):
// KIND-name, else a measure of any kind named `reference` as a whole, else, for
// KIND-name, a measure of another kind with that name.
FoundMeasure find_measure(const odl::Overlay& overlay, std::string_view reference);

// The point a command goes to: the measure's point, or the centre of its points, as
// odl::find_point gives it for a KIND-name.
runtime::Vec2 goal_of(const odl::Overlay& overlay, std::string_view reference, const odl::Measure& m);

// The measure's radius when its size is one (PP, BP, OBJ, ATK, ...); 0 for a width or none.
double radius_of(const odl::Measure& m);

}  // namespace cohort::mlab::plan
