#pragma once
// Publishes a message over an in-process LCM (memq://) and receives it back
// through a typed subscription, as a robot executable or the console would.

#include "message_fixtures.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

namespace cohort::lcmtypes::test {

/// Collects what a typed subscription delivers.
template <typename Message>
struct Collector {
  std::vector<Message> messages;
  std::vector<std::string> channels;

  void on_message(const lcm::ReceiveBuffer* /*buffer*/, const std::string& channel, const Message* message) {
    messages.push_back(*message);
    channels.push_back(channel);
  }
};

/// Handles every message queued on `lcm` without waiting; returns how many.
/// memq:// queues a message at publish time (only when some subscription
/// matches its channel), so after the publishes everything deliverable is queued.
inline int drain(lcm::LCM& lcm) {
  int handled = 0;
  while (lcm.handleTimeout(0) > 0) ++handled;
  return handled;
}

/// Sends `sent` on `channel` over memq:// and returns the one message a
/// subscription to `channel` received. The handleTimeout bound only keeps a
/// broken transport from hanging the test; a queued message is handled at once.
template <typename Message>
Message publish_and_receive(const Message& sent, const std::string& channel) {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  Collector<Message> collector;
  lcm::Subscription* subscription = lcm.subscribe(channel, &Collector<Message>::on_message, &collector);
  REQUIRE(subscription != nullptr);
  REQUIRE(lcm.publish(channel, &sent) == 0);
  REQUIRE(lcm.handleTimeout(5000) > 0);
  REQUIRE(collector.messages.size() == 1);
  CHECK(collector.channels.front() == channel);
  // Every byte of the re-encoded message matches too, so a field the
  // comparison misses cannot differ unnoticed.
  CHECK(encode(collector.messages.front()) == encode(sent));
  return collector.messages.front();
}

}  // namespace cohort::lcmtypes::test
