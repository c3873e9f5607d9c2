#pragma once
/// The controller contract (DESIGN.md): a plain class stepped at a fixed rate, with
/// its parameters reachable by key. It knows nothing of LCM, Box2D or serial ports,
/// so one controller runs as a robot process, many in one simulator, or in a test.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/params/parameter_store.hpp"
#include "cohort/runtime/params/personality.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/teammate_source.hpp"

#include <string_view>

namespace cohort::runtime {

class Controller {
 public:
  virtual ~Controller() = default;
  /// One control cycle: read `perception`, write `command`. Never allocates, throws
  /// or blocks; always leaves finite values in `command`.
  virtual void step(const Perception& perception, Command& command) = 0;
  /// Every tunable parameter, by key.
  virtual ParameterStore& parameters() = 0;
  /// The configuration's name, for births and logs.
  virtual std::string_view name() const = 0;
  /// The personality traits the configuration declares (CDL's `personality`), which
  /// the console's sliders move; none unless the controller has some.
  virtual const Personality& personality() const {
    static const Personality none;
    return none;
  }
  /// Where the configuration wants its teammates from (CDL's `with teammates`, CNL's
  /// `teammate_source`): what the simulator or the hardware puts in
  /// Perception::teammates for this robot.
  virtual TeammateSource teammate_source() const { return TeammateSource::reported; }
};

}  // namespace cohort::runtime
