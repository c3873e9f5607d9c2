// mlab send and a run that listens, over LCM on loopback: the request becomes an
// action of the run's, the run's record answers the sender, words that are no
// action are refused on either side, and nobody listening is a failure to say so.

#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/run/lcm_operator_input.hpp"
#include "cohort/mlab/run/send_action.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <future>
#include <sstream>
#include <thread>

using namespace cohort::mlab;

namespace {

// Each test its own port: ctest runs them side by side.
std::string url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

struct Sent {
  int status = -1;
  std::string out, err;
};

std::future<Sent> send_async(int port, const std::string& words, double wait_s) {
  return std::async(std::launch::async, [port, words, wait_s] {
    std::ostringstream out, err;
    Sent s;
    s.status = send_action(words, {url(port), wait_s}, out, err);
    s.out = out.str();
    s.err = err.str();
    return s;
  });
}

// Polls `input` as a run would until an action arrives, or two seconds pass.
std::vector<OperatorAction> wait_for_action(LcmOperatorInput& input) {
  std::vector<OperatorAction> actions;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (actions.empty() && std::chrono::steady_clock::now() < until) {
    input.poll(12.5, &actions);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return actions;
}

}  // namespace

TEST_CASE("mlab send gives the listening run one action, and prints the run's answer") {
  ::lcm::LCM bus(url(7751));
  REQUIRE(bus.good());
  LcmOperatorInput input(bus, true);
  auto sent = send_async(7751, "JOYSTICK 0.5 0 unit scouts", 3.0);
  const auto actions = wait_for_action(input);
  REQUIRE(actions.size() == 1);
  CHECK(actions[0].verb == OperatorVerb::joystick);
  CHECK(actions[0].unit == "scouts");
  CHECK(actions[0].origin.rfind("send ", 0) == 0);
  // The run's record, as the run loop publishes it.
  OperatorEvent event;
  event.time_s = 12.5;
  event.action = actions[0];
  const cohort::lcmt_operator_action record = operator_message(event, 0);
  bus.publish(std::string(cohort::lcmtypes::kOperatorChannel), &record);
  const Sent s = sent.get();
  INFO(s.err);
  CHECK(s.status == kSendAccepted);
  CHECK(s.out.rfind("mlab: operator  t=12.5 s  joystick 0.5 0 unit scouts  (send ", 0) == 0);
}

TEST_CASE("mlab send says so when the run refuses the action") {
  ::lcm::LCM bus(url(7752));
  LcmOperatorInput input(bus, true);
  auto sent = send_async(7752, "continue", 3.0);
  const auto actions = wait_for_action(input);
  REQUIRE(actions.size() == 1);
  OperatorEvent event;
  event.action = actions[0];
  event.accepted = false;
  event.reason = "no step of the mission waits for the operator";
  const cohort::lcmt_operator_action record = operator_message(event, 0);
  bus.publish(std::string(cohort::lcmtypes::kOperatorChannel), &record);
  const Sent s = sent.get();
  CHECK(s.status == kSendRefused);
  CHECK(s.err == "mlab: send: refused: no step of the mission waits for the operator\n");
}

TEST_CASE("mlab send refuses words that are no action before sending, and fails when no run answers") {
  const Sent bad = send_async(7753, "joystick 2 0", 0.5).get();
  CHECK(bad.status == kSendUsage);
  CHECK(bad.err == "mlab: send: 'joystick 2 0': joystick 2 0: the push is 2, more than a full push (1)\n");
  const Sent alone = send_async(7753, "pause", 0.3).get();
  CHECK(alone.status == kSendRefused);
  CHECK(alone.err.find("no run answered within 0.3 s") != std::string::npos);
}

TEST_CASE("a listening run refuses a request whose words are no action, with the words as they came") {
  ::lcm::LCM bus(url(7754));
  LcmOperatorInput input(bus, true);
  cohort::lcmt_operator_request request{};
  request.sender = "test:1:1";
  request.text = "fly 3";
  bus.publish(std::string(cohort::lcmtypes::kOperatorRequestChannel), &request);
  std::vector<OperatorEvent> refused;
  std::vector<OperatorAction> actions;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (refused.empty() && std::chrono::steady_clock::now() < until) {
    input.poll(3.0, &actions);
    input.poll_refused(3.0, &refused);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  REQUIRE(refused.size() == 1);
  CHECK(actions.empty());
  CHECK_FALSE(refused[0].accepted);
  CHECK(refused[0].time_s == 3.0);
  CHECK(refused[0].action.origin == "send test:1:1");
  CHECK(operator_words(refused[0]) == "fly 3");
  CHECK(refused[0].reason == "unknown action 'fly' (joystick, personality, param, continue, pause, resume or step)");
  CHECK(input.requests() == 1);
  CHECK(input.malformed() == 1);
}

TEST_CASE("a run that listens with a team key takes mlab send's action signed with it, and not one without") {
  cohort::runtime::lcm::TeamKey key;
  std::string error;
  REQUIRE(cohort::runtime::lcm::generate_team_key(&key, &error));
  ::lcm::LCM bus(url(7755));
  std::vector<std::string> log;
  LcmOperatorInput input(bus, true, &key, [&log](const std::string& line) { log.push_back(line); });
  // Without the key: refused, counted, told, and never answered.
  const Sent unsigned_send = send_async(7755, "joystick 0 1", 0.5).get();
  std::vector<OperatorAction> actions;
  input.poll(0.0, &actions);
  CHECK(actions.empty());
  CHECK(unsigned_send.status == kSendRefused);
  CHECK(unsigned_send.err.find("A run with --team-key answers only requests signed with it") != std::string::npos);
  CHECK(input.auth().unsigned_refused == 1);
  REQUIRE(log.size() == 1);
  CHECK(log[0] == "refused an unsigned message on COHORT/MLAB/SEND");
  // With it: the action.
  auto sent = std::async(std::launch::async, [&key] {
    std::ostringstream out, err;
    SendOptions o{url(7755), 0.0};
    o.team_key = &key;
    return send_action("joystick 0 1", o, out, err);
  });
  CHECK(sent.get() == kSendAccepted);
  const auto taken = wait_for_action(input);
  REQUIRE(taken.size() == 1);
  CHECK(taken[0].verb == OperatorVerb::joystick);
  CHECK(input.auth().accepted == 1);
  CHECK(input.requests() == 1);
}
