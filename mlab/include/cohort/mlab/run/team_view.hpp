#pragma once
/// What the console knows of its robots at one moment: where each is and whether it
/// is still in the run. Filled from the simulator's world state, or from the robots'
/// own status reports when mlab commands real robots. And what the robots report of
/// themselves, for whoever watches the run (the web console).

#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/geometry.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cohort::mlab {

struct RobotView {
  std::int32_t id = -1;
  runtime::Vec2 position_m = runtime::Vec2::Zero();  ///< World frame.
  bool alive = true;                                 ///< False once lost or dead.
  double heading_rad = 0.0;                          ///< World frame, 0 east, counter-clockwise.
};

struct TeamView {
  double time_s = 0.0;              ///< Mission time (simulated time in the simulator).
  std::vector<RobotView> robots;    ///< Any order; robots absent count as not alive.
};

/// A behavior a robot's current state runs, with its gain (AuRA) or vote weight (UGV).
struct BehaviorReport {
  std::string name;
  double gain = 0.0;
  friend bool operator==(const BehaviorReport&, const BehaviorReport&) = default;
};

/// A personality trait a robot has (its CDL's, or the run's personality file's), with
/// where its slider is.
struct TraitReport {
  std::string name;
  double position = 0.5;          ///< 0..1.
  std::vector<std::string> keys;  ///< The parameters it moves.
  friend bool operator==(const TraitReport&, const TraitReport&) = default;
};

/// What one robot reports of itself: its FSA state, the behaviors that state runs,
/// its parameters and personality traits. Robots in process report through their controllers; robot
/// processes and real robots through their STATUS messages.
struct RobotReport {
  std::int32_t id = -1;            ///< Plan id.
  bool reported = false;           ///< False until the robot has said anything.
  std::string fsa_state;           ///< The FSA state's name; "" without an FSA.
  std::vector<BehaviorReport> behaviors;
  /// Parameter keys and values, by key; empty when the robot does not report them.
  std::vector<std::pair<std::string, double>> parameters;
  /// Its traits; empty when it has none (or does not report them: robots in process).
  std::vector<TraitReport> traits;
  /// The command-like messages it took and refused with the team key (its status's).
  runtime::lcm::AuthCounts auth;
  friend bool operator==(const RobotReport&, const RobotReport&) = default;
};

}  // namespace cohort::mlab
