// The console's server on Boost.Beast: the one file of Cohort that includes Beast and
// Asio (they are slow to compile; nothing else needs them).

#include "cohort/console/console_server.hpp"

// Beast's string_view is std::string_view, as everywhere else in Cohort.
#define BOOST_BEAST_USE_STD_STRING_VIEW

#include "cohort/console/token.hpp"
#include "cohort/console/web_assets.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <map>
#include <vector>

namespace cohort::console {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

constexpr std::size_t kRequestLimitBytes = 8 * 1024;
constexpr auto kRequestTimeout = std::chrono::seconds(30);

// The part of a request target before '?', and the value of `key` in the part after.
std::string_view path_of(std::string_view target) { return target.substr(0, target.find('?')); }

std::string_view query_value(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    if (pair.size() > key.size() && pair.substr(0, key.size()) == key && pair[key.size()] == '=')
      return pair.substr(key.size() + 1);
    if (amp == std::string_view::npos) break;
    rest.remove_prefix(amp + 1);
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string_view cookie_value(std::string_view cookies, std::string_view name) {
  while (!cookies.empty()) {
    const auto semi = cookies.find(';');
    const std::string_view pair = trim(cookies.substr(0, semi));
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) return pair.substr(eq + 1);
    if (semi == std::string_view::npos) break;
    cookies.remove_prefix(semi + 1);
  }
  return {};
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// A Host header that names this machine's loopback interface (DNS rebinding brings
// another name to a loopback address).
bool is_loopback_host(std::string_view host) {
  std::string_view name = host;
  if (!name.empty() && name.front() == '[') {
    name = name.substr(0, name.find(']') + 1);
    return name == "[::1]";
  }
  name = name.substr(0, name.find(':'));
  if (equal_ignoring_case(name, "localhost")) return true;
  boost::system::error_code ec;
  const auto address = net::ip::make_address_v4(std::string(name), ec);
  return !ec && address.is_loopback();
}

// "http://host:port" -> "host:port".
std::string_view authority_of(std::string_view origin) {
  const auto scheme = origin.find("://");
  return scheme == std::string_view::npos ? origin : origin.substr(scheme + 3);
}

std::string peer_of(const tcp::socket& socket) {
  boost::system::error_code ec;
  const auto remote = socket.remote_endpoint(ec);
  if (ec) return "?";
  Endpoint e;
  e.address = remote.address().to_string();
  e.port = remote.port();
  return to_string(e);
}

}  // namespace

class WebSocketSession;

struct ConsoleServer::Impl {
  // First, so that it goes last: what is left in its queues goes with it.
  net::io_context io{1};
  net::executor_work_guard<net::io_context::executor_type> work{io.get_executor()};
  ConsoleServerConfig config;
  Handlers handlers;
  ConsoleServerStats stats;
  std::string cookie_name;

  struct Listener;
  struct FdWatch;
  struct Timer;
  std::vector<std::shared_ptr<Listener>> listeners;
  std::map<ClientId, std::shared_ptr<WebSocketSession>> sessions;
  ClientId next_client = 1;
  std::vector<std::unique_ptr<FdWatch>> fd_watches;
  std::vector<std::unique_ptr<Timer>> timers;

  ~Impl();
  void log(const std::string& line) {
    if (handlers.on_log) handlers.on_log(line);
  }

  // What a request may do: answered with `status` unless it is ok.
  struct Access {
    http::status status = http::status::ok;
    bool may_control = false;
    bool set_cookie = false;  // the token came in the query: the page's files will carry it as a cookie
    std::string reason;
  };
  Access check(const Request& request, bool public_view) const;
};

namespace {

// Answers `status` with a short text saying why.
Response plain(const Request& request, http::status status, std::string text) {
  Response r{status, request.version()};
  r.set(http::field::server, "cohort-console");
  r.set(http::field::content_type, "text/plain; charset=utf-8");
  r.set(http::field::cache_control, "no-store");
  if (status == http::status::unauthorized) r.set(http::field::www_authenticate, "Bearer realm=\"cohort console\"");
  r.keep_alive(request.keep_alive());
  r.body() = std::move(text) + "\n";
  r.prepare_payload();
  return r;
}

}  // namespace

ConsoleServer::Impl::Access ConsoleServer::Impl::check(const Request& request, bool public_view) const {
  Access a;
  if (public_view) return a;  // watching only: no token, no control
  if (config.token.empty()) {
    const std::string_view host = request[http::field::host];
    if (!host.empty() && !is_loopback_host(host)) {
      a.status = http::status::forbidden;
      a.reason = "Host '" + std::string(host) + "' is not this machine's loopback name";
      return a;
    }
    a.may_control = true;
    return a;
  }
  const std::string_view target = request.target();
  if (token_matches(query_value(target, "token"), config.token)) {
    a.may_control = true;
    a.set_cookie = true;
    return a;
  }
  const std::string_view authorization = request[http::field::authorization];
  const bool bearer = authorization.size() > 7 && equal_ignoring_case(authorization.substr(0, 7), "Bearer ") &&
                      token_matches(trim(authorization.substr(7)), config.token);
  if (bearer || token_matches(cookie_value(request[http::field::cookie], cookie_name), config.token)) {
    a.may_control = true;
    return a;
  }
  a.status = http::status::unauthorized;
  a.reason = "no token, or a wrong one";
  return a;
}

// One page's WebSocket: messages in order, and frames of which only the latest waits.
class WebSocketSession : public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(ConsoleServer::Impl& impl, beast::tcp_stream stream, bool may_control, std::string peer)
      : impl_(impl), ws_(std::move(stream)), may_control_(may_control), peer_(std::move(peer)) {}

