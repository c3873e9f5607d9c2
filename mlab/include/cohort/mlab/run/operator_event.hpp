#pragma once
/// An operator action as the run carried it out, for the progress line, the log
/// (COHORT/MLAB/OPERATOR, so that a replay shows what the operator did) and the
/// action's sender.

#include "cohort/lcmt_operator_action.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/render/run_record.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace cohort::mlab {

struct OperatorEvent {
  double time_s = 0.0;     ///< Mission time it was carried out at.
  OperatorAction action;
  /// The words as they came when they are no action (refused); "" otherwise, and
  /// the action's words are format_operator_action's.
  std::string unparsed_text;
  bool accepted = true;
  std::string reason;      ///< Why it was refused; "" when accepted.
  /// Where a picture marks it: the centre of the live robots it addresses (of the
  /// whole team for continue and the pacing), world frame; none before any was seen.
  bool has_position = false;
  runtime::Vec2 position_m = runtime::Vec2::Zero();
};

/// "mlab: operator  t=120.0 s  joystick 0 -1  (box.op:3)", and "REFUSED: reason" after a refusal.
std::string operator_line(const OperatorEvent& event);

/// The event as the COHORT/MLAB/OPERATOR message.
lcmt_operator_action operator_message(const OperatorEvent& event, std::int64_t utime);

/// The event as a line of an operator script ("at 120 joystick 0 -1"), so that the
/// actions of a run (live ones included) can be run again with --operator.
std::string script_line(const OperatorEvent& event);

/// The action's words: format_operator_action's, or the unparsed text.
std::string operator_words(const OperatorEvent& event);

/// The mark a picture draws for the event on the trails: every action carried out but
/// the pacing, where the robots it addressed were; none for a refused one.
std::optional<render::RunMark> picture_mark(const OperatorEvent& event);

/// The event a COHORT/MLAB/OPERATOR message records (its action's words parsed
/// again; words that do not parse are kept as unparsed_text).
OperatorEvent operator_event_of(const lcmt_operator_action& message);

}  // namespace cohort::mlab
