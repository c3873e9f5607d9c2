#pragma once
/// One console: its server, what it feeds its pages (ConsoleFeed), and the control
/// requests of the pages that may control. A page that opens gets the scene (with
/// the controls offered or not), the trails so far and every robot's report, then
/// the frames. A request from a page that may not control, or one that is not
/// well-formed, is refused with the reason (sent back and logged), and nothing else
/// happens. `mlab run --serve` and `mlab watch` each make one and carry the
/// well-formed requests out in their own way.

#include "cohort/console/console_feed.hpp"
#include "cohort/console/console_server.hpp"
#include "cohort/console/control_message.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::console {

class Console {
 public:
  /// A well-formed request from a page that may control: carry it out (now or later)
  /// and answer it with reply(). Without one such requests are refused.
  using ActionHandler = std::function<void(const ClientMessage& from, const ControlRequest& request)>;
  /// A line for the console's log.
  using Log = std::function<void(const std::string& line)>;

  /// Null, with a message, when the server cannot listen (ConsoleServer::create).
  static std::unique_ptr<Console> create(const ConsoleServerConfig& config, ConsoleScene scene,
                                         ActionHandler on_action, Log log, std::string* error);
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  ConsoleServer& server() { return *server_; }
  ConsoleFeed& feed() { return feed_; }

  /// Sends every page the new scene (ConsoleFeed::set_scene).
  void set_scene(ConsoleScene scene, bool fresh_run);
  /// Sends every page the next frame (ConsoleFeed::next_frame).
  void send_frame(ConsoleFrame frame, const std::vector<mlab::RobotReport>& reports);
  /// Answers request `id` of `client` (the caller logs what it refuses).
  void reply(ClientId client, std::int64_t id, std::string_view text, bool ok, std::string_view reason);

  /// "http://127.0.0.1:8080/", with "?token=T" when it has a token: what to open.
  std::string url() const;
  /// The public view's address, when there is one.
  std::optional<std::string> public_view_url() const;

 private:
  Console(ConsoleScene scene, ActionHandler on_action, Log log, std::string token);
  void on_open(ClientId client, bool may_control);
  void on_message(const ClientMessage& message);

  ConsoleFeed feed_;
  ActionHandler on_action_;
  Log log_;
  std::string token_;
  std::map<ClientId, bool> clients_;  // open pages, and whether each may control
  std::unique_ptr<ConsoleServer> server_;
};

}  // namespace cohort::console
