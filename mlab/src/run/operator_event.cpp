#include "cohort/mlab/run/operator_event.hpp"

#include "cohort/support/format_number.hpp"

#include <cstdio>

namespace cohort::mlab {

std::string operator_words(const OperatorEvent& e) {
  return e.unparsed_text.empty() ? format_operator_action(e.action) : e.unparsed_text;
}

std::string script_line(const OperatorEvent& e) {
  return "at " + support::shortest_number(e.time_s) + " " + operator_words(e);
}

std::string operator_line(const OperatorEvent& e) {
  char head[64];
  std::snprintf(head, sizeof head, "mlab: operator  t=%.1f s  ", e.time_s);
  std::string line = head + operator_words(e);
  if (!e.action.origin.empty()) line += "  (" + e.action.origin + ")";
  if (!e.accepted) line += "  REFUSED: " + e.reason;
  return line;
}

std::optional<render::RunMark> picture_mark(const OperatorEvent& e) {
  const OperatorVerb v = e.action.verb;
  if (!e.accepted || !e.has_position || v == OperatorVerb::pause || v == OperatorVerb::resume ||
      v == OperatorVerb::single_step)
    return std::nullopt;
  return render::RunMark{e.time_s, e.position_m, operator_words(e)};
}

lcmt_operator_action operator_message(const OperatorEvent& e, std::int64_t utime) {
  lcmt_operator_action m{};
  m.utime = utime;
  m.mission_time_s = e.time_s;
  m.text = operator_words(e);
  m.origin = e.action.origin;
  m.accepted = e.accepted;
  m.reason = e.reason;
  m.has_position = e.has_position;
  m.position_m.x = e.position_m.x();
  m.position_m.y = e.position_m.y();
  return m;
}

OperatorEvent operator_event_of(const lcmt_operator_action& m) {
  OperatorEvent e;
  if (!parse_operator_action(m.text, &e.action, static_cast<std::string*>(nullptr))) {
    e.action = OperatorAction{};
    e.unparsed_text = m.text;
  }
  e.action.origin = m.origin;
  e.time_s = m.mission_time_s;
  e.accepted = m.accepted;
  e.reason = m.reason;
  e.has_position = m.has_position;
  e.position_m = runtime::Vec2(m.position_m.x, m.position_m.y);
  return e;
}

}  // namespace cohort::mlab
