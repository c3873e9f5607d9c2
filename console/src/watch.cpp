#include "cohort/console/watch.hpp"

#include "cohort/console/console.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/support/diagnostic.hpp"
#include "watched_team.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>

namespace cohort::console {

bool watch_team(const WatchOptions& o, const std::atomic<bool>& stop, std::ostream& out, std::ostream& err,
                std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  std::optional<mlab::Plan> plan;
  if (!o.mission_path.empty()) {
    support::Diagnostics diags;
    mlab::Plan p;
    if (!mlab::load_plan(o.mission_path, &p, diags)) return fail(diags.render());
    plan = std::move(p);
  }
  ::lcm::LCM bus(o.lcm_url);
  if (!bus.good()) return fail("cannot open LCM at '" + o.lcm_url + "'");
  WatchedTeam team(bus, std::move(plan), o.lost_after_s);

  std::unique_ptr<Console> console;
  auto log = [&err](const std::string& line) { err << "mlab: " << line << "\n" << std::flush; };
  auto on_action = [&console, &log](const ClientMessage& from, const ControlRequest& request) {
    console->reply(from.client, request.id, request.text, false, "mlab watch only watches");
    log("console: refused '" + request.text + "' from " + from.peer + ": mlab watch only watches");
  };
  bool fresh = false;
  team.take_scene_change(&fresh);
  console = Console::create(o.server, team.scene(), on_action, log, error);
  if (!console) return false;
  out << "mlab: console at " << console->url() << " (watching LCM" << (o.lcm_url.empty() ? "" : " " + o.lcm_url)
      << ")\n";
  if (const auto view = console->public_view_url()) out << "mlab: public view at " << *view << "\n";
  out << std::flush;

  const auto wall_start = std::chrono::steady_clock::now();
  ConsoleServer& server = console->server();
  server.watch_fd(bus.getFileno(), [&] {
    bus.handleTimeout(0);
    console->feed().track(team.view());
  });
  ConsoleFrame frame;
  std::vector<mlab::RobotReport> reports;
  server.every(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(1.0 / o.frame_rate_hz)),
               [&] {
                 bool fresh_run = false;
                 if (team.take_scene_change(&fresh_run)) console->set_scene(team.scene(), fresh_run);
                 frame = {};
                 frame.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
                 team.moment(&frame, &reports);
                 console->send_frame(std::move(frame), reports);
               });
  while (!stop.load()) server.run_for(std::chrono::milliseconds(100));
  return true;
}

}  // namespace cohort::console
