#pragma once
/// Where a robot's teammates come from (issue 15, the report's section 2.6 lesson):
/// their position reports over the radio, late when the link is, or the robot's own
/// sensors, which see a teammate in range now but know nothing of its heading.

#include <optional>
#include <string_view>

namespace cohort::runtime {

/// The source of Perception::teammates.
enum class TeammateSource {
  /// Each teammate's report of its own position, heading and speed (the default): at
  /// any distance within the robot's unit, as old as the link makes it.
  reported,
  /// What the robot's own sensors see: a teammate in sensor range, now (age 0), with
  /// the sensor's noise; heading and speed unknown (given as 0).
  sensed,
};

/// "reported" or "sensed".
constexpr std::string_view teammate_source_name(TeammateSource source) {
  return source == TeammateSource::sensed ? "sensed" : "reported";
}

/// The source named `text` ("reported" or "sensed", exactly); nullopt otherwise.
constexpr std::optional<TeammateSource> parse_teammate_source(std::string_view text) {
  if (text == "reported") return TeammateSource::reported;
  if (text == "sensed") return TeammateSource::sensed;
  return std::nullopt;
}

}  // namespace cohort::runtime
