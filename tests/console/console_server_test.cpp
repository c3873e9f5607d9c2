// The console's server, spoken to byte for byte: the page and its files, the token
// (401 and nothing else without it), the loopback-only Host without a token, the
// WebSocket handshake, the public view, and a page's messages.

#include "cohort/console/console.hpp"
#include "cohort/console/console_server.hpp"
#include "raw_client.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <functional>
#include <thread>

using namespace cohort::console;
using cohort::test::RawClient;

namespace {

// Runs `client` on a thread while the server's loop turns here, then lets the
// server finish what the client's last bytes started (a WebSocket's opening runs
// after its handshake's answer has gone).
void with_client(ConsoleServer& server, const std::function<void()>& client) {
  std::atomic<bool> done{false};
  std::thread t([&] {
    client();
    done = true;
  });
  while (!done.load()) server.run_for(std::chrono::milliseconds(5));
  t.join();
  server.run_for(std::chrono::milliseconds(20));
}

std::string get(ConsoleServer& server, const std::string& target, const std::string& headers = "") {
  const auto port = server.control_endpoint().port;
  std::string response;
  with_client(server, [&] {
    RawClient c(port);
    c.send("GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n" + headers + "\r\n");
    response = c.read_response();
  });
  return response;
}

std::string status_of(const std::string& response) { return response.substr(0, response.find("\r\n")); }

struct Counts {
  int opened = 0;
  bool may_control = false;
  std::vector<std::string> log;
};

std::unique_ptr<ConsoleServer> serve(const ConsoleServerConfig& config, Counts* counts) {
  ConsoleServer::Handlers h;
  h.on_open = [counts](ClientId, bool may_control) {
    ++counts->opened;
    counts->may_control = may_control;
  };
  h.on_log = [counts](const std::string& line) { counts->log.push_back(line); };
  std::string error;
  auto server = ConsoleServer::create(config, std::move(h), &error);
  INFO(error);
  REQUIRE(server);
  return server;
}

ConsoleServerConfig loopback(std::string token = "") {
  ConsoleServerConfig c;
  c.control = {"127.0.0.1", 0};
  c.token = std::move(token);
  return c;
}

}  // namespace

TEST_CASE("the console serves its page and files on loopback, and nothing else") {
  Counts counts;
  auto server = serve(loopback(), &counts);
  CHECK(server->control_endpoint().port != 0);
  const auto page = get(*server, "/");
  CHECK(status_of(page) == "HTTP/1.1 200 OK");
  CHECK(page.find("Content-Type: text/html; charset=utf-8") != std::string::npos);
  CHECK(page.find("<script type=\"module\" src=\"main.js\"></script>") != std::string::npos);
  const auto module = get(*server, "/main.js");
  CHECK(module.find("Content-Type: text/javascript; charset=utf-8") != std::string::npos);
  CHECK(status_of(get(*server, "/../etc/passwd")) == "HTTP/1.1 404 Not Found");
  std::string post;
  with_client(*server, [&] {
    RawClient c(server->control_endpoint().port);
    c.send("POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n");
    post = c.read_response();
  });
  CHECK(status_of(post) == "HTTP/1.1 405 Method Not Allowed");
}

TEST_CASE("without a token the console answers only requests that name this machine's loopback") {
  Counts counts;
  auto server = serve(loopback(), &counts);
  const auto port = server->control_endpoint().port;
  std::string rebound;
  with_client(*server, [&] {
    RawClient c(port);
    c.send("GET / HTTP/1.1\r\nHost: attacker.example:" + std::to_string(port) + "\r\n\r\n");
    rebound = c.read_response();
  });
  CHECK(status_of(rebound) == "HTTP/1.1 403 Forbidden");
  REQUIRE(counts.log.size() == 1);
  CHECK(counts.log[0].find("Host 'attacker.example:") != std::string::npos);
}

TEST_CASE("a console that is not on loopback cannot be made without a token") {
  ConsoleServerConfig c;
  c.control = {"0.0.0.0", 0};
  std::string error;
  CHECK_FALSE(ConsoleServer::create(c, {}, &error));
  CHECK(error == "the console on 0.0.0.0:0 (not a loopback address) needs a token");
}

TEST_CASE("with a token every request needs it: 401 without, the page and a cookie with") {
  Counts counts;
  auto server = serve(loopback("t0ken-t0ken"), &counts);
  const auto port = std::to_string(server->control_endpoint().port);
  const auto bare = get(*server, "/");
  CHECK(status_of(bare) == "HTTP/1.1 401 Unauthorized");
  CHECK(bare.find("WWW-Authenticate: Bearer") != std::string::npos);
  CHECK(status_of(get(*server, "/?token=wrong-token")) == "HTTP/1.1 401 Unauthorized");
  const auto with_query = get(*server, "/?token=t0ken-t0ken");
  CHECK(status_of(with_query) == "HTTP/1.1 200 OK");
  CHECK(with_query.find("Set-Cookie: cohort_console_" + port + "=t0ken-t0ken; Path=/; HttpOnly; SameSite=Strict") !=
        std::string::npos);
  CHECK(status_of(get(*server, "/main.js", "Cookie: cohort_console_" + port + "=t0ken-t0ken\r\n")) ==
        "HTTP/1.1 200 OK");
  CHECK(status_of(get(*server, "/main.js", "Authorization: Bearer t0ken-t0ken\r\n")) == "HTTP/1.1 200 OK");
  CHECK(status_of(get(*server, "/main.js", "Cookie: cohort_console_1=t0ken-t0ken\r\n")) ==
        "HTTP/1.1 401 Unauthorized");
  CHECK(server->stats().unauthorized == 3);
}

