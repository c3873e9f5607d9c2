#include "cohort/body/pose_script.hpp"

#include "cohort/body/pose_script_kinds.hpp"
#include "cohort/support/parse_number.hpp"

#include <cmath>

namespace cohort::body {
namespace {

struct Word {
  std::string_view text;
  int column = 1;
};

// The words of one line up to a '#', with their 1-based columns.
std::vector<Word> words_of(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size() && line[i] != '#') {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
    words.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return words;
}

}  // namespace

bool parse_pose_script(std::string_view file, std::string_view text, std::vector<ScriptWaypoint>* out,
                       support::Diagnostics& diagnostics) {
  diagnostics.add_source(file, text);
  const std::size_t errors_before = diagnostics.error_count();
  out->clear();
  int line_number = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    ++line_number;
    begin = end + 1;
    const auto words = words_of(line);
    if (words.empty()) {
      if (end == text.size()) break;
      continue;
    }
    auto at = [&](const Word& w) { return support::SourceLocation{file, line_number, w.column}; };
    const int line_end_column = static_cast<int>(line.size()) + 1;
    if (words[0].text != "at") {
      diagnostics.report(pose_script_kinds::expected_at, at(words[0]),
                         "expected 'at TIME_S X_M Y_M [HEADING_DEG]', found '" + std::string(words[0].text) + "'");
      continue;
    }
    if (words.size() < 4 || words.size() > 5) {
      const support::SourceLocation where =
          words.size() < 4 ? support::SourceLocation{file, line_number, line_end_column} : at(words[5]);
      if (words.size() < 4)
        diagnostics.report(pose_script_kinds::missing_numbers, where,
                           "a waypoint needs a time, x and y: at TIME_S X_M Y_M [HEADING_DEG]");
      else
        diagnostics.report(pose_script_kinds::too_many_numbers, where,
                           "too many numbers: at TIME_S X_M Y_M [HEADING_DEG]");
      continue;
    }
    double v[4] = {0, 0, 0, 0};
    bool ok = true;
    for (std::size_t k = 1; k < words.size(); ++k) {
      if (!support::parse_finite_number(words[k].text, &v[k - 1])) {
        diagnostics.report(pose_script_kinds::bad_number, at(words[k]),
                           "'" + std::string(words[k].text) + "' is not a finite number");
        ok = false;
      }
    }
    if (!ok) continue;
    if (v[0] < 0.0 || (!out->empty() && v[0] <= out->back().time_s)) {
      if (out->empty())
        diagnostics.report(pose_script_kinds::negative_time, at(words[1]), "a waypoint's time must be >= 0");
      else
        diagnostics.report(pose_script_kinds::time_not_increasing, at(words[1]),
                           "times must increase: this one is not after the line before's");
      continue;
    }
    ScriptWaypoint w;
    w.time_s = v[0];
    w.pose.position_m = runtime::Vec2(v[1], v[2]);
    w.pose.heading_rad = runtime::wrap_angle(v[3] * runtime::kPi / 180.0);
    out->push_back(w);
    if (end == text.size()) break;
  }
  if (diagnostics.error_count() == errors_before && out->empty())
    diagnostics.report(pose_script_kinds::no_waypoint, {file, 1, 1},
                       "the script has no waypoint: write 'at TIME_S X_M Y_M [HEADING_DEG]' lines");
  return diagnostics.error_count() == errors_before;
}

}  // namespace cohort::body
