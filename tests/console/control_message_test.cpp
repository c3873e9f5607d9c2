// The page's control messages read, and mlab's replies written.

#include "cohort/console/control_message.hpp"

#include <catch2/catch.hpp>

using namespace cohort::console;

TEST_CASE("a page's action message gives its id and text") {
  ControlRequest r;
  std::string why;
  REQUIRE(parse_control_message(R"({"type":"action","id":7,"text":"joystick 0.5 0 unit scouts"})", &r, &why));
  CHECK(r.id == 7);
  CHECK(r.text == "joystick 0.5 0 unit scouts");
}

TEST_CASE("a control message that is not well-formed is refused with what is wrong, its id kept") {
  ControlRequest r;
  std::string why;
  CHECK_FALSE(parse_control_message("pause", &r, &why));
  CHECK(why == "the message is not JSON");
  CHECK_FALSE(parse_control_message("[1,2]", &r, &why));
  CHECK(why == "the message is not a JSON object");
  CHECK_FALSE(parse_control_message(R"({"type":"frob","id":3})", &r, &why));
  CHECK(why == "unknown message type \"frob\" (a page sends \"action\")");
  CHECK(r.id == 3);
  CHECK_FALSE(parse_control_message(R"({"type":"action","id":1.5,"text":"pause"})", &r, &why));
  CHECK(why == "\"id\" is not a whole number");
  CHECK_FALSE(parse_control_message(R"({"type":"action","text":"pause"})", &r, &why));
  CHECK(why == "the action has no \"id\"");
  CHECK_FALSE(parse_control_message(R"({"type":"action","id":4,"text":12})", &r, &why));
  CHECK(why == "the action has no \"text\" string");
  CHECK(r.id == 4);
  const std::string long_text(kMaxActionTextLength + 1, 'x');
  CHECK_FALSE(parse_control_message(R"({"type":"action","id":5,"text":")" + long_text + "\"}", &r, &why));
  CHECK(why == "the action's text is longer than 512 characters");
}

TEST_CASE("a reply says carried out, or refused with the reason") {
  CHECK(reply_json(7, "pause", true, "") == R"({"id":7,"ok":true,"text":"pause","type":"reply"})");
  CHECK(reply_json(8, "param x 1", false, "no such key") ==
        R"({"id":8,"ok":false,"reason":"no such key","text":"param x 1","type":"reply"})");
}
