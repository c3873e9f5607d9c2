#pragma once
/// Formation shapes and reference techniques, by the names CMDL and CDL use.

#include <cstdint>
#include <optional>
#include <string_view>

namespace cohort::runtime {

/// The shapes of the report (line, column, diamond, wedge) and CMDL's variants.
enum class FormationShape : std::uint8_t {
  none,         ///< NO-FORMATION: the team moves without keeping stations.
  line,         ///< Line abreast.
  line_left,    ///< Echelon left: the line turned 45 degrees, trailing back to the left.
  line_right,   ///< Echelon right.
  column,       ///< One behind the other.
  diamond,      ///< Front, flanks, rear.
  wedge,        ///< A V with its point forward.
  wedge_left,   ///< The wedge turned 45 degrees to the left (its point covers the left flank).
  wedge_right,  ///< The wedge turned 45 degrees to the right.
  sweep,        ///< Line abreast at twice the spacing, for sweeping an area.
};

/// How a robot finds its formation position (report, section 2).
enum class FormationReference : std::uint8_t {
  unit_center,  ///< Relative to the mean of all members' positions.
  leader,       ///< Relative to the leader (the unit's first member), who keeps no station.
  neighbor,     ///< Relative to one predetermined other robot.
};

/// Parses a shape name case-insensitively: "line", "LINE-LEFT", "line_left",
/// "No-Formation", "none", ... ; nullopt for an unknown name.
std::optional<FormationShape> parse_formation_shape(std::string_view name);
/// Parses "unit-center" / "unit_center" / "leader" / "neighbor" (or "neighbour").
std::optional<FormationReference> parse_formation_reference(std::string_view name);

/// The canonical (CDL) spelling: "line_left", "unit_center", ...
std::string_view to_string(FormationShape shape);
std::string_view to_string(FormationReference reference);

}  // namespace cohort::runtime
