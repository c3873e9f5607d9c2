#include "cohort/mlab/experiment/experiment_report.hpp"

#include "cohort/mlab/experiment/csv.hpp"
#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/mlab/experiment/statistics.hpp"
#include "cohort/mlab/run/replay.hpp"
#include "experiment_plots.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cohort::mlab {
namespace {

namespace fs = std::filesystem;

std::string fixed(double v, int digits = 2) {
  if (std::isnan(v)) return "-";
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

// A p-value: three significant digits, however small.
std::string p_value(double p) {
  if (std::isnan(p)) return "-";
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", p);
  return s;
}

}  // namespace

bool write_report(const ExperimentSpec& spec, const ExperimentOutcome& outcome, const std::vector<CellSummary>& summary,
                  const std::string& out_dir, std::string* error) {
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir / "plots", ec);
  fs::create_directories(dir / "paths", ec);
  std::ostringstream md;
  md << "# Experiment " << spec.name << "\n\n";
  md << "Spec `" << spec.path << "`: " << outcome.cells.size() << " cells x " << spec.seeds.size() << " seeds ("
     << spec.seeds.front() << (spec.seeds.size() > 1 ? " .. " + std::to_string(spec.seeds.back()) : "") << "), "
     << outcome.rows.size() << " runs.";
  std::size_t by_status[4] = {0, 0, 0, 0};
  for (const auto& r : outcome.rows) ++by_status[static_cast<int>(r.status)];
  md << " Status: " << by_status[0] << " completed, " << by_status[1] << " failed, " << by_status[2] << " timeout, "
     << by_status[3] << " crashed.\n\n";
  md << "Factors:";
  if (spec.factors.empty()) md << " none";
  for (const auto& f : spec.factors) {
    md << " " << f.name << " (";
    for (std::size_t i = 0; i < f.levels.size(); ++i) md << (i ? ", " : "") << f.levels[i];
    md << ");";
  }
  md << "\n\nEach value: the mean over the cell's runs with a value, the sample standard deviation, and the 95% "
        "confidence interval of the mean from Student's t. Metrics: docs/experiments.md.\n";
  for (std::size_t m = 0; m < spec.metrics.size(); ++m) {
    const Metric* metric = find_metric(spec.metrics[m]);
    md << "\n## " << metric->name << " (" << metric->unit << ")\n\n" << metric->definition << ".\n\n";
    md << "| cell | runs | n | mean | sd | 95% CI |\n|---|---:|---:|---:|---:|---|\n";
    Chart bars, box;
    bars.kind = Chart::Kind::bars;
    box.kind = Chart::Kind::box;
    bars.title = std::string(metric->name) + ": mean and 95% CI";
    box.title = std::string(metric->name) + ": runs";
    bars.y_label = box.y_label = std::string(metric->name) + " (" + std::string(metric->unit) + ")";
    for (const auto& s : summary) {
      if (s.metric != metric->name) continue;
      md << "| " << s.cell << " | " << s.runs << " | " << s.n << " | " << fixed(s.mean) << " | " << fixed(s.sd) << " | "
         << (std::isnan(s.ci95_low) ? "-" : fixed(s.ci95_low) + " .. " + fixed(s.ci95_high)) << " |\n";
      ChartColumn c;
      c.label = s.cell;
      c.mean = s.mean;
      c.ci95_low = s.ci95_low;
      c.ci95_high = s.ci95_high;
      for (const auto& r : outcome.rows)
        if (r.cell == s.cell && std::isfinite(r.metrics[m])) c.values.push_back(r.metrics[m]);
      bars.columns.push_back(c);
      box.columns.push_back(std::move(c));
    }
    const std::string stem = (dir / "plots" / metric->name).string();
    if (!draw_chart(bars, stem + "-bars.png", stem + "-bars.svg", error)) return false;
    if (!draw_chart(box, stem + "-box.png", stem + "-box.svg", error)) return false;
    md << "\n![" << metric->name << " bars](plots/" << metric->name << "-bars.png) ![" << metric->name
       << " box plot](plots/" << metric->name << "-box.png)\n";
  }
  md << "\n## Paths\n\nOne run a cell (its first seed with a log), drawn from its log.\n\n";
  for (const auto& cell : outcome.cells)
    for (const auto& r : outcome.rows) {
      if (r.cell != cell.name) continue;
      const std::string log = (dir / "runs" / r.id / "run.lcmlog").string();
      if (!fs::is_regular_file(log, ec)) continue;
      ReplayOptions o;
      o.picture_png = (dir / "paths" / (cell.name + ".png")).string();
      o.picture_svg = (dir / "paths" / (cell.name + ".svg")).string();
      std::ostringstream ignored;
      ReplayResult result;
      std::string why;
      if (!replay_log(log, o, ignored, &result, &why)) continue;
      md << "### " << cell.name << " (" << r.id << ", " << to_string(r.status) << ")\n\n![" << r.id << "](paths/"
         << cell.name << ".png)\n\n";
      break;
    }
  std::ofstream file(dir / "report.md");
  file << md.str();
  if (!file.good()) {
    *error = "cannot write " + (dir / "report.md").string();
    return false;
  }
  return true;
}