TEST_CASE("a WebSocket handshake without the token gets 401 and opens nothing") {
  Counts counts;
  auto server = serve(loopback("t0ken-t0ken"), &counts);
  const auto port = server->control_endpoint().port;
  std::string refused, accepted;
  with_client(*server, [&] {
    RawClient c(port);
    refused = c.handshake(port);
  });
  CHECK(status_of(refused) == "HTTP/1.1 401 Unauthorized");
  CHECK(counts.opened == 0);
  with_client(*server, [&] {
    RawClient c(port);
    accepted = c.handshake(port, "/ws?token=t0ken-t0ken");
  });
  CHECK(status_of(accepted) == "HTTP/1.1 101 Switching Protocols");
  CHECK(counts.opened == 1);
  CHECK(counts.may_control);
}

TEST_CASE("a WebSocket from another site's page is refused") {
  Counts counts;
  auto server = serve(loopback(), &counts);
  const auto port = server->control_endpoint().port;
  std::string foreign, own;
  with_client(*server, [&] {
    RawClient a(port);
    foreign = a.handshake(port, "/ws", "Origin: http://attacker.example\r\n");
    RawClient b(port);
    own = b.handshake(port, "/ws", "Origin: http://127.0.0.1:" + std::to_string(port) + "\r\n");
  });
  CHECK(status_of(foreign) == "HTTP/1.1 403 Forbidden");
  CHECK(status_of(own) == "HTTP/1.1 101 Switching Protocols");
  CHECK(counts.opened == 1);
}

TEST_CASE("the public view opens without the token and may not control") {
  Counts counts;
  auto config = loopback("t0ken-t0ken");
  config.public_view = Endpoint{"127.0.0.1", 0};
  auto server = serve(config, &counts);
  REQUIRE(server->public_view_endpoint());
  const auto view_port = server->public_view_endpoint()->port;
  std::string page, handshake;
  with_client(*server, [&] {
    RawClient a(view_port);
    a.send("GET / HTTP/1.1\r\nHost: example.org\r\n\r\n");
    page = a.read_response();
    RawClient b(view_port);
    handshake = b.handshake(view_port);
  });
  CHECK(status_of(page) == "HTTP/1.1 200 OK");
  CHECK(status_of(handshake) == "HTTP/1.1 101 Switching Protocols");
  CHECK(counts.opened == 1);
  CHECK_FALSE(counts.may_control);
}

TEST_CASE("a page gets the scene first, and a request it may not make is refused with the reason") {
  ConsoleScene scene;
  scene.mission_name = "Test mission";
  scene.steps.push_back({"1", "scouts MOVETO PP-A"});
  auto config = loopback("t0ken-t0ken");
  config.public_view = Endpoint{"127.0.0.1", 0};
  std::vector<std::string> log, actions;
  std::string error;
  auto console = Console::create(
      config, scene, [&](const ClientMessage&, const ControlRequest& r) { actions.push_back(r.text); },
      [&](const std::string& line) { log.push_back(line); }, &error);
  REQUIRE(console);
  const auto view_port = console->server().public_view_endpoint()->port;
  std::optional<std::string> first, reply, malformed;
  with_client(console->server(), [&] {
    RawClient c(view_port);
    c.handshake(view_port);
    first = c.read_text();
    c.read_text();  // trails
    c.read_text();  // reports
    c.read_text();  // log
    c.send_text(R"({"type":"action","id":3,"text":"pause"})");
    reply = c.read_text();
    c.send_text("not json");
    malformed = c.read_text();
  });
  REQUIRE(first);
  CHECK(first->find(R"("type":"scene")") != std::string::npos);
  CHECK(first->find(R"("control":false)") != std::string::npos);
  CHECK(first->find(R"("mission":"Test mission")") != std::string::npos);
  REQUIRE(reply);
  CHECK(*reply ==
        R"j({"id":3,"ok":false,"reason":"this page only watches (no token, or the public view)","text":"pause","type":"reply"})j");
  REQUIRE(malformed);
  CHECK(*malformed == R"({"id":0,"ok":false,"reason":"the message is not JSON","text":"","type":"reply"})");
  CHECK(actions.empty());
  CHECK(log.size() == 2);
}
