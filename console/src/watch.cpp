#include "cohort/console/watch.hpp"

#include "cohort/console/console.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/support/diagnostic.hpp"
#include "watched_team.hpp"

#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmtypes/channels.hpp"

#include <lcm/lcm-cpp.hpp>

#include <unistd.h>

#include <chrono>
#include <map>

namespace cohort::console {
namespace {

using Clock = std::chrono::steady_clock;

// The pages' actions, sent to the run as `mlab send` sends them (COHORT/MLAB/SEND),
// each page answered from the run's record of its action (COHORT/MLAB/OPERATOR,
// origin "send <sender>"), or refused when no run answers in time.
class ForwardedActions {
 public:
  ForwardedActions(::lcm::LCM& bus, const runtime::lcm::TeamKey* team_key, Console& console, double wait_s)
      : sender_(bus, team_key, "watch"), console_(console), wait_s_(wait_s) {
    char host[256] = "host";
    gethostname(host, sizeof host - 1);
    prefix_ = "watch " + std::string(host) + ":" + std::to_string(getpid()) + ":";
  }

  void send(const ClientMessage& from, const ControlRequest& request) {
    lcmt_operator_request m;
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                  std::chrono::system_clock::now().time_since_epoch()).count();
    m.sender = prefix_ + std::to_string(++count_);
    m.text = request.text;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s_));
    pending_["send " + m.sender] = {from.client, request.id, request.text, deadline};
    sender_.publish(std::string(lcmtypes::kOperatorRequestChannel), m);
  }

  // Answers the pages whose actions the run has recorded, and refuses those it has
  // not answered in time.
  void answer(const std::vector<mlab::OperatorEvent>& operated, Clock::time_point now, const Console::Log& log) {
    for (const auto& e : operated) {
      const auto it = pending_.find(e.action.origin);
      if (it == pending_.end()) continue;
      console_.reply(it->second.client, it->second.id, mlab::operator_words(e), e.accepted, e.reason);
      pending_.erase(it);
    }
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (now < it->second.deadline) {
        ++it;
        continue;
      }
      const std::string why = "no run answered (does it listen? mlab run --listen)";
      console_.reply(it->second.client, it->second.id, it->second.text, false, why);
      log("console: refused '" + it->second.text + "': " + why);
      it = pending_.erase(it);
    }
  }

 private:
  struct Pending {
    ClientId client = 0;
    std::int64_t id = 0;
    std::string text;
    Clock::time_point deadline;
  };
  runtime::lcm::CommandSender sender_;  // signed with the team key, when there is one
  Console& console_;
  double wait_s_;
  std::string prefix_;
  std::uint64_t count_ = 0;
  std::map<std::string, Pending> pending_;  // by the origin the run's record will carry
};

}  // namespace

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
  std::unique_ptr<ForwardedActions> forwarded;
  const Console::Log log = [&err](const std::string& line) { err << "mlab: " << line << "\n" << std::flush; };
  auto on_action = [&forwarded](const ClientMessage& from, const ControlRequest& request) {
    forwarded->send(from, request);
  };
  bool fresh = false;
  team.take_scene_change(&fresh);
  console = Console::create(o.server, team.scene(), on_action, log, error);
  if (!console) return false;
  forwarded = std::make_unique<ForwardedActions>(bus, o.team_key, *console, o.answer_wait_s);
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
                 forwarded->answer(team.take_operated(), std::chrono::steady_clock::now(), log);
               });
  while (!stop.load()) server.run_for(std::chrono::milliseconds(100));
  if (team.malformed() > 0) err << "mlab: watch: " << team.malformed() << " messages did not decode (dropped)\n";
  return true;
}

}  // namespace cohort::console
