#pragma once
/// A test body: a robot with no simulator and no hardware. Its pose follows a script
/// of timed waypoints (interpolated in between), or, with no script, the commands it
/// is given, ideally (a velocity command moves it at that velocity, a steer-and-speed
/// command along the arc of a bicycle). It shows what a driver plugs into, and runs
/// missions through `mlab run --robots` in tests.

#include "cohort/body/body.hpp"
#include "cohort/body/pose_script.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::body {

struct ScriptedBodyConfig {
  runtime::Pose2 start;                  ///< Pose at time 0 when there is no script.
  std::vector<ScriptWaypoint> script;    ///< In time order; empty: follow the commands.
  double wheelbase_m = 2.0;              ///< For steer-and-speed commands.
};

class ScriptedBody final : public Body {
 public:
  explicit ScriptedBody(const ScriptedBodyConfig& config);
  std::string_view type() const override { return "scripted"; }
  bool sense(double time_s, runtime::Perception& out) override;
  void act(double time_s, const runtime::Command& command) override;
  void safe_stop(double time_s) override;

  /// Commands acted on, safe stops so far.
  std::uint64_t commands() const { return commands_; }
  std::uint64_t safe_stops() const { return safe_stops_; }
  /// The pose at `time_s` (moves the commanded body up to that time).
  runtime::Pose2 pose_at(double time_s);
  /// The pose as last sensed, acted or stopped.
  const runtime::Pose2& pose() const { return pose_; }

 private:
  void integrate_to(double time_s);
  ScriptedBodyConfig config_;
  runtime::Pose2 pose_;
  double time_s_ = 0.0;
  runtime::Command command_;
  bool moving_ = false;
  double speed_mps_ = 0.0;
  std::uint64_t commands_ = 0;
  std::uint64_t safe_stops_ = 0;
};

}  // namespace cohort::body
