#pragma once
/// Points of an overlay by the names missions give them.

#include "cohort/odl/overlay.hpp"
#include "cohort/runtime/geometry.hpp"

#include <optional>
#include <string_view>

namespace cohort::odl {

/// A point the missions refer to as KIND-name ("PP-Charlie", "BP-End", "AA-AA1"):
/// the measure's point, or the centre of its points. Names compare case-insensitively;
/// the kind is what stands before the first '-'. nullopt when there is no such measure.
std::optional<runtime::Vec2> find_point(const Overlay& overlay, std::string_view reference);

}  // namespace cohort::odl
