#pragma once
/// `mlab run --serve`: the web console of a run mlab carries out, as the run loop's
/// observer. It sends its pages a frame 15 times a second of wall time (whatever the
/// pace), keeps the trails every turn, and turns its server's event loop while the
/// loop holds a tick back (a pause, the wall clock's pace), so the pages are answered
/// meanwhile. The pages' controls go to the run as operator actions (input()); each
/// page is answered when the run has carried its action out or refused it.

#include "cohort/console/console.hpp"
#include "cohort/console/console_input.hpp"
#include "cohort/mlab/run/run_observer.hpp"
#include "cohort/mlab/run/run_pacer.hpp"

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cohort::console {

struct RunConsoleOptions {
  ConsoleServerConfig server;
  double frame_rate_hz = 15.0;      ///< Frames a second of wall time, > 0.
  mlab::RunPacer* pacer = nullptr;  ///< The run's pace, shown on the page; null: not paced.
};

class RunConsole final : public mlab::RunObserver {
 public:
  /// Null, with a message, when the server cannot listen. Listens from now on (the
  /// page shows "waiting" until the run starts).
  static std::unique_ptr<RunConsole> create(const RunConsoleOptions& options, Console::Log log, std::string* error);

  /// The run's operator input that the pages' controls come through (add it to the
  /// run's operator inputs).
  mlab::OperatorInput& input() { return input_; }

  std::string url() const { return console_->url(); }
  std::optional<std::string> public_view_url() const { return console_->public_view_url(); }
  Console& console() { return *console_; }

  void on_start(const mlab::RunStart& start) override;
  void on_turn(const mlab::RunTurn& turn) override;
  void wait(std::chrono::steady_clock::duration duration) override;
  void on_end(const mlab::RunTurn& last) override;

  /// Serves the run's last state until `stop` is set (after the run: --keep-serving).
  void serve_until(const std::atomic<bool>& stop);

 private:
  using Clock = std::chrono::steady_clock;
  explicit RunConsole(const RunConsoleOptions& options);
  void send_frame(const mlab::RunTurn& turn, const std::string& status);
  double wall_s() const { return std::chrono::duration<double>(Clock::now() - wall_start_).count(); }

  RunConsoleOptions options_;
  ConsoleInput input_;
  std::unique_ptr<Console> console_;
  Clock::duration frame_period_;
  Clock::time_point wall_start_ = Clock::now();
  Clock::time_point next_frame_ = Clock::now();
  bool simulated_ = false;
  std::vector<mlab::RobotReport> reports_;
};

}  // namespace cohort::console