  void accept(Request request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, "cohort-console"); }));
    ws_.read_message_max(impl_.config.max_message_bytes);
    ws_.text(true);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void send(std::shared_ptr<const std::string> message) {
    queue_.push_back(std::move(message));
    write_next();
  }

  void send_frame(std::shared_ptr<const std::string> frame) {
    if (frame_) ++impl_.stats.frames_skipped;
    frame_ = std::move(frame);
    write_next();
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return impl_.log("console: WebSocket handshake with " + peer_ + " failed: " + ec.message());
    id_ = impl_.next_client++;
    impl_.sessions[id_] = shared_from_this();
    ++impl_.stats.websockets_opened;
    if (impl_.handlers.on_open) impl_.handlers.on_open(id_, may_control_);
    read();
  }

  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      if (ec == websocket::error::buffer_overflow)
        impl_.log("console: " + peer_ + " sent a message over " + std::to_string(impl_.config.max_message_bytes) +
                  " bytes; closed");
      return close();
    }
    ClientMessage m;
    m.client = id_;
    m.may_control = may_control_;
    m.peer = peer_;
    m.text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    ++impl_.stats.messages_received;
    if (impl_.handlers.on_message) impl_.handlers.on_message(m);
    read();
  }

  void write_next() {
    if (writing_ || closed_) return;
    std::shared_ptr<const std::string> next;
    if (!queue_.empty()) {
      next = std::move(queue_.front());
      queue_.pop_front();
    } else if (frame_) {
      next = std::move(frame_);
      frame_.reset();
      ++impl_.stats.frames_sent;
    } else {
      return;
    }
    writing_ = true;
    ws_.async_write(net::buffer(*next), [self = shared_from_this(), next](beast::error_code ec, std::size_t bytes) {
      self->writing_ = false;
      if (ec) return self->close();
      self->impl_.stats.bytes_sent += bytes;
      self->write_next();
    });
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    queue_.clear();
    frame_.reset();
    impl_.sessions.erase(id_);  // may be the last owner but for the handler running now
    if (impl_.handlers.on_close) impl_.handlers.on_close(id_);
  }

  ConsoleServer::Impl& impl_;
  websocket::stream<beast::tcp_stream> ws_;
  bool may_control_;
  std::string peer_;
  beast::flat_buffer buffer_;
  ClientId id_ = 0;
  std::deque<std::shared_ptr<const std::string>> queue_;
  std::shared_ptr<const std::string> frame_;
  bool writing_ = false;
  bool closed_ = false;
};

namespace {

// One HTTP connection: the page's files, or the handshake that makes it a WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(ConsoleServer::Impl& impl, tcp::socket socket, bool public_view)
      : impl_(impl), peer_(peer_of(socket)), stream_(std::move(socket)), public_view_(public_view) {
    // A frame goes at once, not when the page's acknowledgement of the last comes back.
    beast::error_code ec;
    stream_.socket().set_option(tcp::no_delay(true), ec);
  }

