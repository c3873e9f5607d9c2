#include "cohort/mlab/experiment/experiment_results.hpp"

#include "cohort/mlab/experiment/csv.hpp"
#include "cohort/mlab/experiment/statistics.hpp"

#include <filesystem>
#include <fstream>

namespace cohort::mlab {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed: return "completed";
    case RunStatus::failed: return "failed";
    case RunStatus::timeout: return "timeout";
    case RunStatus::crashed: return "crashed";
  }
  return "crashed";
}

std::vector<std::string> runs_header(const ExperimentSpec& spec) {
  std::vector<std::string> h{"run", "cell"};
  for (const auto& f : spec.factors) h.push_back(f.name);
  h.insert(h.end(), {"seed", "status", "wall_s"});
  for (const auto& m : spec.metrics) h.push_back(m);
  return h;
}

std::vector<std::string> run_cells(const RunRow& row) {
  std::vector<std::string> c{row.id, row.cell};
  c.insert(c.end(), row.levels.begin(), row.levels.end());
  c.insert(c.end(), {std::to_string(row.seed), to_string(row.status), csv_number(row.wall_s)});
  for (double m : row.metrics) c.push_back(csv_number(m));
  return c;
}

bool read_runs(const std::string& path, const std::vector<std::string>& header, const ExperimentSpec& spec,
               std::map<std::string, RunRow>* rows, std::string* error) {
  rows->clear();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return true;
  std::ifstream in(path);
  std::vector<std::string> cells;
  if (!in || !read_csv_row(in, &cells)) return true;  // empty: nothing finished
  if (cells != header) {
    *error = path + ": its columns are not this spec's (another experiment's results): give another --out";
    return false;
  }
  const std::size_t factors = spec.factors.size();
  for (int line = 2; read_csv_row(in, &cells); ++line) {
    if (cells.size() == 1 && cells[0].empty()) continue;
    if (cells.size() != header.size()) {
      *error = path + ":" + std::to_string(line) + ": " + std::to_string(cells.size()) + " cells, expected " +
               std::to_string(header.size());
      return false;
    }
    RunRow r;
    r.id = cells[0];
    r.cell = cells[1];
    r.levels.assign(cells.begin() + 2, cells.begin() + 2 + static_cast<std::ptrdiff_t>(factors));
    r.seed = static_cast<long long>(csv_value(cells[2 + factors]));
    const std::string& status = cells[3 + factors];
    bool known = false;
    for (RunStatus s : {RunStatus::completed, RunStatus::failed, RunStatus::timeout, RunStatus::crashed})
      if (status == to_string(s)) {
        r.status = s;
        known = true;
      }
    if (!known) {
      *error = path + ":" + std::to_string(line) + ": unknown status '" + status + "'";
      return false;
    }
    r.wall_s = csv_value(cells[4 + factors]);
    for (std::size_t m = 5 + factors; m < cells.size(); ++m) r.metrics.push_back(csv_value(cells[m]));
    (*rows)[r.id] = std::move(r);
  }
  return true;
}

std::vector<CellSummary> summarize_cells(const ExperimentSpec& spec, const std::vector<ExperimentCell>& cells,
                                         const std::vector<RunRow>& rows) {
  std::vector<CellSummary> out;
  for (const auto& cell : cells)
    for (std::size_t m = 0; m < spec.metrics.size(); ++m) {
      std::vector<double> values;
      CellSummary s;
      s.cell = cell.name;
      s.metric = spec.metrics[m];
      for (const auto& r : rows)
        if (r.cell == cell.name) {
          ++s.runs;
          values.push_back(r.metrics[m]);
        }
      const SampleSummary x = summarize(values);
      s.n = x.n;
      s.mean = x.mean;
      s.sd = x.sd;
      s.ci95_low = x.ci95_low;
      s.ci95_high = x.ci95_high;
      out.push_back(s);
    }
  return out;
}

bool write_summary(const std::string& path, const ExperimentSpec& spec, const std::vector<ExperimentCell>& cells,
                   const std::vector<CellSummary>& summary, std::string* error) {
  std::ofstream out(path);
  std::vector<std::string> header{"cell"};
  for (const auto& f : spec.factors) header.push_back(f.name);
  header.insert(header.end(), {"metric", "runs", "n", "mean", "sd", "ci95_low", "ci95_high"});
  write_csv_row(header, out);
  for (const auto& s : summary) {
    std::vector<std::string> row{s.cell};
    for (const auto& c : cells)
      if (c.name == s.cell) row.insert(row.end(), c.levels.begin(), c.levels.end());
    row.insert(row.end(), {s.metric, std::to_string(s.runs), std::to_string(s.n), csv_number(s.mean), csv_number(s.sd),
                           csv_number(s.ci95_low), csv_number(s.ci95_high)});
    write_csv_row(row, out);
  }
  if (!out.good()) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace cohort::mlab