bool compare_cells(const std::string& runs_csv, const std::string& a, const std::string& b, const std::string& metric,
                   std::ostream& out, std::string* error) {
  std::ifstream in(runs_csv);
  std::vector<std::string> header;
  if (!in || !read_csv_row(in, &header)) {
    *error = runs_csv + ": cannot read it";
    return false;
  }
  const auto column = [&](const std::string& name) -> std::ptrdiff_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<std::ptrdiff_t>(i);
    return -1;
  };
  const std::ptrdiff_t cell_col = column("cell"), value_col = column(metric);
  if (cell_col < 0 || header.empty() || header[0] != "run") {
    *error = runs_csv + ": not an experiment's runs.csv";
    return false;
  }
  if (value_col < 0 || find_metric(metric) == nullptr) {
    *error = runs_csv + ": no metric '" + metric + "' among its columns";
    return false;
  }
  std::vector<double> x, y;
  std::size_t runs_a = 0, runs_b = 0;
  std::vector<std::string> row;
  while (read_csv_row(in, &row)) {
    if (row.size() != header.size()) continue;
    const std::string& cell = row[static_cast<std::size_t>(cell_col)];
    const double v = csv_value(row[static_cast<std::size_t>(value_col)]);
    if (cell == a) {
      ++runs_a;
      if (std::isfinite(v)) x.push_back(v);
    }
    if (cell == b) {
      ++runs_b;
      if (std::isfinite(v)) y.push_back(v);
    }
  }
  for (const auto& [cell, runs] : {std::pair{a, runs_a}, std::pair{b, runs_b}})
    if (runs == 0) {
      *error = runs_csv + ": no run of cell '" + cell + "'";
      return false;
    }
  const SampleSummary sa = summarize(x), sb = summarize(y);
  out << metric << ": " << a << " n=" << sa.n << " mean " << fixed(sa.mean, 4) << " sd " << fixed(sa.sd, 4) << "; "
      << b << " n=" << sb.n << " mean " << fixed(sb.mean, 4) << " sd " << fixed(sb.sd, 4) << "\n";
  const WelchResult w = welch_t_test(x, y);
  out << "Welch's t test (unequal variances, two-sided): t = " << fixed(w.t, 4) << ", df = " << fixed(w.df, 2)
      << ", p = " << p_value(w.p) << "\n";
  const MannWhitneyResult u = mann_whitney_u_test(x, y);
  out << "Mann-Whitney U test (normal approximation, ties and continuity corrected, two-sided): U = " << fixed(u.u, 1)
      << ", z = " << fixed(u.z, 4) << ", p = " << p_value(u.p) << "\n";
  return true;
}

}  // namespace cohort::mlab