  void read() {
    parser_.emplace();
    parser_->header_limit(kRequestLimitBytes);
    parser_->body_limit(kRequestLimitBytes);
    stream_.expires_after(kRequestTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if (ec) return;  // a timeout, a reset, a request over the limits: the connection goes
    ++impl_.stats.http_requests;
    handle(parser_->release());
  }

  void handle(Request request) {
    const std::string_view path = path_of(request.target());
    const auto access = impl_.check(request, public_view_);
    const bool upgrade = websocket::is_upgrade(request);
    if (access.status != http::status::ok) return refuse(request, access.status, access.reason);
    if (upgrade) {
      if (path != "/ws") return write(plain(request, http::status::not_found, "no WebSocket at " + std::string(path)));
      const std::string_view origin = request[http::field::origin];
      if (!public_view_ && !origin.empty() && !equal_ignoring_case(authority_of(origin), request[http::field::host]))
        return refuse(request, http::status::forbidden, "a WebSocket from another site (Origin " + std::string(origin) + ")");
      if (impl_.sessions.size() >= impl_.config.max_clients)
        return write(plain(request, http::status::service_unavailable, "too many pages connected"));
      stream_.expires_never();
      std::make_shared<WebSocketSession>(impl_, std::move(stream_), access.may_control, peer_)->accept(std::move(request));
      return;
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      Response r = plain(request, http::status::method_not_allowed, "the console serves GET only");
      r.set(http::field::allow, "GET, HEAD");
      return write(std::move(r));
    }
    const WebAsset* asset = find_web_asset(path);
    if (!asset) return write(plain(request, http::status::not_found, "no such file: " + std::string(path)));
    Response r{http::status::ok, request.version()};
    r.set(http::field::server, "cohort-console");
    r.set(http::field::content_type, asset->content_type);
    r.set(http::field::cache_control, "no-store");
    r.set("X-Content-Type-Options", "nosniff");
    r.set("Content-Security-Policy", "default-src 'self'; img-src 'self' data:; frame-ancestors 'none'");
    if (access.set_cookie)
      r.set(http::field::set_cookie,
            impl_.cookie_name + "=" + impl_.config.token + "; Path=/; HttpOnly; SameSite=Strict");
    r.keep_alive(request.keep_alive());
    if (request.method() == http::verb::get) r.body().assign(asset->bytes.data(), asset->bytes.size());
    r.prepare_payload();
    if (request.method() == http::verb::head) r.content_length(asset->bytes.size());
    write(std::move(r));
  }

  void refuse(const Request& request, http::status status, const std::string& reason) {
    if (status == http::status::unauthorized) ++impl_.stats.unauthorized;
    if (status == http::status::forbidden) ++impl_.stats.forbidden;
    impl_.log("console: refused " + std::string(request.method_string()) + " " + std::string(path_of(request.target())) +
              " from " + peer_ + " (" + std::to_string(static_cast<unsigned>(status)) + "): " + reason);
    const std::string text = status == http::status::unauthorized
                                 ? "401: this console needs its token: open the address mlab printed (?token=...)"
                                 : std::to_string(static_cast<unsigned>(status)) + ": " + reason;
    write(plain(request, status, text));
  }

  void write(Response response) {
    auto r = std::make_shared<Response>(std::move(response));
    http::async_write(stream_, *r, [self = shared_from_this(), r](beast::error_code ec, std::size_t) {
      if (ec) return;
      if (r->need_eof()) {
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
        return;
      }
      self->read();
    });
  }

  ConsoleServer::Impl& impl_;
  std::string peer_;
  beast::tcp_stream stream_;
  bool public_view_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

struct ConsoleServer::Impl::Listener : std::enable_shared_from_this<Listener> {
  Listener(Impl& owner, bool view) : impl(owner), acceptor(owner.io), retry(owner.io), public_view(view) {}

  bool open(const Endpoint& at, std::string* error) {
    boost::system::error_code ec;
    const auto address = net::ip::make_address(at.address, ec);
    if (ec) return fail(at, ec, error);
    const tcp::endpoint endpoint(address, at.port);
    if (acceptor.open(endpoint.protocol(), ec); ec) return fail(at, ec, error);
    if (acceptor.set_option(net::socket_base::reuse_address(true), ec); ec) return fail(at, ec, error);
    if (acceptor.bind(endpoint, ec); ec) return fail(at, ec, error);
    if (acceptor.listen(net::socket_base::max_listen_connections, ec); ec) return fail(at, ec, error);
    bound = at;
    bound.port = acceptor.local_endpoint(ec).port();
    return true;
  }

  void accept() {
    acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted) return;
      if (ec) {
        // Out of descriptors, say: try again a little later rather than spin.
        self->impl.log("console: accept on " + to_string(self->bound) + " failed: " + ec.message());
        self->retry.expires_after(std::chrono::milliseconds(100));
        self->retry.async_wait([self](beast::error_code e) {
          if (!e) self->accept();
        });
        return;
      }
      std::make_shared<HttpSession>(self->impl, std::move(socket), self->public_view)->read();
      self->accept();
    });
  }

  static bool fail(const Endpoint& at, const boost::system::error_code& ec, std::string* error) {
    if (error) *error = "cannot listen on " + to_string(at) + ": " + ec.message();
    return false;
  }

  Impl& impl;
  tcp::acceptor acceptor;
  net::steady_timer retry;
  bool public_view;
  Endpoint bound;
};

