#pragma once
// A run's LCM log (mlab run --log) read back for the tests: the messages of a channel
// in order, decoded, and the robots' last positions.

#include "cohort/lcmt_operator_action.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_sim_state.hpp"
#include "cohort/lcmt_teleautonomy.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <map>
#include <string>
#include <vector>

namespace cohort::mlab::test {

// Every message on a channel for which `wanted(channel)` holds, decoded as `Message`.
template <class Message, class Wanted>
std::vector<Message> read_messages(const std::string& log_path, Wanted wanted) {
  ::lcm::LogFile log(log_path, "r");
  REQUIRE(log.good());
  std::vector<Message> out;
  while (const ::lcm::LogEvent* e = log.readNextEvent()) {
    if (!wanted(e->channel)) continue;
    Message m;
    REQUIRE(m.decode(e->data, 0, e->datalen) >= 0);
    out.push_back(std::move(m));
  }
  return out;
}

inline std::vector<lcmt_operator_action> operator_records(const std::string& log_path) {
  return read_messages<lcmt_operator_action>(log_path, [](const std::string& c) { return c == "COHORT/MLAB/OPERATOR"; });
}

inline std::vector<lcmt_robot_status> statuses(const std::string& log_path) {
  return read_messages<lcmt_robot_status>(log_path, [](const std::string& c) {
    return c.rfind("COHORT/ROBOT/", 0) == 0 && c.size() > 7 && c.compare(c.size() - 7, 7, "/STATUS") == 0;
  });
}

// The world state at the first tick at or after `time_s` (the last state when none is).
inline lcmt_sim_state state_at(const std::string& log_path, double time_s) {
  const auto states =
      read_messages<lcmt_sim_state>(log_path, [](const std::string& c) { return c == "COHORT/SIM/STATE"; });
  REQUIRE_FALSE(states.empty());
  for (const auto& s : states)
    if (s.sim_time_s >= time_s - 1e-9) return s;
  return states.back();
}

// Mean position (x, y) of the robots `ids` in `state`.
inline std::pair<double, double> mean_position(const lcmt_sim_state& state, const std::vector<int>& ids) {
  double x = 0, y = 0;
  int n = 0;
  for (const auto& r : state.robots)
    for (const int id : ids)
      if (r.robot_id == id) {
        x += r.pose.position_m.x;
        y += r.pose.position_m.y;
        ++n;
      }
  REQUIRE(n == static_cast<int>(ids.size()));
  return {x / n, y / n};
}

}  // namespace cohort::mlab::test
