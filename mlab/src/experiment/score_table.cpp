#include "cohort/mlab/experiment/score_table.hpp"

#include "cohort/mlab/experiment/csv.hpp"
#include "cohort/mlab/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <set>
#include <vector>

namespace cohort::mlab {
namespace {

std::string fixed(double value) {
  if (std::isnan(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

}  // namespace

void write_score_table(const RunTrace& trace, std::ostream& out) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header{"metric", "unit", "run"};
  for (const auto& r : trace.robots) header.push_back(r.name);
  rows.push_back(header);
  for (const auto& m : all_metrics()) {
    std::vector<std::string> row{std::string(m.name), std::string(m.unit), fixed(m.run(trace))};
    for (const auto& r : trace.robots) row.push_back(m.robot ? fixed(m.robot(trace, r)) : "");
    rows.push_back(std::move(row));
  }
  // The teleautonomy tasks: the ticks each robot spent in each FSA state.
  std::set<std::string> states;
  for (const auto& r : trace.robots)
    for (const auto& [state, steps] : r.state_steps) states.insert(state);
  for (const auto& state : states) {
    std::int64_t all = 0;
    std::vector<std::string> row{"steps in " + state, "count", ""};
    for (const auto& r : trace.robots) {
      const auto it = r.state_steps.find(state);
      const std::int64_t n = it == r.state_steps.end() ? 0 : it->second;
      all += n;
      row.push_back(std::to_string(n));
    }
    row[2] = std::to_string(all);
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  out << "mission \"" << trace.mission_name << "\": " << trace.robots.size() << " robots, " << trace.states
      << " ticks, " << (trace.completed ? "completed" : "not completed") << "\n";
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      line += c < 2 ? row[c] + pad : pad + row[c];  // names left, numbers right
      if (c + 1 < row.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
}

void write_score_csv(const RunTrace& trace, std::ostream& out) {
  std::vector<std::string> header{"robot"};
  for (const auto& m : all_metrics()) header.emplace_back(m.name);
  write_csv_row(header, out);
  std::vector<std::string> row{"run"};
  for (const auto& m : all_metrics()) row.push_back(csv_number(m.run(trace)));
  write_csv_row(row, out);
  for (const auto& r : trace.robots) {
    row = {r.name};
    for (const auto& m : all_metrics()) row.push_back(m.robot ? csv_number(m.robot(trace, r)) : "");
    write_csv_row(row, out);
  }
}

}  // namespace cohort::mlab
