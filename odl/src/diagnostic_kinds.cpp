#include "cohort/odl/diagnostic_kinds.hpp"

#include <array>

namespace cohort::odl {
namespace {

using runtime::Severity;

constexpr std::array<DiagnosticKind, 23> kKinds{{
    {"unknown_statement", Severity::error, "unknown statement '",
     "A line starts with a word that is not an ODL keyword."},
    {"expected_statement", Severity::error, "expected a statement keyword",
     "A line starts with a number, a quoted name or a colon where a statement should start."},
    {"unterminated_quote", Severity::error, "unterminated quoted name",
     "A quoted name has no closing '\"' on its line."},
    {"bad_number", Severity::error, "bad number '",
     "A word that starts like a number is not one (\"3x\", \"1.2.3\", \"1e999\")."},
    {"missing_name", Severity::error, "needs a name",
     "A statement that takes a name has none (or has a number where the name goes)."},
    {"missing_coordinates", Severity::error, "needs coordinates",
     "A statement that takes coordinates has none."},
    {"odd_point", Severity::error, "point with only one number",
     "The numbers end with an x that has no y (and the kind takes no size there)."},
    {"too_few_points", Severity::error, "points, found",
     "Fewer points than the kind needs (a BOUNDARY needs 2, a ROOM 3, a GAP or DOOR exactly 2)."},
    {"too_many_numbers", Severity::error, "too many numbers",
     "More numbers than a fixed-size statement takes (PP, OBSTACLE, GAP, ORIGIN, ...)."},
    {"missing_size", Severity::error, "needs its ",
     "A radius or width that the kind requires is missing (OBSTACLE, OBJECT, HALLWAY, ...)."},
    {"bad_size", Severity::error, "must be positive",
     "A radius, width or mission-area side that is zero or negative."},
    {"missing_mobility", Severity::error, "needs a mobility",
     "An OBJECT without FIXED, MOVABLE or CONTAINER after its radius."},
    {"bad_mobility", Severity::error, "mobility must be",
     "An OBJECT whose mobility word is not FIXED, MOVABLE or CONTAINER."},
    {"missing_colour", Severity::error, "needs a colour",
     "An OBJECT without a colour after its mobility."},
    {"measure_before_control_measures", Severity::error, "must come after 'CONTROL MEASURES:'",
     "A control measure (PP, OBSTACLE, ...) before the CONTROL MEASURES: line."},
    {"header_after_control_measures", Severity::error, "must come before 'CONTROL MEASURES:'",
     "A header statement (SCENARIO, SITE, ORIGIN, MISSION-AREA, LOAD-MAP) after CONTROL MEASURES:."},
    {"repeated_header", Severity::error, "is given twice",
     "SCENARIO, SITE, ORIGIN, MISSION-AREA or CONTROL MEASURES: a second time."},
    {"bad_control_measures", Severity::error, "expected 'CONTROL MEASURES:'",
     "CONTROL without MEASURES, or without the colon."},
    {"unexpected_token", Severity::error, "unexpected '",
     "Something left over at the end of a statement."},
    {"keyword_mid_line", Severity::error, "must start a new line",
     "A statement keyword in the middle of another statement's line."},
    {"duplicate_name", Severity::warning, "is defined again",
     "Two measures of one kind with the same name (case-insensitive); missions see the first."},
    {"first_definition", Severity::note, "first defined here",
     "Follows duplicate_name: where the name was first defined."},
    {"too_many_errors", Severity::note, "too many errors",
     "The parser stops after kMaxErrors errors."},
}};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

}  // namespace cohort::odl
