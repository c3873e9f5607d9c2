#include "cohort/mlab/experiment/experiment_runner.hpp"

#include "cohort/mlab/experiment/csv.hpp"
#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/mlab/experiment/run_trace.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace cohort::mlab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A run under way: its child (the leader of its own process group, so that robot
// processes it starts die with it) and when it started.
struct Active {
  std::size_t run = 0;
  pid_t pid = -1;
  Clock::time_point started;
  bool killed = false;  // for passing the time limit
};

// Starts `mlab arguments...` with its output into `output`; -1 when it cannot fork.
pid_t start_child(const std::string& mlab, const std::vector<std::string>& arguments, const std::string& output) {
  std::vector<std::string> words{mlab};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  setpgid(0, 0);
  const int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
  }
  const int null_in = open("/dev/null", O_RDONLY);
  if (null_in >= 0) dup2(null_in, STDIN_FILENO);
  execv(mlab.c_str(), argv.data());
  _exit(127);
}

// The row of a run whose child ended with `wait_status` (or was killed for its time).
RunRow finished_row(const ExperimentSpec& spec, const ExperimentCell& cell, const ExperimentRun& run,
                    const std::string& log, int wait_status, bool killed, double wall_s) {
  RunRow row;
  row.id = run.id;
  row.cell = cell.name;
  row.levels = cell.levels;
  row.seed = run.seed;
  row.wall_s = wall_s;
  row.metrics.assign(spec.metrics.size(), std::numeric_limits<double>::quiet_NaN());
  const bool exited = WIFEXITED(wait_status);
  const int code = exited ? WEXITSTATUS(wait_status) : -1;
  if (killed) row.status = RunStatus::timeout;
  else if (exited && code == 0) row.status = RunStatus::completed;
  else if (exited && code == 1) row.status = RunStatus::failed;
  else row.status = RunStatus::crashed;
  if (row.status == RunStatus::completed || row.status == RunStatus::failed) {
    RunTrace trace;
    std::string why;
    if (!trace_log(log, &trace, &why)) {
      row.status = RunStatus::crashed;  // mlab refused the mission, or its log is damaged
      return row;
    }
    for (std::size_t m = 0; m < spec.metrics.size(); ++m) row.metrics[m] = find_metric(spec.metrics[m])->run(trace);
  }
  return row;
}

}  // namespace

bool run_experiment(const ExperimentSpec& spec, const ExperimentOptions& options, const std::atomic<bool>& stop,
                    const std::function<void(const ExperimentProgress&)>& progress, ExperimentOutcome* outcome,
                    std::string* error) {
  const auto t0 = Clock::now();
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    *error = "cannot make " + options.out_dir + ": " + ec.message();
    return false;
  }
  const std::vector<ExperimentCell> cells = experiment_cells(spec);
  const std::vector<ExperimentRun> runs = experiment_runs(spec, cells);
  const std::string runs_csv = (fs::path(options.out_dir) / "runs.csv").string();
  const std::vector<std::string> header = runs_header(spec);
  std::map<std::string, RunRow> rows;
  if (!read_runs(runs_csv, header, spec, &rows, error)) return false;

  ExperimentOutcome out;
  out.cells = cells;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (rows.count(runs[i].id) == 0) todo.push_back(i);
  // Only the runs of this spec count as resumed; a stale row of another plan stays out.
  for (const auto& r : runs) out.resumed += rows.count(r.id);

  const bool fresh = rows.empty();
  std::ofstream csv(runs_csv, fresh ? std::ios::trunc : std::ios::app);
  if (fresh) write_csv_row(header, csv);
  csv.flush();
  if (!csv.good()) {
    *error = "cannot write " + runs_csv;
    return false;
  }

  ExperimentProgress p;
  p.total = runs.size();
  p.resumed = out.resumed;
  p.done = out.resumed;
  for (const auto& r : runs)
    if (auto it = rows.find(r.id); it != rows.end() && it->second.status != RunStatus::completed) ++p.not_completed;
  if (progress) progress(p);

  std::vector<Active> active;
  std::size_t next = 0;
  const int jobs = std::max(1, options.jobs);
  while (next < todo.size() || !active.empty()) {
    if (stop.load()) {
      for (const auto& a : active) kill(-a.pid, SIGKILL);
      for (const auto& a : active) waitpid(a.pid, nullptr, 0);
      out.interrupted = true;
      break;
    }
    while (next < todo.size() && static_cast<int>(active.size()) < jobs) {
      const ExperimentRun& run = runs[todo[next]];
      std::vector<std::string> arguments;
      if (!prepare_run(spec, cells[run.cell], run, options.out_dir, options.programs, &arguments, error)) {
        for (const auto& a : active) kill(-a.pid, SIGKILL);
        for (const auto& a : active) waitpid(a.pid, nullptr, 0);
        return false;
      }
      const std::string output = (fs::path(options.out_dir) / "runs" / run.id / "output.txt").string();
      const pid_t pid = start_child(options.programs.mlab, arguments, output);
      if (pid < 0) {
        *error = "cannot start a run: fork failed";
        return false;
      }
      active.push_back({todo[next], pid, Clock::now(), false});
      ++next;
    }
    bool ended = false;
    for (std::size_t k = 0; k < active.size();) {
      Active& a = active[k];
      int status = 0;
      const pid_t r = waitpid(a.pid, &status, WNOHANG);
      const double wall_s = std::chrono::duration<double>(Clock::now() - a.started).count();
      if (r == 0) {
        if (!a.killed && wall_s > spec.time_limit_s) {
          kill(-a.pid, SIGKILL);
          a.killed = true;
        }
        ++k;
        continue;
      }
      kill(-a.pid, SIGKILL);  // whatever the run left behind in its group
      const ExperimentRun& run = runs[a.run];
      const std::string log = (fs::path(options.out_dir) / "runs" / run.id / "run.lcmlog").string();
      RunRow row = finished_row(spec, cells[run.cell], run, log, status, a.killed, wall_s);
      write_csv_row(run_cells(row), csv);
      csv.flush();
      if (row.status != RunStatus::completed) ++p.not_completed;
      rows[row.id] = std::move(row);
      ++out.ran;
      ++p.done;
      ended = true;
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(k));
    }
    if (ended && progress) {
      p.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
      // The wall time a run has taken so far, with `jobs` at once, times the runs left.
      p.eta_s = p.elapsed_s / static_cast<double>(out.ran) * static_cast<double>(p.total - p.done);
      progress(p);
    }
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!csv.good()) {
    *error = "cannot write " + runs_csv;
    return false;
  }
  for (const auto& r : runs)
    if (auto it = rows.find(r.id); it != rows.end()) out.rows.push_back(it->second);
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  *outcome = std::move(out);
  return true;
}

}  // namespace cohort::mlab
