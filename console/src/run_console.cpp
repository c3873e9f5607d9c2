#include "cohort/console/run_console.hpp"

#include "cohort/console/progress_kind.hpp"
#include "cohort/mlab/run/progress_line.hpp"
#include "cohort/mlab/run/run_loop.hpp"

namespace cohort::console {
namespace {

// What the page shows the run's state as.
std::string status_of(const mlab::MissionExecutor& executor) {
  if (!executor.finished()) return "running";
  return executor.completed() ? "completed" : "failed";
}

}  // namespace

std::unique_ptr<RunConsole> RunConsole::create(const RunConsoleOptions& options, Console::Log log,
                                               std::string* error) {
  std::unique_ptr<RunConsole> c(new RunConsole(options));
  ConsoleInput* input = &c->input_;
  auto on_action = [input](const ClientMessage& from, const ControlRequest& request) {
    input->take(from.client, from.peer, request.id, request.text);
  };
  c->console_ = Console::create(options.server, ConsoleScene{}, on_action, std::move(log), error);
  if (!c->console_) return nullptr;
  return c;
}

RunConsole::RunConsole(const RunConsoleOptions& options)
    : options_(options),
      frame_period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.frame_rate_hz))) {}

void RunConsole::on_start(const mlab::RunStart& start) {
  ConsoleScene scene = scene_of(start.plan, start.world);
  for (const auto& p : start.parameters) scene.parameters.push_back({p.key, p.min, p.max, p.units, p.description});
  if (start.personality)
    for (const auto& slider : start.personality->sliders) {
      SceneTrait trait{slider.title, {}};
      for (const auto& p : slider.parameters) trait.keys.push_back(p.key);
      scene.traits.push_back(std::move(trait));
    }
  simulated_ = start.simulated;
  scene.pacing = simulated_ && options_.pacer != nullptr;
  console_->set_scene(std::move(scene), true);
  wall_start_ = Clock::now();
  next_frame_ = wall_start_;
  console_->server().poll();
}

void RunConsole::send_frame(const mlab::RunTurn& turn, const std::string& status) {
  ConsoleFrame f;
  f.time_s = turn.view.time_s;
  f.wall_s = wall_s();
  if (options_.pacer && simulated_) {
    f.pace.paced = true;
    f.pace.target_factor = options_.pacer->factor();
    f.pace.paused = options_.pacer->paused();
  }
  f.current_step = turn.executor.current_step();
  f.steps_done = turn.executor.steps_done();
  f.status = status;
  f.robots = turn.view.robots;
  turn.link.reports(&reports_);
  console_->send_frame(std::move(f), reports_);
}

void RunConsole::on_turn(const mlab::RunTurn& turn) {
  ConsoleFeed& feed = console_->feed();
  if (!turn.held) feed.track(turn.view);
  for (const auto& e : turn.events)
    feed.add_event({std::string(progress_kind_name(e.kind)), e.time_s, e.step_index, mlab::progress_line(e, wall_s())});
  for (const auto& e : turn.operated) {
    feed.add_event({e.accepted ? "operator" : "refused", e.time_s, -1, mlab::operator_line(e)});
    if (const auto request = input_.answered(e))
      console_->reply(request->client, request->id, mlab::operator_words(e), e.accepted, e.reason);
  }
  const auto now = Clock::now();
  if (now < next_frame_) return;
  next_frame_ += frame_period_;
  if (next_frame_ <= now) next_frame_ = now + frame_period_;  // behind: no burst of frames
  send_frame(turn, status_of(turn.executor));
  console_->server().poll();
}

void RunConsole::wait(std::chrono::steady_clock::duration duration) { console_->server().run_for(duration); }

void RunConsole::on_end(const mlab::RunTurn& last) {
  send_frame(last, last.executor.finished() ? status_of(last.executor) : "stopped");
  // Let the last frame reach the pages before the run's end takes the server down.
  console_->server().run_for(std::chrono::milliseconds(200));
}

void RunConsole::serve_until(const std::atomic<bool>& stop) {
  while (!stop.load()) console_->server().run_for(std::chrono::milliseconds(100));
}

}  // namespace cohort::console
