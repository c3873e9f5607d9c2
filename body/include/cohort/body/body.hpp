#pragma once
/// The body interface: what a hardware driver (or a test body) provides so that a
/// robot executable can drive it. A body reads its sensors into a Perception and
/// acts on a Command; everything else (perceptions out to the robot, commands back,
/// mission steps, the operator's joystick, who is alive) is the BodyServer's, shared
/// with the simulator's server. See docs/architecture.md, "Adding a hardware driver".

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/perception.hpp"

#include <string>
#include <string_view>

namespace cohort::body {

class Body {
 public:
  virtual ~Body() = default;
  /// "holonomic", "nomad150", "hummer", ...: the vehicle, for logs and the console.
  virtual std::string_view type() const = 0;
  /// Reads the sensors into `out` at body time `time_s` (seconds since the server
  /// started): pose, speed, steer, obstacles, teammates, objects, what it holds. The
  /// server fills `time_s`, `robot_id`, the mission step and the teleautonomy input.
  /// False when the device cannot be read now (a fault): no perception goes out this
  /// cycle, and the server puts the body in its safe state.
  virtual bool sense(double time_s, runtime::Perception& out) = 0;
  /// Acts on `command` until the next one (or the safe state). `time_s` as for sense.
  virtual void act(double time_s, const runtime::Command& command) = 0;
  /// The safe state: stop and hold. Called when the robot's controller is lost or
  /// dies, when sensing fails, and when the server stops. Idempotent.
  virtual void safe_stop(double time_s) = 0;
  /// True while the device cannot be driven (its line is gone, it does not answer);
  /// then `why` (when not null) says so, for the robot to report ("nomad150 on
  /// /dev/ttyS0: no reply for 1.0 s"). Called from any thread: an implementation that
  /// can fault makes it thread-safe. A body that cannot fault keeps this default.
  virtual bool faulted(std::string* why) const {
    static_cast<void>(why);
    return false;
  }
};

}  // namespace cohort::body
