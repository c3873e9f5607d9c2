// Where a console listens: `[ADDR:]PORT` read, loopback told apart, a token made and
// checked.

#include "cohort/console/endpoint.hpp"
#include "cohort/console/serve_request.hpp"
#include "cohort/console/token.hpp"

#include <catch2/catch.hpp>

using namespace cohort::console;

TEST_CASE("a console address is a port, ADDR:PORT or [IPV6]:PORT, and the address defaults to loopback") {
  Endpoint e;
  std::string error;
  REQUIRE(parse_endpoint("8080", &e, &error));
  CHECK(e.address == "127.0.0.1");
  CHECK(e.port == 8080);
  REQUIRE(parse_endpoint("0.0.0.0:9000", &e, &error));
  CHECK(e.address == "0.0.0.0");
  CHECK(e.port == 9000);
  REQUIRE(parse_endpoint("localhost:0", &e, &error));
  CHECK(e.address == "127.0.0.1");
  CHECK(e.port == 0);
  REQUIRE(parse_endpoint("[::1]:8080", &e, &error));
  CHECK(e.address == "::1");
  CHECK(to_string(e) == "[::1]:8080");
}

TEST_CASE("a console address that does not read is refused with the part that is wrong") {
  Endpoint e;
  std::string error;
  CHECK_FALSE(parse_endpoint("80800", &e, &error));
  CHECK(error == "'80800' is not a port (a whole number 0..65535)");
  CHECK_FALSE(parse_endpoint("example.com:80", &e, &error));
  CHECK(error == "'example.com' is not a numeric IPv4 address (or localhost)");
  CHECK_FALSE(parse_endpoint("::1:80", &e, &error));
  CHECK(error == "'::1:80': an IPv6 address is written [ADDR]:PORT");
  CHECK_FALSE(parse_endpoint("1.2.3.4:", &e, &error));
  CHECK_FALSE(parse_endpoint("", &e, &error));
}

TEST_CASE("loopback addresses are 127.0.0.0/8 and ::1, and only they") {
  CHECK(is_loopback({"127.0.0.1", 1}));
  CHECK(is_loopback({"127.1.2.3", 1}));
  CHECK(is_loopback({"::1", 1}));
  CHECK_FALSE(is_loopback({"0.0.0.0", 1}));
  CHECK_FALSE(is_loopback({"10.0.0.1", 1}));
  CHECK_FALSE(is_loopback({"::", 1}));
}

TEST_CASE("a made token is 32 hex digits, a fresh one each time, and tokens compare exactly") {
  const auto a = generate_token();
  const auto b = generate_token();
  CHECK(a.size() == 32);
  CHECK(a.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(a != b);
  CHECK(token_matches(a, a));
  CHECK_FALSE(token_matches(a, b));
  CHECK_FALSE(token_matches(a.substr(1), a));
  CHECK_FALSE(token_matches("", a));
}

TEST_CASE("a given token must travel unescaped and be long enough") {
  std::string error;
  CHECK(is_valid_token("s3cret-Token_1.~", &error));
  CHECK_FALSE(is_valid_token("short", &error));
  CHECK(error == "a token has 8 to 256 characters");
  CHECK_FALSE(is_valid_token("with space!", &error));
  CHECK(error == "a token is made of letters, digits and -._~, not ' '");
}

TEST_CASE("a console on a non-loopback address gets a token made up when none is given") {
  ConsoleServerConfig c;
  bool made = false;
  std::string error;
  REQUIRE(make_server_config({"0.0.0.0:8080", "", ""}, &c, &made, &error));
  CHECK(made);
  CHECK(c.token.size() == 32);
  REQUIRE(make_server_config({"8080", "", "0.0.0.0:8081"}, &c, &made, &error));
  CHECK_FALSE(made);
  CHECK(c.token.empty());
  REQUIRE(c.public_view);
  CHECK(c.public_view->port == 8081);
  REQUIRE(make_server_config({"0.0.0.0:8080", "my-own-token", ""}, &c, &made, &error));
  CHECK_FALSE(made);
  CHECK(c.token == "my-own-token");
  CHECK_FALSE(make_server_config({"8080", "bad token", ""}, &c, &made, &error));
  CHECK(error == "--token: a token is made of letters, digits and -._~, not ' '");
  CHECK_FALSE(make_server_config({"8080", "", "nowhere"}, &c, &made, &error));
  CHECK(error == "--public-view: 'nowhere' is not a port (a whole number 0..65535)");
}
