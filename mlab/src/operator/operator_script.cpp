#include "cohort/mlab/operator/operator_script.hpp"

#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"
#include "cohort/support/text.hpp"
#include "cohort/support/read_file.hpp"
#include "operator_words.hpp"

#include <algorithm>

namespace cohort::mlab {
namespace {

// One line; false (reported) when it has an error. `*empty` for a blank or comment line.
bool parse_line(std::string_view text, std::string_view file, int line, OperatorScriptLine* out, bool* empty,
                support::Diagnostics& diags) {
  auto report = [&](const support::DiagnosticKindId& kind, int column, std::string message) {
    diags.report(kind, {file, line, column}, std::move(message));
    return false;
  };
  std::vector<op::Word> words;
  std::size_t end_column = 1;
  OperatorSyntaxError error;
  if (!op::split_words(text, &words, &end_column, &error)) return report(error.kind, error.column, error.message);
  *empty = words.empty();
  if (words.empty()) return true;
  if (words[0].quoted || !support::same_text_ignoring_case(words[0].text, "at"))
    return report(op::kinds::missing_time, words[0].column,
                  "a line starts with 'at T' (T: the mission time in seconds), found '" +
                      support::shortened(words[0].text) + "'");
  if (words.size() < 2)
    return report(op::kinds::bad_time, static_cast<int>(end_column), "'at' needs the mission time in seconds");
  double t = 0.0;
  if (words[1].quoted || !support::parse_finite_number(words[1].text, &t) || t < 0.0)
    return report(op::kinds::bad_time, words[1].column,
                  "'at " + support::shortened(words[1].text) + "': the time must be a number of seconds from 0");
  const std::size_t action_start = words.size() > 2 ? static_cast<std::size_t>(words[2].column - 1) : text.size();
  const std::string_view action_text = text.substr(std::min(action_start, text.size()));
  const int offset = static_cast<int>(action_start);
  if (words.size() < 3)
    return report(op::kinds::missing_action, static_cast<int>(end_column),
                  "'at " + words[1].text + "' needs an action (joystick, personality, param, continue, pause, "
                                           "resume or step)");
  if (!parse_operator_action(action_text, &out->action, &error))
    return report(error.kind, error.column + offset, error.message);
  out->time_s = t;
  out->line = line;
  out->action.origin = std::string(file) + ":" + std::to_string(line);
  out->word_columns.clear();
  for (std::size_t k = 2; k < words.size(); ++k) out->word_columns.push_back(words[k].column);
  return true;
}

}  // namespace

bool parse_operator_script(std::string_view text, std::string_view file, OperatorScript* out,
                           support::Diagnostics& diags) {
  diags.add_source(file, text);
  *out = OperatorScript{};
  out->file = std::string(file);
  bool ok = true;
  std::size_t pos = 0;
  int line = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line;
    OperatorScriptLine parsed;
    bool empty = false;
    if (!parse_line(text.substr(pos, end - pos), file, line, &parsed, &empty, diags)) ok = false;
    else if (!empty) out->lines.push_back(std::move(parsed));
    if (end == text.size()) break;
    pos = end + 1;
  }
  std::stable_sort(out->lines.begin(), out->lines.end(),
                   [](const OperatorScriptLine& a, const OperatorScriptLine& b) { return a.time_s < b.time_s; });
  return ok;
}

bool load_operator_script(const std::string& path, OperatorScript* out, support::Diagnostics& diags,
                          bool* unreadable) {
  std::string text, reason;
  const bool read = support::read_file(path, &text, &reason);
  if (unreadable != nullptr) *unreadable = !read;
  if (!read) {
    *out = OperatorScript{};
    out->file = path;
    diags.report(op::kinds::cannot_read_script, {path, 1, 1}, "cannot read '" + path + "': " + reason);
    return false;
  }
  return parse_operator_script(text, path, out, diags);
}

}  // namespace cohort::mlab
