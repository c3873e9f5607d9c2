#pragma once
// What `mlab watch` knows of a team from LCM alone: the run's description (the
// overlay, the world's obstacles, the robots' names), the simulator's world states or
// the robots' own status reports, their heartbeats and deaths, and mlab's progress
// reports and its records of the operator's actions. Robots are known by the ids
// their channels carry.

#include "cohort/body/presence_watch.hpp"
#include "cohort/console/frame.hpp"
#include "cohort/console/scene.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/operator_event.hpp"

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace cohort::console {

class WatchedTeam final : public body::PresenceListener {
 public:
  /// Subscribes on `bus` (which must outlive it). `plan`, when given, names the
  /// mission's steps and units before (or without) the run's description.
  WatchedTeam(::lcm::LCM& bus, std::optional<mlab::Plan> plan, double lost_after_s);

  /// The scene changed since the last call (a run started, a robot appeared); `*fresh_run`
  /// says whether it is another run (the trails start again).
  bool take_scene_change(bool* fresh_run);
  const ConsoleScene& scene() const { return scene_; }

  /// The moment as known now, and every robot's report; the progress reports since
  /// the last call as events.
  void moment(ConsoleFrame* frame, std::vector<mlab::RobotReport>* reports);
  /// Where the robots are, for the trails (after the messages just handled).
  mlab::TeamView view() const;

  /// The run's records of operator actions (COHORT/MLAB/OPERATOR) since the last call.
  std::vector<mlab::OperatorEvent> take_operated();

  /// Messages heard that did not decode (dropped).
  std::uint64_t malformed() const { return malformed_; }

  void on_birth(const lcmt_robot_birth& birth) override;
  void on_heartbeat(const lcmt_robot_heartbeat& heartbeat) override;
  void on_death(const lcmt_robot_death& death) override;

 private:
  struct Robot {
    std::string name;
    mlab::RobotView view;
    mlab::RobotReport report;
    bool placed = false;  // a position has been heard
    bool dead = false;
    std::chrono::steady_clock::time_point last_heard;
  };
  void on_run_info(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_sim_state(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_status(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_progress(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_operated(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  Robot& heard(std::int32_t id);
  void rebuild_scene();

  std::optional<mlab::Plan> plan_;
  double lost_after_s_;
  ConsoleScene scene_;
  ConsoleScene base_;                      // the run's: overlay, world, steps, units, its robots
  std::map<std::int32_t, std::string> named_;  // robots the run's description names
  std::map<std::int32_t, double> radii_;       // and their radii
  std::map<std::int32_t, Robot> robots_;
  bool scene_changed_ = true;
  bool fresh_run_ = true;
  bool has_sim_state_ = false;
  double time_s_ = 0.0;
  std::int32_t current_step_ = -1;
  std::size_t steps_done_ = 0;
  std::string status_ = "waiting";
  std::vector<FrameEvent> events_;
  std::vector<mlab::OperatorEvent> operated_;
  std::uint64_t malformed_ = 0;
  body::PresenceWatch presence_;
};

}  // namespace cohort::console