struct ConsoleServer::Impl::FdWatch {
  FdWatch(net::io_context& io, int fd, std::function<void()> f) : descriptor(io, fd), fn(std::move(f)) {}
  void arm() {
    descriptor.async_wait(net::posix::stream_descriptor::wait_read, [this](beast::error_code ec) {
      if (ec) return;
      fn();
      arm();
    });
  }
  net::posix::stream_descriptor descriptor;
  std::function<void()> fn;
};

struct ConsoleServer::Impl::Timer {
  Timer(net::io_context& io, std::chrono::steady_clock::duration p, std::function<void()> f)
      : timer(io), period(p), fn(std::move(f)) {}
  void arm() {
    const auto next = timer.expiry() + period;
    // Behind by more than a period (the loop was busy): go on from now, no burst.
    if (next < std::chrono::steady_clock::now()) timer.expires_after(period);
    else timer.expires_at(next);
    timer.async_wait([this](beast::error_code ec) {
      if (ec) return;
      fn();
      arm();
    });
  }
  net::steady_timer timer;
  std::chrono::steady_clock::duration period;
  std::function<void()> fn;
};

ConsoleServer::Impl::~Impl() {
  // The caller owns the descriptors it asked to watch: do not close them.
  for (auto& w : fd_watches) w->descriptor.release();
}

std::unique_ptr<ConsoleServer> ConsoleServer::create(const ConsoleServerConfig& config, Handlers handlers,
                                                     std::string* error) {
  if (config.token.empty() && !is_loopback(config.control)) {
    if (error) *error = "the console on " + to_string(config.control) + " (not a loopback address) needs a token";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->handlers = std::move(handlers);
  auto control = std::make_shared<Impl::Listener>(*impl, false);
  if (!control->open(config.control, error)) return nullptr;
  impl->cookie_name = "cohort_console_" + std::to_string(control->bound.port);
  impl->listeners.push_back(control);
  if (config.public_view) {
    auto view = std::make_shared<Impl::Listener>(*impl, true);
    if (!view->open(*config.public_view, error)) return nullptr;
    impl->listeners.push_back(view);
  }
  for (auto& l : impl->listeners) l->accept();
  return std::unique_ptr<ConsoleServer>(new ConsoleServer(std::move(impl)));
}

ConsoleServer::ConsoleServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConsoleServer::~ConsoleServer() = default;

Endpoint ConsoleServer::control_endpoint() const { return impl_->listeners.front()->bound; }

std::optional<Endpoint> ConsoleServer::public_view_endpoint() const {
  if (impl_->listeners.size() < 2) return std::nullopt;
  return impl_->listeners[1]->bound;
}

void ConsoleServer::send(ClientId client, std::string message) {
  const auto it = impl_->sessions.find(client);
  if (it != impl_->sessions.end()) it->second->send(std::make_shared<const std::string>(std::move(message)));
}

void ConsoleServer::broadcast(std::string message) {
  const auto shared = std::make_shared<const std::string>(std::move(message));
  for (auto& [id, session] : impl_->sessions) session->send(shared);
}

void ConsoleServer::broadcast_frame(std::string frame) {
  const auto shared = std::make_shared<const std::string>(std::move(frame));
  for (auto& [id, session] : impl_->sessions) session->send_frame(shared);
}

void ConsoleServer::poll() { impl_->io.poll(); }

void ConsoleServer::run_for(std::chrono::steady_clock::duration duration) { impl_->io.run_for(duration); }

void ConsoleServer::watch_fd(int fd, std::function<void()> on_readable) {
  impl_->fd_watches.push_back(std::make_unique<Impl::FdWatch>(impl_->io, fd, std::move(on_readable)));
  impl_->fd_watches.back()->arm();
}

void ConsoleServer::every(std::chrono::steady_clock::duration period, std::function<void()> fn) {
  impl_->timers.push_back(std::make_unique<Impl::Timer>(impl_->io, period, std::move(fn)));
  impl_->timers.back()->timer.expires_after(std::chrono::steady_clock::duration::zero());
  impl_->timers.back()->arm();
}

const ConsoleServerStats& ConsoleServer::stats() const { return impl_->stats; }

}  // namespace cohort::console
