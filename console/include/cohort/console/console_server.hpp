#pragma once
/// The console's server: the page over HTTP and its WebSocket, a timer and any file
/// descriptor (LCM's, for `mlab watch`), all in one event loop that its owner turns
/// (`poll`, `run_for`) from its own loop. One thread; nothing here blocks except
/// `run_for`.
///
/// Who may do what:
/// - The control endpoint (`--serve`) serves the page and takes controls. With a
///   token, every request (the page, its files, the WebSocket handshake) must carry
///   it (`?token=T`, the cookie the page's first load sets, or `Authorization: Bearer
///   T`); one without it gets HTTP 401 and nothing else happens. Without a token the
///   endpoint must be a loopback one, and it answers only requests whose Host is a
///   loopback name (no DNS rebinding).
/// - The public view endpoint (`--public-view`) serves the page and the frames to
///   anyone who reaches it, without a token, and takes no control.
/// - A WebSocket handshake whose Origin is another site's is refused (HTTP 403).

#include "cohort/console/endpoint.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace cohort::console {

/// One page connected over the WebSocket, while it stays connected.
using ClientId = std::uint64_t;

struct ConsoleServerConfig {
  Endpoint control;                     ///< The page and its controls.
  std::optional<Endpoint> public_view;  ///< Read-only watching without the token; none: not offered.
  /// What every request to `control` must carry; "": none (then `control` must be a
  /// loopback endpoint: create refuses another).
  std::string token;
  std::size_t max_clients = 64;               ///< WebSockets open at once; more get HTTP 503.
  std::size_t max_message_bytes = 16 * 1024;  ///< The largest message a page may send.
};

/// A message a page sent over its WebSocket.
struct ClientMessage {
  ClientId client = 0;
  bool may_control = false;  ///< It came through the control endpoint with the token.
  std::string peer;          ///< "127.0.0.1:53012", for the log.
  std::string text;
};

struct ConsoleServerStats {
  std::uint64_t http_requests = 0;
  std::uint64_t unauthorized = 0;     ///< Answered 401: no token or a wrong one.
  std::uint64_t forbidden = 0;        ///< Answered 403: another site's Origin, a foreign Host.
  std::uint64_t websockets_opened = 0;
  std::uint64_t messages_received = 0;
  std::uint64_t frames_sent = 0;      ///< Frames written to a page.
  std::uint64_t frames_skipped = 0;   ///< Frames a page was still too busy for (it gets the next).
  std::uint64_t bytes_sent = 0;       ///< WebSocket payload bytes.
};

class ConsoleServer {
 public:
  struct Handlers {
    /// A page's WebSocket opened: send it what it needs first (the scene, the trails).
    std::function<void(ClientId client, bool may_control)> on_open;
    /// A page sent a message.
    std::function<void(const ClientMessage& message)> on_message;
    /// A page's WebSocket closed (the page went, or misbehaved).
    std::function<void(ClientId client)> on_close;
    /// Something for the console's log: a refused request, a page that misbehaved.
    std::function<void(const std::string& line)> on_log;
  };

  /// Binds and listens. Null, with a message, when an address cannot be bound or the
  /// control endpoint is not a loopback one and there is no token.
  static std::unique_ptr<ConsoleServer> create(const ConsoleServerConfig& config, Handlers handlers,
                                               std::string* error);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  /// Where it listens, with the port the system gave when 0 was asked.
  Endpoint control_endpoint() const;
  std::optional<Endpoint> public_view_endpoint() const;

  /// Sends `message` to one page, after what it was sent before.
  void send(ClientId client, std::string message);
  /// Sends `message` to every page, in order with the rest.
  void broadcast(std::string message);
  /// Sends a frame to every page: a page still writing the one before gets only the
  /// latest when it is ready (no page falls behind, none holds the others up).
  void broadcast_frame(std::string frame);

  /// Handles whatever is ready, without waiting.
  void poll();
  /// Handles what comes for up to `duration`.
  void run_for(std::chrono::steady_clock::duration duration);
  /// Calls `on_readable` whenever `fd` has something to read (the caller keeps
  /// owning it and must keep it open while the server lives).
  void watch_fd(int fd, std::function<void()> on_readable);
  /// Calls `fn` every `period`, from the event loop.
  void every(std::chrono::steady_clock::duration period, std::function<void()> fn);

  const ConsoleServerStats& stats() const;

  /// The server's state, known to its .cpp only.
  struct Impl;

 private:
  explicit ConsoleServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::console
